#pragma once
// Body sets over design parameters for the omnimodel (docs/scene-format.md "Design parameters",
// thesis §9.7). Private to omnimodel/.
//
// Shapes are affine in the parameters, so the design at the parameters' values and the designs
// at each end of each range have the same shape tree, only numbers differ, each linearly in the
// parameter. liftOverParameters() builds a body's set from the three trees side by side, every
// number the set needs written as its affine function of the parameter dimensions
// `param.<name>`: a face n·p + d(w) ≤ 0 keeps its normal n (matched between the designs) and
// becomes a flat over the parameter dimensions too; a ball's centre and radius, a cylinder's
// axis point, radius and length become affine expressions. The result is the exact set of every
// design in the ranges, so interval evaluation over a C-box bounds it over the box's parameter
// intervals too.
#include "orienteer/mapmakers/scene/body_sets.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/kernel/set.hpp"

#include <functional>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

/// A design's set, or why the omnimodel cannot map a parameter of it.
class DesignSetError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

/// The designs at each end of each parameter's range (the others at their values).
struct DesignRange {
    std::vector<Scene> lo, hi; ///< one per Scene::parameters
};
DesignRange designRange(const Scene& scene);

/// The set of the shape shapeOf(design) picks (over the world axes "x", "y"(, "z"), as
/// body_sets.hpp) as a function of the parameter dimensions too. Throws DesignSetError naming
/// `what` (a body) and the parameter when a face turns, a piece appears or a number does not
/// move on a straight line over the range.
kernel::Set liftOverParameters(const Scene& scene, const DesignRange& range,
                               const std::function<Shape(const Scene&)>& shapeOf,
                               const std::string& what);

} // namespace orienteer::mapmakers
