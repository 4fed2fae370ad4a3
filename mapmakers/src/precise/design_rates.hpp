#pragma once
// The rates at which the convex pieces of a parameterised scene move with its design parameters
// (docs/scene-format.md "Design parameters", thesis §9.7). Private to precise/.
#include "orienteer/mapmakers/scene/convex_pieces.hpp"

#include <functional>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

/// The designs at each end of each parameter's range (the others at their values), parsed once
/// and shared by every body.
struct DesignEnds {
    std::vector<Scene> lo, hi; ///< one per Scene::parameters
};
DesignEnds designEnds(const Scene& scene);

/// Fills vertexRates and offsetRates of `pieces` (the pieces of one body of `scene`, taken by
/// `piecesOf` from a design). Shapes are affine in the parameters, so a piece whose faces keep
/// their normals over a parameter's range moves exactly as v + (p − p0) rate: the rate is the
/// difference between the two ends. Throws PreciseMapError naming `what` when the pieces of the
/// ends do not match the design's one for one (a face turns, a piece appears), since the contact
/// terms would then not be affine in the parameter.
void attachDesignRates(const Scene& scene, const DesignEnds& ends,
                       const std::function<std::vector<ConvexPiece>(const Scene&)>& piecesOf,
                       std::vector<ConvexPiece>& pieces, const std::string& what);

} // namespace orienteer::mapmakers
