#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace orienteer::mapmakers {

using kernel::Dimension;
using kernel::Set;

Omnimodel::Omnimodel(std::vector<Dimension> workspace, kernel::Box workspaceBox,
                     std::vector<OmniDof> dofs, Set examined)
    : workspace_(std::move(workspace)), workspaceBox_(std::move(workspaceBox)),
      dofs_(std::move(dofs)), examined_(std::move(examined)) {
    for (const OmniDof& d : dofs_)
        if (!(d.lo <= d.hi))
            throw std::invalid_argument("omnimodel: DOF " + d.name + " has an empty range");
}

kernel::Box Omnimodel::cspaceBox() const {
    kernel::Box b;
    for (const OmniDof& d : dofs_)
        b.set(d.dim, kernel::Interval(d.lo, d.hi));
    return b;
}

kernel::Box Omnimodel::box() const {
    kernel::Box b = workspaceBox_;
    for (const OmniDof& d : dofs_)
        b.set(d.dim, kernel::Interval(d.lo, d.hi));
    return b;
}

} // namespace orienteer::mapmakers
