#include "orienteer/ui/space_mouse_mapping.hpp"

#include "orienteer/mapmakers/periodic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

namespace {

/// The device axis that matches a DOF's own axis (−1: none).
int naturalAxis(const mm::Scene& scene, const mm::Dof& dof) {
    const int a = dof.axis == mm::Axis::X ? 0 : dof.axis == mm::Axis::Y ? 1 : 2;
    if (scene.dims == 2) {
        // A 2-D scene is seen from above: the cap pushed away from the user (spacenavd +z)
        // moves up the screen (+y), and the scene's z, out of the screen, is the device's y.
        if (dof.type == mm::DofType::Rotate) return a == 2 ? 4 : 3 + a;
        return a == 1 ? 2 : a;
    }
    return dof.type == mm::DofType::Rotate ? 3 + a : a;
}

} // namespace

SpaceMouseMapping defaultSpaceMouseMapping(const mm::Scene& scene, std::size_t nomad) {
    SpaceMouseMapping m;
    std::vector<int> dofs; // the nomad's DOFs as indices into scene.dofs
    for (std::size_t i = 0; i < scene.dofs.size(); ++i) {
        const mm::DofRef& ref = scene.dofRefs[i];
        if (ref.owner == mm::DofRef::Owner::Nomad && ref.body == nomad)
            dofs.push_back(static_cast<int>(i));
    }
    if (dofs.empty()) {
        for (std::size_t i = 0; i < scene.dofs.size() && i < kSpaceMouseAxes; ++i)
            m.axes[i].dof = static_cast<int>(i);
        return m;
    }
    std::vector<int> unplaced;
    for (int d : dofs) {
        const int axis = naturalAxis(scene, scene.dofs[d]);
        if (m.axes[axis].dof < 0)
            m.axes[axis].dof = d;
        else
            unplaced.push_back(d);
    }
    for (int d : unplaced) {
        const std::size_t first = scene.dofs[d].type == mm::DofType::Rotate ? 3 : 0;
        for (std::size_t a = first; a < first + 3; ++a)
            if (m.axes[a].dof < 0) {
                m.axes[a].dof = d;
                break;
            }
    }
    return m;
}

mm::Configuration spaceMouseStep(const mm::Scene& scene, const SpaceMouseMapping& mapping,
                                 const mm::Configuration& q, const SpaceMouseValues& values,
                                 double seconds) {
    mm::Configuration to = q;
    const double translateRate = scene.size() / 4;
    const double rotateRate = std::numbers::pi / 2;
    for (std::size_t a = 0; a < kSpaceMouseAxes; ++a) {
        const SpaceMouseAxis& axis = mapping.axes[a];
        if (axis.dof < 0 || static_cast<std::size_t>(axis.dof) >= scene.dofs.size()) continue;
        const double deflection = values[a] / kSpaceMouseFullScale;
        if (std::abs(deflection) < kSpaceMouseDeadZone) continue;
        const mm::Dof& dof = scene.dofs[axis.dof];
        const double rate = dof.type == mm::DofType::Rotate ? rotateRate : translateRate;
        double& v = to[static_cast<std::size_t>(axis.dof)];
        v += axis.sign * rate * mapping.sensitivity * deflection * seconds;
        // docs/scene-format.md "Periodic DOFs": a periodic DOF turns on round its seam.
        v = mm::wraps(dof) ? mm::wrapValue(dof, v) : std::clamp(v, dof.lo, dof.hi);
    }
    return to;
}

} // namespace orienteer::ui
