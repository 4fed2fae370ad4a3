#pragma once
// How a SpaceMouse (thesis §4: the 6-DOF controller of the Orienteer) drives the configuration:
// each of the device's six axes, in spacenavd's order x, y, z, rx, ry, rz, moves one DOF the
// user chose (or none), at a rate proportional to the deflection and the sensitivity. Pure
// logic, no device: space_mouse.hpp reads the device.
//
// Rates at full deflection (kSpaceMouseFullScale) and sensitivity 1: a quarter of the scene's
// size a second for a translation, 90° a second for a rotation. Deflections under
// kSpaceMouseDeadZone of full scale count as none (a released cap never drifts).
// spacenavd's frame: x right, y up, z into the screen; rotations about those axes.
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <array>
#include <cstddef>

namespace orienteer::ui {

inline constexpr std::size_t kSpaceMouseAxes = 6;
inline constexpr double kSpaceMouseFullScale = 350; ///< spacenavd's typical full deflection
inline constexpr double kSpaceMouseDeadZone = 0.05; ///< fraction of full scale

/// Device axis values of one motion event: x, y, z, rx, ry, rz.
using SpaceMouseValues = std::array<int, kSpaceMouseAxes>;

struct SpaceMouseAxis {
    int dof = -1;    ///< index into Scene::dofs; < 0: the axis drives nothing
    double sign = 1; ///< +1 or −1: which way the DOF goes for a positive deflection
    bool operator==(const SpaceMouseAxis&) const = default;
};

struct SpaceMouseMapping {
    std::array<SpaceMouseAxis, kSpaceMouseAxes> axes;
    double sensitivity = 1;
    bool operator==(const SpaceMouseMapping&) const = default;
};

/// The default: the translations then the rotations of nomad `nomad` — each on the device axis
/// of its own axis where that is free (translate x → x, y → y, z → z, rotate about x/y/z →
/// rx/ry/rz; a 2-D scene is seen from above, so there translate y → z, pushing the cap away
/// from the user, and rotate about z → ry, spinning the cap), the rest on the free translation
/// (rotation) axes in DOF order. A scene without nomads, or `nomad` out of
/// range: its first six DOFs on the six axes in order.
SpaceMouseMapping defaultSpaceMouseMapping(const mapmakers::Scene& scene, std::size_t nomad = 0);

/// Where `q` goes in `seconds` with the device deflected by `values`: each mapped DOF moves by
/// sign × rate × sensitivity × deflection / full scale × seconds, clamped into its range
/// (a periodic DOF wrapped into it).
mapmakers::Configuration spaceMouseStep(const mapmakers::Scene& scene,
                                        const SpaceMouseMapping& mapping,
                                        const mapmakers::Configuration& q,
                                        const SpaceMouseValues& values, double seconds);

} // namespace orienteer::ui
