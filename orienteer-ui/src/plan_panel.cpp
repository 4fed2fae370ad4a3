#include "orienteer/ui/plan_panel.hpp"

#include "orienteer/mapmakers/io/path_csv.hpp"
#include "orienteer/mapmakers/io/scene_file.hpp"
#include "orienteer/mapmakers/periodic.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"
#include "orienteer/ui/plan_job.hpp"
#include "orienteer/ui/workspace_view.hpp"

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

namespace {
constexpr int kPlayTickMs = 30;
} // namespace

PlanPanel::PlanPanel(ConfigurationModel* model, WorkspaceView* view, CSpaceSliceView* slice,
                     QWidget* parent)
    : QWidget(parent), model_(model), view_(view), slice_(slice), job_(new PlanJob(this)),
      start_(model->configuration()) {
    auto* layout = new QVBoxLayout(this);
    auto* ends = new QGridLayout;
    startLabel_ = new QLabel(this);
    goalLabel_ = new QLabel(this);
    for (QLabel* l : {startLabel_, goalLabel_}) {
        l->setWordWrap(true);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    auto* startHere = new QPushButton("Current", this);
    startHere->setObjectName("startHere");
    startHere->setToolTip("Start from the current configuration");
    auto* goalHere = new QPushButton("Current", this);
    goalHere->setObjectName("goalHere");
    goalHere->setToolTip("Plan to the current configuration");
    sceneGoal_ = new QPushButton("Scene goal", this);
    sceneGoal_->setObjectName("sceneGoal");
    sceneGoal_->setToolTip("Plan to the scene's goal configuration");
    // Each end's buttons on its own row and its values beneath, wrapping: the panel stays
    // narrow however many DOFs the scene has.
    ends->addWidget(new QLabel("Start", this), 0, 0);
    ends->addWidget(startHere, 0, 2);
    ends->addWidget(startLabel_, 1, 0, 1, 3);
    ends->addWidget(new QLabel("Goal", this), 2, 0);
    auto* goalButtons = new QHBoxLayout;
    goalButtons->addWidget(goalHere);
    goalButtons->addWidget(sceneGoal_);
    ends->addLayout(goalButtons, 2, 2);
    ends->addWidget(goalLabel_, 3, 0, 1, 3);
    ends->setColumnStretch(1, 1);
    layout->addLayout(ends);

    auto* run = new QHBoxLayout;
    timeLimit_ = new QDoubleSpinBox(this);
    timeLimit_->setRange(0.1, 3600);
    timeLimit_->setDecimals(1);
    timeLimit_->setValue(mm::PlanOptions{}.timeLimit);
    timeLimit_->setSuffix(" s");
    timeLimit_->setToolTip("Time limit of the search and shortcuts (cspace plan --time-limit)");
    planButton_ = new QPushButton("Plan", this);
    planButton_->setObjectName("plan");
    cancelButton_ = new QPushButton("Cancel", this);
    cancelButton_->setObjectName("cancelPlan");
    busy_ = new QProgressBar(this);
    busy_->setRange(0, 0); // the planner reports no fraction: a busy bar
    busy_->setVisible(false);
    auto* limit = new QHBoxLayout;
    limit->addWidget(new QLabel("Time limit", this));
    limit->addWidget(timeLimit_, 1);
    layout->addLayout(limit);
    run->addWidget(planButton_);
    run->addWidget(cancelButton_);
    layout->addLayout(run);
    layout->addWidget(busy_);

    auto* along = new QHBoxLayout;
    playButton_ = new QPushButton("Play", this);
    playButton_->setCheckable(true);
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setRange(0, kSliderTicks);
    slider_->setToolTip("Place the bodies along the path");
    exportButton_ = new QPushButton("Export CSV…", this);
    along->addWidget(playButton_);
    along->addWidget(slider_, 1);
    along->addWidget(exportButton_);
    layout->addLayout(along);
    // The outcome takes the rest of the panel: a long "no path: …" wraps over as many lines as
    // it needs (a dock does not grow a word-wrapped label by itself).
    outcome_ = new QLabel(this);
    outcome_->setObjectName("planOutcome");
    outcome_->setWordWrap(true);
    outcome_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    outcome_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(outcome_, 1);
    player_ = new QTimer(this);
    player_->setInterval(kPlayTickMs);

    connect(startHere, &QPushButton::clicked, this, [this] { setStart(model_->configuration()); });
    connect(goalHere, &QPushButton::clicked, this, [this] { setGoal(model_->configuration()); });
    connect(sceneGoal_, &QPushButton::clicked, this, &PlanPanel::useSceneGoal);
    connect(planButton_, &QPushButton::clicked, this, &PlanPanel::plan);
    connect(cancelButton_, &QPushButton::clicked, this, &PlanPanel::cancel);
    connect(exportButton_, &QPushButton::clicked, this, &PlanPanel::exportDialog);
    connect(playButton_, &QPushButton::toggled, this, &PlanPanel::setPlaying);
    connect(slider_, &QSlider::valueChanged, this,
            [this](int v) { placeAlongPath(static_cast<double>(v) / kSliderTicks); });
    // By the clock, not by ticks: a slow frame makes the next step longer, not the whole play.
    connect(player_, &QTimer::timeout, this, [this] {
        const double ticks = playClock_.elapsed() * double(kSliderTicks) / kPlayMilliseconds;
        const int next = std::min(kSliderTicks, playFrom_ + static_cast<int>(ticks));
        slider_->setValue(next);
        if (next == kSliderTicks) setPlaying(false);
    });
    connect(job_, &PlanJob::finished, this, [this](const mm::PlanResult& r) {
        showResult(r);
        emit planEnded(r.status == mm::PlanStatus::Found    ? "found"
                       : r.status == mm::PlanStatus::NoPath ? "no path"
                                                            : "undecided");
    });
    connect(job_, &PlanJob::cancelled, this, [this] {
        clearResult("planning cancelled");
        emit planEnded("cancelled");
    });
    connect(job_, &PlanJob::failed, this, [this](const QString& message) {
        clearResult("cannot plan: " + message);
        emit planEnded(message);
    });
    connect(model_, &ConfigurationModel::mapChanged, this, [this] {
        cancel();
        clearResult(model_->map() ? "" : "Plan needs a map: open or build one");
    });

    if (model_->scene().hasGoal()) useSceneGoal();
    clearResult(model_->map() ? "" : "Plan needs a map: open or build one");
    setStart(start_);
}

PlanPanel::~PlanPanel() {
    job_->cancel();
    job_->wait();
}

QString PlanPanel::describe(const mm::Configuration& q) const {
    // A space after each comma so the line can wrap between values.
    return QString::fromStdString(mm::formatConfiguration(model_->scene(), q)).replace(",", ", ");
}

void PlanPanel::setStart(const mm::Configuration& q) {
    start_ = q;
    startLabel_->setText(describe(q));
    refresh();
}

void PlanPanel::setGoal(const mm::Configuration& q) {
    goal_ = q;
    goalLabel_->setText(describe(q));
    refresh();
}

bool PlanPanel::useSceneGoal() {
    if (!model_->scene().hasGoal()) return false;
    setGoal(mm::Configuration{model_->scene().goalValues()});
    return true;
}

bool PlanPanel::plan() {
    if (job_->running()) return false;
    if (!model_->map()) {
        clearResult("Plan needs a map: open or build one");
        return false;
    }
    if (!goal_) {
        clearResult("Plan needs a goal: place the bodies there and press Current, or use the "
                    "scene's goal");
        return false;
    }
    mm::PlanOptions options;
    options.timeLimit = timeLimit_->value();
    clearResult("planning…");
    if (!job_->start(model_->map(), model_->scene().dofs, start_.values, goal_->values, options))
        return false;
    busy_->setVisible(true);
    refresh();
    return true;
}

void PlanPanel::cancel() {
    job_->cancel();
}

void PlanPanel::clearResult(const QString& outcome) {
    setPlaying(false);
    result_.reset();
    along_.clear();
    busy_->setVisible(job_->running());
    outcome_->setText(outcome);
    if (view_) view_->setGhosts({});
    if (slice_) {
        slice_->setPath({});
        slice_->setWall({});
    }
    refresh();
}

void PlanPanel::showResult(const mm::PlanResult& r) {
    clearResult("");
    result_ = r;
    const std::vector<mm::Dof>& dofs = model_->scene().dofs;
    if (r.status == mm::PlanStatus::Found) {
        along_.assign(1, 0.0);
        for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
            along_.push_back(along_.back() + mm::shortWayLength(dofs, r.path[i], r.path[i + 1]));
        std::ostringstream o;
        o.precision(6);
        o << "path: " << r.path.size() << " waypoints, length " << r.length;
        outcome_->setText(QString::fromStdString(o.str()));
        if (slice_) slice_->setPath(r.path);
        if (view_) {
            std::vector<mm::Configuration> ghosts;
            for (int k = 0; k < kGhosts; ++k)
                ghosts.push_back(pointAlongPath(static_cast<double>(k) / (kGhosts - 1)));
            view_->setGhosts(ghosts);
        }
        const QSignalBlocker block(slider_);
        slider_->setValue(0);
        placeAlongPath(0);
    } else if (r.status == mm::PlanStatus::NoPath) {
        outcome_->setText(QString::fromStdString("no path: " + r.why));
        if (slice_) slice_->setWall(r.wall);
    } else {
        outcome_->setText(QString::fromStdString("undecided: " + r.why));
    }
    refresh();
}

void PlanPanel::placeAlongPath(double fraction) {
    if (!result_ || result_->status != mm::PlanStatus::Found || along_.empty()) return;
    model_->placeAt(pointAlongPath(fraction));
}

mm::Configuration PlanPanel::pointAlongPath(double fraction) const {
    if (!result_ || result_->status != mm::PlanStatus::Found || along_.empty())
        throw std::logic_error("there is no path to place the bodies along");
    const std::vector<std::vector<double>>& path = result_->path;
    const double s = std::clamp(fraction, 0.0, 1.0) * along_.back();
    // The segment holding arc length s, and s's parameter along its short way.
    std::size_t i = 0;
    while (i + 2 < path.size() && along_[i + 1] < s)
        ++i;
    const double length = along_[i + 1] - along_[i];
    const double t = length > 0 ? std::clamp((s - along_[i]) / length, 0.0, 1.0) : 1.0;
    return mm::Configuration{mm::shortWayPoint(model_->scene().dofs, path[i], path[i + 1], t)};
}

void PlanPanel::setPlaying(bool on) {
    on = on && result_ && result_->status == mm::PlanStatus::Found;
    if (on && slider_->value() == kSliderTicks) slider_->setValue(0); // again from the start
    if (on) {
        playFrom_ = slider_->value();
        playClock_.start();
        player_->start();
    } else
        player_->stop();
    const QSignalBlocker block(playButton_);
    playButton_->setChecked(on);
    playButton_->setText(on ? "Pause" : "Play");
}

bool PlanPanel::playing() const {
    return player_->isActive();
}

void PlanPanel::exportPath(const QString& path) const {
    if (!result_ || result_->status != mm::PlanStatus::Found)
        throw std::logic_error("there is no path to export");
    mm::writeFileAtomically(path.toStdString(), mm::pathCsv(model_->scene().dofs, result_->path));
}

bool PlanPanel::tryExportPath(const QString& path) {
    try {
        exportPath(path);
        outcome_->setText(outcome_->text().section('\n', 0, 0) + "\nexported to " + path);
        return true;
    } catch (const std::exception& e) {
        emit errorOccurred("Cannot export the path", e.what());
        return false;
    }
}

void PlanPanel::exportDialog() {
    const QString path =
        QFileDialog::getSaveFileName(this, "Export path", "", "CSV files (*.csv);;All files (*)");
    if (!path.isEmpty()) tryExportPath(path);
}

void PlanPanel::refresh() {
    const bool running = job_->running();
    const bool found = result_ && result_->status == mm::PlanStatus::Found;
    planButton_->setEnabled(!running && model_->map() && goal_);
    cancelButton_->setEnabled(running);
    sceneGoal_->setEnabled(model_->scene().hasGoal());
    exportButton_->setEnabled(found);
    playButton_->setEnabled(found);
    slider_->setEnabled(found);
    if (!goal_) goalLabel_->setText("(none: the scene has no goal)");
}

} // namespace orienteer::ui
