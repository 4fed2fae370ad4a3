#include "orienteer/ui/scene_editor.hpp"

#include "orienteer/mapmakers/io/scene_file.hpp"
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/configuration_model.hpp"

#include <QPainter>
#include <QUndoCommand>
#include <QUndoStack>

#include <limits>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

namespace {

/// One edit: the scene's JSON before and after. It is pushed already applied (the drag showed
/// it), so its first redo does nothing.
class EditCommand : public QUndoCommand {
  public:
    EditCommand(SceneEditor* editor, std::string before, std::string after, const QString& text)
        : QUndoCommand(text), editor_(editor), before_(std::move(before)),
          after_(std::move(after)) {}
    void undo() override { editor_->show(before_); }
    void redo() override {
        if (applied_) {
            applied_ = false;
            return;
        }
        editor_->show(after_);
    }

  private:
    SceneEditor* editor_;
    std::string before_, after_;
    bool applied_ = true;
};

constexpr double kGrabPixels = 8; ///< how near a corner a press grabs it

} // namespace

SceneEditor::SceneEditor(ConfigurationModel* model, WorkspaceView* view, std::string json,
                         std::string sourcePath, QObject* parent)
    : QObject(parent), model_(model), view_(view), json_(std::move(json)),
      sourcePath_(std::move(sourcePath)), undo_(new QUndoStack(this)), job_(new MapBuildJob(this)) {
    debounce_.setSingleShot(true);
    debounce_.setInterval(kDebounceMs);
    connect(&debounce_, &QTimer::timeout, this, [this] {
        if (building_ == generation_) return; // the build under way (or done) is the latest edit's
        if (job_->running())
            job_->cancel(); // its end starts the build of this edit
        else
            startRebuild();
    });
    connect(job_, &MapBuildJob::finished, this, [this](std::shared_ptr<const mm::CSpaceMap> map) {
        if (building_ != generation_) {
            // Superseded while it ran: the latest edit's build is due.
            if (!debounce_.isActive()) startRebuild();
            return;
        }
        model_->setMap(std::move(map));
        if (wantActSolid_) model_->setActSolid(true);
        wantActSolid_ = false;
        lastEditToMapMs_ = static_cast<double>(sinceEdit_.nsecsElapsed()) / 1e6;
        emit rebuilt();
    });
    connect(job_, &MapBuildJob::cancelled, this, [this] {
        if (building_ != generation_ && !debounce_.isActive()) startRebuild();
    });
    connect(job_, &MapBuildJob::failed, this, [this](const QString& message) {
        if (building_ != generation_) {
            if (!debounce_.isActive()) startRebuild();
            return;
        }
        lastError_ = "rebuilding the map after the edit failed: " + message;
        emit problem(lastError_);
    });
}

SceneEditor::~SceneEditor() {
    if (view_) view_->setEditHandler(nullptr);
}

void SceneEditor::setEditMode(bool on) {
    editMode_ = on;
    drag_.reset();
    view_->setEditHandler(on ? this : nullptr);
    view_->renderNow();
}

void SceneEditor::select(std::optional<std::size_t> obstacle) {
    selected_ = obstacle;
    if (editMode_) view_->renderNow();
}

bool SceneEditor::show(const std::string& json) {
    mm::Scene scene;
    try {
        scene = mm::parseScene(json, sourcePath_);
        scene.path = sourcePath_;
        view_->setScene(scene);
    } catch (const std::exception& e) {
        lastError_ = QString::fromStdString(e.what());
        emit problem(lastError_);
        return false;
    }
    json_ = json;
    ++generation_;
    if (request_) wantActSolid_ = wantActSolid_ || model_->actSolid();
    sinceEdit_.start();
    // Scheduled first, so that a build starting at once runs while the model redraws below (the
    // job's result is queued to this thread, so it always lands after setScene).
    scheduleRebuild(scene);
    // The old map mapped the old scene: it goes now, not when the new one is ready.
    model_->setScene(std::move(scene), nullptr);
    emit edited();
    return true;
}

void SceneEditor::scheduleRebuild(const mm::Scene& scene) {
    if (!request_) return;
    if (!job_->running() && !debounce_.isActive()) {
        // The first edit after a quiet spell builds at once, on the job's thread while this one
        // redraws with direct checks (on two cores the two overlap); edits that follow within
        // kDebounceMs wait for the next quiet spell, the older build cancelled. Measured with
        // tests/bench/ui_edit_bench: a lone edit shows 30 ms sooner.
        startRebuild(&scene);
        debounce_.start();
        return;
    }
    if (job_->running()) job_->cancel(); // superseded
    debounce_.start();
}

void SceneEditor::startRebuild(const mm::Scene* scene) {
    if (!request_ || job_->running()) return;
    building_ = generation_;
    job_->start(scene ? *scene : model_->scene(), *request_);
}

bool SceneEditor::push(const std::string& after, const QString& text) {
    const std::string before = json_;
    if (!show(after)) return false;
    undo_->push(new EditCommand(this, before, after, text));
    return true;
}

namespace {
QString obstacleName(const mm::Scene& scene, std::size_t i) {
    return QString::fromStdString(scene.obstacles.at(i).name);
}
} // namespace

bool SceneEditor::translateObstacle(std::size_t obstacle, const Eigen::Vector3d& delta) {
    const mm::Scene& scene = model_->scene();
    return push(mm::translateObstacle(json_, scene.dims, obstacle, delta),
                "move " + obstacleName(scene, obstacle));
}

bool SceneEditor::moveVertex(std::size_t obstacle, const mm::ShapeVertex& vertex,
                             const Eigen::Vector3d& delta) {
    const mm::Scene& scene = model_->scene();
    return push(mm::moveObstacleVertex(json_, scene.dims, obstacle, vertex, delta),
                "move a corner of " + obstacleName(scene, obstacle));
}

bool SceneEditor::placeObstacle(std::size_t obstacle, const mm::Placement& placement) {
    const mm::Scene& scene = model_->scene();
    return push(mm::placeObstacle(json_, scene.dims, obstacle, placement),
                "place " + obstacleName(scene, obstacle));
}

bool SceneEditor::editPress(QPointF pixel) {
    const mm::Scene& scene = model_->scene();
    if (!editMode_ || scene.dims != 2) return false;
    const Eigen::Vector3d at = view_->worldAt(pixel);
    // A corner within reach first (the selected obstacle's before the others'), then the
    // obstacle under the pointer, the last listed on top.
    const double reach = kGrabPixels * view_->worldPerPixel();
    std::optional<Drag> drag;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
        const std::size_t i = selected_ ? (*selected_ + k) % scene.obstacles.size() : k;
        for (const mm::ShapeVertex& v : mm::obstacleVertices(scene, i)) {
            const double d = (v.world - at).head<2>().norm();
            if (d <= reach && d < best) {
                best = d;
                drag = Drag{i, v, at, json_};
            }
        }
        if (drag) break;
    }
    for (std::size_t i = scene.obstacles.size(); !drag && i-- > 0;) {
        std::vector<mm::ConvexPiece> pieces;
        try {
            pieces = mm::obstaclePieces(scene, i);
        } catch (const std::exception&) {
            continue; // no pieces (a curved difference): not pickable
        }
        for (const mm::ConvexPiece& piece : pieces)
            if (piece.contains(at)) {
                drag = Drag{i, std::nullopt, at, json_};
                break;
            }
    }
    if (!drag) return false;
    drag_ = std::move(drag);
    selected_ = drag_->obstacle;
    view_->renderNow();
    return true;
}

void SceneEditor::editMove(QPointF pixel) {
    if (!drag_) return;
    const mm::Scene& scene = model_->scene();
    const Eigen::Vector3d delta = view_->worldAt(pixel) - drag_->start;
    // Always from the JSON the drag began with: one drag is one change of each number.
    const std::string next =
        drag_->vertex ? mm::moveObstacleVertex(drag_->before, scene.dims, drag_->obstacle,
                                               *drag_->vertex, delta)
                      : mm::translateObstacle(drag_->before, scene.dims, drag_->obstacle, delta);
    if (next != json_) show(next); // an invalid shape is refused: the last valid one stays
}

void SceneEditor::editRelease(QPointF pixel) {
    if (!drag_) return;
    editMove(pixel);
    const Drag drag = std::move(*drag_);
    drag_.reset();
    if (json_ == drag.before) return;
    const QString name = obstacleName(model_->scene(), drag.obstacle);
    undo_->push(new EditCommand(this, drag.before, json_,
                                drag.vertex ? "move a corner of " + name : "move " + name));
}

void SceneEditor::paintOverlay(QPainter& painter) {
    const mm::Scene& scene = model_->scene();
    if (!editMode_ || scene.dims != 2 || !selected_ || *selected_ >= scene.obstacles.size()) return;
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(QColor(20, 20, 20), 1.5));
    painter.setBrush(QColor(255, 255, 255));
    for (const mm::ShapeVertex& v : mm::obstacleVertices(scene, *selected_))
        painter.drawRect(QRectF(view_->pixelAt(v.world) - QPointF(4, 4), QSizeF(8, 8)));
}

} // namespace orienteer::ui
