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
};

} // namespace orienteer::ui
