#pragma once
// Outlines drawn over the bodies that collide at the current configuration (the pairs of the
// interference checker's report): red for interiors overlapping, amber for touching. Each body's
// outline is the boundary of its convex pieces — closed polygons in 2-D, the triangle mesh as a
// wireframe in 3-D — or, for a sampled body (BodyGeometry), its contour lines / cross-sections,
// posed like the body itself.
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <QColor>

#include <vtkSmartPointer.h>

#include <vector>

class vtkActor;
class vtkRenderer;

namespace orienteer::ui {

struct SceneGeometry;

class CollisionHighlight {
  public:
    /// Adds hidden outline actors for every moving body and obstacle to `renderer` (which must
    /// outlive this object).
    CollisionHighlight(const mapmakers::Scene& scene, vtkRenderer* renderer);
    /// The same with the bodies' geometry already computed (SceneGeometry::of(scene)).
    CollisionHighlight(const mapmakers::Scene& scene, const SceneGeometry& geometry,
                       vtkRenderer* renderer);

    /// Shows the outlines of the bodies named by the report's colliding pairs (nothing for
    /// nullptr), posed at q.
    void show(const mapmakers::Configuration& q, const mapmakers::CheckReport* report);

    /// Names of the bodies outlined now (moving bodies by Scene::movingName, obstacles by name).
    const std::vector<std::string>& highlighted() const { return highlighted_; }

    static QColor prohibitedColour();
    static QColor contactColour();

  private:
    mapmakers::Scene scene_;
    std::vector<vtkSmartPointer<vtkActor>> moving_;    ///< parallel to Scene::movingBodies()
    std::vector<vtkSmartPointer<vtkActor>> obstacles_; ///< parallel to Scene::obstacles
    std::vector<std::string> highlighted_;
};

} // namespace orienteer::ui
