#pragma once
// Bodies as kernel sets in their own frame (thesis §3.2): polytopes as intersections of flats,
// balls as sqrt(Σ (x_i − c_i)²) − r, CSG as min/max, transforms applied to the data exactly.
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/set.hpp"

#include <array>

namespace orienteer::mapmakers {

/// The frame axes a body set is written in (x, y and, in 3-D, z).
struct FrameDims {
    std::array<kernel::Dimension, 3> axes;
    static FrameDims named(const std::string& x, const std::string& y, const std::string& z);
    static FrameDims world(); ///< dimensions "x", "y", "z"
};

/// The shape as a set over `frame` (potential < 0 inside). 2-D shapes use only axes[0..1].
kernel::Set shapeSet(const Shape& shape, int dims, const FrameDims& frame);
/// An obstacle's shape ∩ the workspace box (the shape obstacleSet() maps).
Shape clippedObstacle(const Scene& scene, std::size_t obstacle);
/// An obstacle: its shape ∩ the workspace box, in world dimensions.
kernel::Set obstacleSet(const Scene& scene, std::size_t obstacle, const FrameDims& frame);
/// A moving body's set in its own frame.
kernel::Set movingSet(const Scene& scene, const MovingRef& ref, const FrameDims& frame);

} // namespace orienteer::mapmakers
