#pragma once
// What the workspace view draws for one body: its mesh shapes as their own triangles
// (docs/scene-format.md "Meshes": 3-D the repaired surface, 2-D the projected faces that make up
// the footprint), the rest as its exact convex pieces when it has them
// (mapmakers::convexPieces), otherwise — curved intersections and differences such as the
// bitten sphere of thesis §5.12, which no union of convex pieces represents — a contour of the
// body's kernel set (mapmakers/body_sets.hpp) sampled on a regular grid: potential < 0 is the
// body, the zero level set its boundary, linearly interpolated between grid points.
//
// 2-D sampled bodies are the filled region (the grid's squares clipped to potential ≤ 0) at
// z = 0 and its boundary lines; 3-D ones the zero isosurface (flying edges, decimated, with
// normals) and three cross-sections through the centre of the body's box as outlines.
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/kernel/set.hpp"

#include <Eigen/Geometry>

#include <vtkSmartPointer.h>

#include <vector>

class vtkPolyData;

namespace orienteer::ui {

struct BodyGeometry {
    /// True when the body is drawn from its sampled set (pieces is then empty).
    bool sampled = false;
    std::vector<mapmakers::ConvexPiece> pieces;
    vtkSmartPointer<vtkPolyData> surface; ///< sampled: 2-D filled triangles / 3-D isosurface
    vtkSmartPointer<vtkPolyData> outline; ///< sampled: boundary lines (2-D) / sections (3-D)
    /// The triangles of the body's mesh shapes (null when it has none; `pieces` then holds
    /// only its other parts), and their outline: 2-D the footprint's pieces at z = 0, 3-D the
    /// sharp and open edges.
    vtkSmartPointer<vtkPolyData> mesh;
    vtkSmartPointer<vtkPolyData> meshOutline;
};

/// Grid points along the longest side of a sampled body's box (2-D, 3-D).
struct SamplingResolution {
    int cells2d = 320;
    int cells3d = 72;
};

/// The drawn geometry of obstacle `i` (clipped to the workspace box) and of a moving body in its
/// own frame. Never throws PieceError: a shape without convex pieces is sampled.
BodyGeometry obstacleGeometry(const mapmakers::Scene& scene, std::size_t i,
                              SamplingResolution resolution = {});
BodyGeometry movingGeometry(const mapmakers::Scene& scene, const mapmakers::MovingRef& ref,
                            SamplingResolution resolution = {});

/// The geometry of every obstacle and moving body of a scene, computed once and shared by the
/// picture and the collision highlight.
struct SceneGeometry {
    std::vector<BodyGeometry> obstacles; ///< parallel to Scene::obstacles
    std::vector<BodyGeometry> moving;    ///< parallel to Scene::movingBodies()
    static SceneGeometry of(const mapmakers::Scene& scene, SamplingResolution resolution = {});
};

/// Samples `set` (over the world axes x, y[, z]) on a grid covering `box` (grown by two cells
/// each side, so a closed body's boundary closes) with `cells` cells along the longest side and
/// contours it as described above. Exposed for tests.
BodyGeometry contourSet(const kernel::Set& set, int dims, const Eigen::AlignedBox3d& box,
                        int cells);

} // namespace orienteer::ui
