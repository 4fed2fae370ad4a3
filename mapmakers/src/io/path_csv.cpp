#include "orienteer/mapmakers/io/path_csv.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace orienteer::mapmakers {

std::string pathCsv(const std::vector<Dof>& dofs, const std::vector<std::vector<double>>& path) {
    std::ostringstream o;
    for (std::size_t k = 0; k < dofs.size(); ++k)
        o << (k ? "," : "") << dofs[k].fullName;
    o << "\n" << std::setprecision(17);
    for (const auto& q : path) {
        if (q.size() != dofs.size())
            throw std::invalid_argument("path CSV: a waypoint of " + std::to_string(q.size()) +
                                        " values for " + std::to_string(dofs.size()) + " DOFs");
        for (std::size_t k = 0; k < q.size(); ++k)
            o << (k ? "," : "") << q[k];
        o << "\n";
    }
    return o.str();
}

} // namespace orienteer::mapmakers
