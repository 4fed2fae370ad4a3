#include "orienteer/ui/workspace_view.hpp"

#include "orienteer/ui/body_geometry.hpp"
#include "orienteer/ui/collision_highlight.hpp"
#include "orienteer/ui/design_geometry.hpp"
#include "orienteer/ui/offscreen_renderer.hpp"
#include "orienteer/ui/workspace_picture.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QResizeEvent>
#include <QWheelEvent>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <exception>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

namespace {
QSize atLeastOne(QSize s) {
    return QSize(std::max(1, s.width()), std::max(1, s.height()));
}
} // namespace

WorkspaceView::WorkspaceView(const mm::Scene& scene, QWidget* parent)
    : WorkspaceView(scene, SceneGeometry::of(scene), parent) {}

WorkspaceView::WorkspaceView(const mm::Scene& scene, const SceneGeometry& geometry, QWidget* parent)
    : ImageView(parent), scene_(scene),
      renderer_(std::make_unique<OffscreenRenderer>(atLeastOne(size()))),
      picture_(std::make_unique<WorkspacePicture>(scene_, geometry, renderer_->renderer())),
      highlight_(std::make_unique<CollisionHighlight>(scene_, geometry, renderer_->renderer())) {
    // `geometry` is the scene's own design: each parameter at its value.
    for (const mm::Parameter& p : scene_.parameters)
        design_.push_back(p.value);
    setMinimumSize(200, 150);
    setFocusPolicy(Qt::ClickFocus);
    setToolTip(scene_.dims == 2 ? "Drag to pan, wheel to zoom" : "Drag to orbit, wheel to zoom");
    resetView();
}

WorkspaceView::~WorkspaceView() = default;

void WorkspaceView::showConfiguration(const mm::Configuration& q, const mm::CheckReport* report) {
    if (!scene_.parameters.empty() && q.size() == scene_.dimension()) {
        const std::vector<double> values = designValues(scene_, q);
        if (values != design_) drawDesign(values);
    }
    picture_->pose(q);
    highlight_->show(q, report);
    renderNow();
}

void WorkspaceView::drawDesign(const std::vector<double>& values) {
    SceneGeometry geometry;
    try {
        geometry = designGeometry(scene_, values);
    } catch (const std::exception&) {
        // designAt refused the values (outside the ranges): keep drawing the last design.
        return;
    }
    // The picture and the highlight own every actor of the renderer: both are made afresh over
    // the new shapes, posed (and outlined) by the caller; the camera is the renderer's and stays.
    vtkRenderer* renderer = renderer_->renderer();
    highlight_.reset();
    picture_.reset();
    renderer->RemoveAllViewProps();
    picture_ = std::make_unique<WorkspacePicture>(scene_, geometry, renderer);
    highlight_ = std::make_unique<CollisionHighlight>(scene_, geometry, renderer);
    if (!ghosts_.empty()) picture_->setGhosts(ghosts_);
    design_ = values;
}

void WorkspaceView::setGhosts(const std::vector<mm::Configuration>& poses) {
    ghosts_ = poses;
    picture_->setGhosts(poses);
    renderNow();
}

std::size_t WorkspaceView::ghostCount() const {
    return picture_->ghostCount();
}

void WorkspaceView::resetView() {
    userCamera_ = false;
    picture_->frame(atLeastOne(size()));
    renderNow();
}

void WorkspaceView::renderNow() {
    const QSize s = atLeastOne(size());
    if (renderer_->size() != s) renderer_->resize(s);
    if (scene_.dims == 3) renderer_->renderer()->ResetCameraClippingRange();
    QImage image = renderer_->render();
    if (editHandler_) {
        QPainter painter(&image);
        editHandler_->paintOverlay(painter);
    }
    setImage(image);
}

void WorkspaceView::setScene(const mm::Scene& scene) {
    const SceneGeometry geometry = SceneGeometry::of(scene); // first: throws leave the view
    scene_ = scene;
    // The camera belongs to the renderer: removing the actors keeps it (and the user's view).
    vtkRenderer* renderer = renderer_->renderer();
    renderer->RemoveAllViewProps();
    picture_ = std::make_unique<WorkspacePicture>(scene_, geometry, renderer);
    highlight_ = std::make_unique<CollisionHighlight>(scene_, geometry, renderer);
}

void WorkspaceView::setEditHandler(WorkspaceEditHandler* handler) {
    editHandler_ = handler;
    editing_ = false;
}

double WorkspaceView::worldPerPixel() const {
    // Parallel scale is half the visible height in world units.
    return 2 * renderer_->renderer()->GetActiveCamera()->GetParallelScale() / std::max(1, height());
}

Eigen::Vector3d WorkspaceView::worldAt(QPointF pixel) const {
    double f[3];
    renderer_->renderer()->GetActiveCamera()->GetFocalPoint(f);
    const double k = worldPerPixel();
    return {f[0] + (pixel.x() - width() / 2.0) * k, f[1] - (pixel.y() - height() / 2.0) * k, 0};
}

QPointF WorkspaceView::pixelAt(const Eigen::Vector3d& world) const {
    double f[3];
    renderer_->renderer()->GetActiveCamera()->GetFocalPoint(f);
    const double k = worldPerPixel();
    return {width() / 2.0 + (world.x() - f[0]) / k, height() / 2.0 - (world.y() - f[1]) / k};
}

void WorkspaceView::dragBy(QPoint pixels) {
    userCamera_ = true;
    vtkCamera* camera = renderer_->renderer()->GetActiveCamera();
    if (scene_.dims == 2) {
        // Parallel scale is half the visible height in world units.
        const double k = 2 * camera->GetParallelScale() / std::max(1, height());
        double f[3], p[3];
        camera->GetFocalPoint(f);
        camera->GetPosition(p);
        const double dx = -pixels.x() * k, dy = pixels.y() * k;
        camera->SetFocalPoint(f[0] + dx, f[1] + dy, f[2]);
        camera->SetPosition(p[0] + dx, p[1] + dy, p[2]);
    } else {
        camera->Azimuth(-0.4 * pixels.x());
        camera->Elevation(0.4 * pixels.y());
        camera->OrthogonalizeViewUp();
    }
    renderNow();
}

void WorkspaceView::zoomBy(double factor) {
    if (!(factor > 0)) return;
    userCamera_ = true;
    vtkCamera* camera = renderer_->renderer()->GetActiveCamera();
    if (scene_.dims == 2)
        camera->SetParallelScale(camera->GetParallelScale() / factor);
    else
        camera->Dolly(factor);
    renderNow();
}

void WorkspaceView::resizeEvent(QResizeEvent* event) {
    ImageView::resizeEvent(event);
    // Until the user moves the camera, the view keeps framing the whole workspace box.
    if (userCamera_)
        renderNow();
    else
        resetView();
}

void WorkspaceView::mousePressEvent(QMouseEvent* event) {
    lastMouse_ = event->position().toPoint();
    editing_ = editHandler_ && event->button() == Qt::LeftButton &&
               editHandler_->editPress(event->position());
    event->accept();
}

void WorkspaceView::mouseReleaseEvent(QMouseEvent* event) {
    if (editing_ && event->button() == Qt::LeftButton) {
        editing_ = false;
        editHandler_->editRelease(event->position());
    }
    event->accept();
}

void WorkspaceView::mouseMoveEvent(QMouseEvent* event) {
    if (!(event->buttons() & Qt::LeftButton)) return;
    if (editing_) {
        editHandler_->editMove(event->position());
        event->accept();
        return;
    }
    const QPoint now = event->position().toPoint();
    dragBy(now - lastMouse_);
    lastMouse_ = now;
    event->accept();
}

void WorkspaceView::wheelEvent(QWheelEvent* event) {
    const double notches = event->angleDelta().y() / 120.0;
    if (notches != 0) zoomBy(std::pow(1.15, notches));
    event->accept();
}

} // namespace orienteer::ui
