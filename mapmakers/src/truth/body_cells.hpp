#pragma once
// Each body of a scene as a union of convex cells, decomposed by the ground-truth checker itself
// from the shape tree (docs/scene-format.md "Shapes"), never from the mapmakers' pieces: box and
// hull directly, polygon by ear clipping, union collects, intersection clips by halfspaces,
// difference splits on the subtracted cell's facets, transform places rigidly.
#include "orienteer/mapmakers/scene/scene.hpp"
#include "orienteer/mapmakers/truth/convex_cell.hpp"

#include "mesh_surface.hpp"

#include <stdexcept>
#include <vector>

namespace orienteer::mapmakers::truth {

/// The shape has no union-of-convex-cells form here (a ball inside an intersection or a
/// difference), or a moving body is unbounded.
class CellError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The cells of obstacle `index`: its shape intersected with the workspace box. A 2-D mesh gives
/// one cell per projected triangle; a 3-D mesh goes to `meshes` as its surface (it may not sit
/// inside an intersection or difference, and must lie in the box: the checker does not clip
/// surfaces).
std::vector<ConvexCell> obstacleCells(const Scene& scene, std::size_t index,
                                      std::vector<MeshSurface>& meshes);

/// The cells of a moving body's shape in the body's own frame; 3-D meshes as for obstacles.
std::vector<ConvexCell> movingCells(const Shape& shape, int dims, std::vector<MeshSurface>& meshes);

} // namespace orienteer::mapmakers::truth
