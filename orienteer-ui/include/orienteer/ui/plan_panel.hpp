#pragma once
// The Plan panel (thesis §9.6.2; docs/cspace.md "cspace plan"): a start and a goal — each from
// the current configuration, the goal also from the scene's `goal` — and Plan, which runs the
// map's planner in the background (PlanJob) with a busy bar and Cancel. The outcome is one line:
// "path: N waypoints, length L", "no path: why" or "undecided: why", as `cspace plan` prints it.
//
// A path found is shown three ways: ghosts of the bodies at a few points along it in the
// workspace view, a polyline in the C-space slice, and the bodies themselves placed along it
// by the path slider (arc length of the short-way segments, so a periodic DOF turns the short
// way round) or by Play, which runs the slider from start to goal. Export writes it as the CSV
// of `cspace plan -o` (atomically). A proof that no path exists shows its wall — the prohibited
// cells round the start's component — over the slice.
//
// A new map clears the outcome: it was planned on the old one.
#include "orienteer/mapmakers/motion/plan.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"

#include <QElapsedTimer>
#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QTimer;

namespace orienteer::ui {

class ConfigurationModel;
class CSpaceSliceView;
class PlanJob;
class WorkspaceView;

class PlanPanel : public QWidget {
    Q_OBJECT
  public:
    /// Ghost poses along a found path (its two ends included).
    static constexpr int kGhosts = 7;
    /// The path slider's ticks from start (0) to goal.
    static constexpr int kSliderTicks = 1000;
    /// Play runs the slider from start to goal in this many milliseconds.
    static constexpr int kPlayMilliseconds = 4000;

    /// Follows `model`; draws on `view` and `slice` (either may be null). All must outlive it.
    PlanPanel(ConfigurationModel* model, WorkspaceView* view, CSpaceSliceView* slice,
              QWidget* parent = nullptr);
    /// Cancels a running plan and waits for it.
    ~PlanPanel() override;

    const mapmakers::Configuration& start() const { return start_; }
    const std::optional<mapmakers::Configuration>& goal() const { return goal_; }
    void setStart(const mapmakers::Configuration& q);
    void setGoal(const mapmakers::Configuration& q);
    /// The scene's `goal` as the goal; false when the scene has none.
    bool useSceneGoal();

    /// Starts planning from start() to goal(); false (the reason in the outcome line) without a
    /// map or a goal, or while a plan runs.
    bool plan();
    void cancel();
    PlanJob* job() const { return job_; }
    /// The last outcome (nullopt: none yet, or cleared by a new map, a failure or Cancel).
    const std::optional<mapmakers::PlanResult>& result() const { return result_; }

    /// Places the bodies at `fraction` (0 start, 1 goal) of the found path's length.
    void placeAlongPath(double fraction);
    /// The configuration there (a path must have been found).
    mapmakers::Configuration pointAlongPath(double fraction) const;
    void setPlaying(bool on);
    bool playing() const;

    /// Writes the found path as `cspace plan -o` does. Throws mapmakers::SceneWriteError (the
    /// file cannot be written), std::logic_error (no path).
    void exportPath(const QString& path) const;
    bool tryExportPath(const QString& path);
    void exportDialog();

    QLabel* outcomeLabel() const { return outcome_; }
    QPushButton* planButton() const { return planButton_; }
    QPushButton* cancelButton() const { return cancelButton_; }
    QPushButton* exportButton() const { return exportButton_; }
    QPushButton* playButton() const { return playButton_; }
    QSlider* pathSlider() const { return slider_; }
    QProgressBar* busyBar() const { return busy_; }

  signals:
    /// After each plan: "found", "no path", "undecided", "cancelled" or the error.
    void planEnded(const QString& outcome);
    void errorOccurred(const QString& title, const QString& message);

  private:
    void showResult(const mapmakers::PlanResult& r);
    void clearResult(const QString& outcome);
    void refresh();
    QString describe(const mapmakers::Configuration& q) const;

    ConfigurationModel* model_;
    WorkspaceView* view_;
    CSpaceSliceView* slice_;
    PlanJob* job_;
    mapmakers::Configuration start_;
    std::optional<mapmakers::Configuration> goal_;
    std::optional<mapmakers::PlanResult> result_;
    std::vector<double> along_; ///< arc length at each waypoint of the found path
    QLabel* startLabel_ = nullptr;
    QLabel* goalLabel_ = nullptr;
    QLabel* outcome_ = nullptr;
    QDoubleSpinBox* timeLimit_ = nullptr;
    QPushButton* planButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QPushButton* sceneGoal_ = nullptr;
    QPushButton* exportButton_ = nullptr;
    QPushButton* playButton_ = nullptr;
    QSlider* slider_ = nullptr;
    QProgressBar* busy_ = nullptr;
    QTimer* player_ = nullptr;
    QElapsedTimer playClock_;
    int playFrom_ = 0; ///< the slider's value when Play was pressed
};

} // namespace orienteer::ui
