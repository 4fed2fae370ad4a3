#pragma once
// The workspace drawn with VTK: the workspace box, the obstacles (clipped to it,
// docs/scene-format.md "Workspace") and every moving body posed at a configuration. Mesh shapes
// are their own triangles (docs/scene-format.md "Meshes"); other polytopes are exact meshes of
// their convex pieces (docs/architecture.md "Rendering"); balls are fine polygons /
// spheres; shapes with no convex pieces (curved differences) are contours of their sampled kernel
// sets (BodyGeometry). 2-D scenes are seen from +z with a parallel camera and flat colours; 3-D
// scenes from an oblique perspective, lit.
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <Eigen/Geometry>

#include <QColor>
#include <QSize>

#include <vtkSmartPointer.h>

#include <vector>

class vtkActor;
class vtkRenderer;

namespace orienteer::ui {

struct SceneGeometry;

class WorkspacePicture {
  public:
    /// Adds the scene's actors to `renderer` (which must outlive this object) and poses the
    /// bodies at the scene's initial configuration.
    WorkspacePicture(const mapmakers::Scene& scene, vtkRenderer* renderer);
    /// The same with the bodies' geometry already computed (SceneGeometry::of(scene)).
    WorkspacePicture(const mapmakers::Scene& scene, const SceneGeometry& geometry,
                     vtkRenderer* renderer);

    /// Moves every moving body to its pose at q (q must have Scene::dimension() values).
    void pose(const mapmakers::Configuration& q);

    /// Ghosts: translucent copies of every moving body, one set posed at each of `poses` (a
    /// planned path's points; empty removes them). In 2-D they lie beneath the bodies, above the
    /// obstacles.
    void setGhosts(const std::vector<mapmakers::Configuration>& poses);
    std::size_t ghostCount() const { return ghostPoses_; }
    /// How opaque a ghost is (0 clear, 1 solid).
    static constexpr double kGhostOpacity = 0.35;

    /// The world box of moving body `i` (Scene::movingBodies() order) as drawn and posed now.
    Eigen::AlignedBox3d movingBounds(std::size_t i) const;

    /// Points the camera so the whole workspace box fits an image of `size`.
    void frame(QSize size);

    /// Colours as drawn (2-D scenes show them exactly; 3-D ones shade them).
    static QColor backgroundColour();
    static QColor workspaceColour();
    static QColor obstacleColour();
    /// The colour of the `index`-th moving body (Scene::movingBodies(): nomads, then every
    /// manipulator's links), so each nomad and each link has its own.
    static QColor bodyColour(std::size_t index);

  private:
    mapmakers::Scene scene_;
    vtkRenderer* renderer_;
    std::vector<vtkSmartPointer<vtkActor>> moving_; ///< parallel to Scene::movingBodies()
    std::vector<vtkSmartPointer<vtkActor>> ghosts_;
    std::size_t ghostPoses_ = 0;
    double layer_ = 0; ///< 2-D: the z spacing of the drawing layers
};

} // namespace orienteer::ui
