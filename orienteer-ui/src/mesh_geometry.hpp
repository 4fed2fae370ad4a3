#pragma once
// Mesh shapes drawn with their own triangles (docs/scene-format.md "Meshes"): the repaired
// surface in 3-D, the projected faces (whose union is the footprint) in 2-D — not the convex
// pieces, which in 3-D may be hulls holding more than the mesh ("decompose": "auto").
#include "orienteer/ui/body_geometry.hpp"

#include <optional>

namespace orienteer::ui {

/// The body's geometry with every mesh leaf as triangles (BodyGeometry::mesh) and the rest of
/// the shape as convex pieces, or nullopt when the shape has no mesh or has one inside an
/// intersection or difference (then the whole shape is drawn from its pieces). `clip`, when
/// given (obstacles), is the workspace box. Throws PieceError as convexPieces does.
std::optional<BodyGeometry> meshBodyGeometry(const mapmakers::Shape& shape, int dims,
                                             const Eigen::AlignedBox3d* clip);

} // namespace orienteer::ui
