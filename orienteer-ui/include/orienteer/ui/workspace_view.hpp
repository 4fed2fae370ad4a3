#pragma once
// The workspace view of the Orienteer window: the scene at the current configuration, rendered
// off-screen by VTK (docs/architecture.md "Rendering") at the widget's size and shown 1:1. 2-D
// scenes are seen top-down (drag pans, wheel zooms); 3-D scenes through an orbiting camera (drag
// orbits, wheel zooms). Bodies that collide are outlined (CollisionHighlight). In a scene with
// design parameters the bodies are drawn as the design of the configuration shown: when its
// parameter values change, the shapes are rebuilt at them (design_geometry.hpp).
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/ui/image_view.hpp"

#include <QPoint>
#include <QPointF>

#include <Eigen/Core>

#include <memory>
#include <vector>

class QPainter;

namespace orienteer::ui {

class CollisionHighlight;
struct SceneGeometry;
class OffscreenRenderer;
class WorkspacePicture;

/// Takes the workspace view's mouse for editing the scene (SceneEditor): a press it takes starts
/// an edit instead of a camera move.
class WorkspaceEditHandler {
  public:
    virtual ~WorkspaceEditHandler() = default;
    /// True when the press at `pixel` starts an edit (then the drag and release come here too).
    virtual bool editPress(QPointF pixel) = 0;
    virtual void editMove(QPointF pixel) = 0;
    virtual void editRelease(QPointF pixel) = 0;
    /// Draws over every rendered image (handles, the selection).
    virtual void paintOverlay(QPainter& painter) = 0;
};

class WorkspaceView : public ImageView {
    Q_OBJECT
  public:
    /// Throws RenderError (no OSMesa). Every shape is drawable (BodyGeometry samples the ones
    /// without convex pieces).
    explicit WorkspaceView(const mapmakers::Scene& scene, QWidget* parent = nullptr);
    WorkspaceView(const mapmakers::Scene& scene, const SceneGeometry& geometry,
                  QWidget* parent = nullptr);
    ~WorkspaceView() override;

    /// Poses the bodies at q, outlines the colliding ones of `report` (may be null) and
    /// renders. Bodies are redrawn first when q's design parameters differ from those drawn.
    void showConfiguration(const mapmakers::Configuration& q, const mapmakers::CheckReport* report);
    /// Translucent ghosts of the bodies at `poses` (WorkspacePicture::setGhosts; empty: none),
    /// shown from the next render on.
    void setGhosts(const std::vector<mapmakers::Configuration>& poses);
    std::size_t ghostCount() const;
    /// The camera that frames the whole workspace box.
    void resetView();
    /// Renders at the widget's current size now (also done on resize).
    void renderNow();

    /// Camera moves, as the mouse does them: pan by a pixel offset (2-D) or orbit by it (3-D);
    /// zoom by a factor (> 1 magnifies).
    void dragBy(QPoint pixels);
    void zoomBy(double factor);

    const CollisionHighlight& highlight() const { return *highlight_; }
    const WorkspacePicture& picture() const { return *picture_; }
    /// The design parameters' values the bodies are drawn at (docs/scene-format.md "Design
    /// parameters"; empty without parameters).
    const std::vector<double>& design() const { return design_; }

    /// Draws an edited scene (the same moving bodies, other obstacles) in place of the old one;
    /// the camera stays. Renders at the next showConfiguration.
    void setScene(const mapmakers::Scene& scene);
    /// The edit handler (null: none) takes the left button first; it must outlive the view or
    /// be reset to null.
    void setEditHandler(WorkspaceEditHandler* handler);
    /// 2-D: the world point (z = 0) under a pixel of the image, and back; world units a pixel.
    Eigen::Vector3d worldAt(QPointF pixel) const;
    QPointF pixelAt(const Eigen::Vector3d& world) const;
    double worldPerPixel() const;

  protected:
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

  private:
    /// Rebuilds the bodies' shapes at the design `values`; the camera and ghosts stay.
    void drawDesign(const std::vector<double>& values);

    mapmakers::Scene scene_;
    std::unique_ptr<OffscreenRenderer> renderer_;
    std::unique_ptr<WorkspacePicture> picture_;
    std::unique_ptr<CollisionHighlight> highlight_;
    std::vector<double> design_;                   ///< the parameter values drawn
    std::vector<mapmakers::Configuration> ghosts_; ///< setGhosts' poses, kept for a redraw
    QPoint lastMouse_;
    bool userCamera_ = false; ///< panned / orbited / zoomed since the last resetView
    WorkspaceEditHandler* editHandler_ = nullptr;
    bool editing_ = false; ///< the left button's drag belongs to the edit handler
};

} // namespace orienteer::ui
