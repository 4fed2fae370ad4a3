#pragma once
// Coordinate axes and elementary rotations, shared by the kernel's sweeps (sweep.hpp: the angle
// is a DOF dimension) and the scene's shapes (mapmakers scene/shape.hpp: the angle is a number).
// An elementary rotation is right-handed: counter-clockwise seen from the positive axis.
#include <cstdint>

namespace orienteer::kernel {

enum class Axis : std::uint8_t { X, Y, Z };

/// One step of a rotation sequence R = R_1 R_2 … R_k (in listed order): the rotation about
/// `axis` by `angle`, a Dimension (a coordinate of C-space, kernel sweeps) or a double (a fixed
/// angle in radians, scene transforms).
template <class Angle> struct AxisRotation {
    Axis axis = Axis::Z;
    Angle angle{};
};

} // namespace orienteer::kernel
