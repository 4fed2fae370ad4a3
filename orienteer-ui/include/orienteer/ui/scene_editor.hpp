#pragma once
// Live editing of the scene (thesis §9.7: "maps of most scenes build in milliseconds, so a
// designer can edit the scene and watch the map follow"). With edit mode on, a drag in the 2-D
// workspace view moves an obstacle, or one corner of a hull or polygon in it; a placement (x, y,
// z and rotations) can be typed for any obstacle, 2-D or 3-D (PlacementDialog). Every edit is an
// edit of the scene file's JSON (mapmakers/io/scene_edit.hpp), parsed again, so what File ▸ Save
// scene as… writes is exactly the scene shown.
//
// After an edit the bodies stay where they are; the old map (of the old scene) goes at once, so
// the indicator falls back to the direct interference test (or "unknown") rather than answer
// from a map of another scene. When a map was shown, the same method is rebuilt on a worker
// thread: at once for an edit after a quiet spell, else debounced (kDebounceMs, 30 ms, after
// the last edit), and cancelled when a newer edit supersedes it; the map of the latest edit alone
// is ever shown. Each drag and each typed placement is one step of the undo stack; undo and redo
// rebuild as an edit does.
#include "orienteer/mapmakers/io/scene_edit.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"
#include "orienteer/ui/map_build_job.hpp"
#include "orienteer/ui/workspace_view.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include <optional>
#include <string>

class QUndoStack;

namespace orienteer::ui {

class ConfigurationModel;

class SceneEditor : public QObject, public WorkspaceEditHandler {
    Q_OBJECT
  public:
    /// Edits the scene of `model` (shown by `view`; both must outlive the editor), whose file
    /// JSON is `json`; `sourcePath` names it in errors and resolves relative mesh paths.
    SceneEditor(ConfigurationModel* model, WorkspaceView* view, std::string json,
                std::string sourcePath, QObject* parent = nullptr);
    ~SceneEditor() override;

    /// The scene as scene-file JSON, edits included.
    const std::string& json() const { return json_; }
    QUndoStack* undoStack() const { return undo_; }

    /// Edit mode: drags in the 2-D workspace view edit obstacles (off: they pan).
    void setEditMode(bool on);
    bool editMode() const { return editMode_; }

    /// What an edit rebuilds: the method of the map shown (nullopt: no map, nothing to build).
    void setRebuild(std::optional<MapBuildRequest> request) { request_ = std::move(request); }
    const std::optional<MapBuildRequest>& rebuild() const { return request_; }
    /// A rebuild is waiting for its debounce or running.
    /// A build of the latest edit is due or running (the debounce of an edit whose build already
    /// ran is not pending).
    bool rebuildPending() const {
        return (debounce_.isActive() && building_ != generation_) || job_->running();
    }
    MapBuildJob* rebuildJob() const { return job_; }
    /// Milliseconds from the latest edit to its map being shown (−1 before the first).
    double lastEditToMapMs() const { return lastEditToMapMs_; }
    static constexpr int kDebounceMs = 30;

    /// The edits, each one undo step; false (and lastError()) when the edited scene is invalid.
    bool translateObstacle(std::size_t obstacle, const Eigen::Vector3d& delta);
    bool moveVertex(std::size_t obstacle, const mapmakers::ShapeVertex& vertex,
                    const Eigen::Vector3d& delta);
    bool placeObstacle(std::size_t obstacle, const mapmakers::Placement& placement);
    /// The obstacle last pressed in the view (its corners are drawn in edit mode).
    std::optional<std::size_t> selected() const { return selected_; }
    void select(std::optional<std::size_t> obstacle);
    const QString& lastError() const { return lastError_; }

    /// Shows `json` as the scene (undo and redo come here). False when it does not parse.
    bool show(const std::string& json);

    bool editPress(QPointF pixel) override;
    void editMove(QPointF pixel) override;
    void editRelease(QPointF pixel) override;
    void paintOverlay(QPainter& painter) override;

  signals:
    /// The scene changed (an edit, an undo or a redo); the map is gone until rebuilt.
    void edited();
    /// The rebuilt map of the latest edit is shown.
    void rebuilt();
    /// An edit was refused (invalid shape) or a rebuild failed.
    void problem(const QString& message);

  private:
    bool push(const std::string& after, const QString& text);
    void scheduleRebuild(const mapmakers::Scene& scene);
    /// Builds the map of `scene`, or of the model's scene when null.
    void startRebuild(const mapmakers::Scene* scene = nullptr);

    ConfigurationModel* model_;
    QPointer<WorkspaceView> view_;
    std::string json_;
    std::string sourcePath_;
    QUndoStack* undo_;
    bool editMode_ = false;
    std::optional<std::size_t> selected_;
    QString lastError_;

    struct Drag {
        std::size_t obstacle = 0;
        std::optional<mapmakers::ShapeVertex> vertex; ///< a corner, or the whole obstacle
        Eigen::Vector3d start = Eigen::Vector3d::Zero();
        std::string before; ///< the JSON when the drag began
    };
    std::optional<Drag> drag_;

    std::optional<MapBuildRequest> request_;
    MapBuildJob* job_;
    QTimer debounce_;
    unsigned generation_ = 0; ///< counts the scenes shown
    unsigned building_ = 0;   ///< the generation the running build maps
    bool wantActSolid_ = false;
    QElapsedTimer sinceEdit_;
    double lastEditToMapMs_ = -1;
};

} // namespace orienteer::ui
