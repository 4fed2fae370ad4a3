#include "orienteer/ui/drive_panel.hpp"

#include "orienteer/mapmakers/motion/drive_cells.hpp"
#include "orienteer/mapmakers/motion/drive_contacts.hpp"
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"
#include "orienteer/ui/drive_job.hpp"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

DrivePanel::DrivePanel(ConfigurationModel* model, CSpaceSliceView* slice, QWidget* parent)
    : QWidget(parent), model_(model), slice_(slice), job_(new DriveJob(this)) {
    auto* layout = new QVBoxLayout(this);
    state_ = new QLabel(this);
    state_->setObjectName("driveState");
    state_->setWordWrap(true);
    layout->addWidget(state_);
    note_ = new QLabel(this);
    note_->setObjectName("driveNote");
    note_->setWordWrap(true);
    note_->setToolTip(
        "A drive over a cell-tree map is approximate (docs/cspace.md \"cspace drive\")");
    note_->hide();
    layout->addWidget(note_);
    log_ = new QListWidget(this);
    log_->setObjectName("driveLog");
    log_->setToolTip("Contact events: a pair of bodies begins to touch at drive parameter t "
                     "(0 where the drag's drive began, 1 at its target)");
    layout->addWidget(log_, 1);
    auto* buttons = new QHBoxLayout;
    clear_ = new QPushButton("Clear", this);
    clear_->setObjectName("driveClear");
    clear_->setToolTip("Empty the log and the trajectory in the C-space slice");
    buttons->addStretch(1);
    buttons->addWidget(clear_);
    layout->addLayout(buttons);
    connect(clear_, &QPushButton::clicked, this, &DrivePanel::clear);
    // A new map: the trajectory was traced on the old one, and a drive on it is void.
    connect(model_, &ConfigurationModel::mapChanged, this, [this] {
        next_.reset();
        job_->cancel();
        clear();
        note_->hide(); // shown again by the next drive over cells
    });
    connect(job_, &DriveJob::finished, this, [this](const mm::DriveResult& r) {
        finish(r, running_);
        startNext();
    });
    connect(job_, &DriveJob::failed, this, &DrivePanel::fail);
    connect(job_, &DriveJob::cancelled, this, [this] { startNext(); });
    showState("Mark DOFs driven or free in the DOF panel, then drag a driven slider.",
              palette().color(QPalette::Window));
}

DrivePanel::~DrivePanel() = default;

QColor DrivePanel::jamColour() {
    return QColor(200, 30, 30);
}

void DrivePanel::showState(const QString& text, const QColor& fill) {
    const bool dark = fill.lightness() < 140;
    state_->setStyleSheet(QString("QLabel { background-color: %1; color: %2; padding: 4px; "
                                  "border-radius: 4px; }")
                              .arg(fill.name(), dark ? "#ffffff" : "#000000"));
    state_->setText(text);
}

void DrivePanel::clear() {
    log_->clear();
    trajectory_.clear();
    drives_ = 0;
    jammed_ = false;
    if (slice_) slice_->setTrajectory({});
}

DriveOutcome DrivePanel::refuse(const QString& why) {
    DriveOutcome outcome;
    outcome.kind = DriveOutcome::Kind::Refused;
    outcome.message = why;
    showState("no drive: " + why, QColor(128, 128, 128));
    return outcome;
}

DriveOutcome DrivePanel::driveTo(const mm::Configuration& to,
                                 const std::vector<mm::DriveRole>& roles) {
    // While a drive runs the bodies are still where it began: compare with the target that
    // waits or runs, so that a drag back to the start is still a request.
    const std::vector<double>& from =
        next_ ? next_->target
              : (job_->running() ? running_.target : model_->configuration().values);
    bool drives = false;
    for (std::size_t k = 0; k < roles.size() && k < to.size(); ++k)
        drives = drives || (roles[k] == mm::DriveRole::Driven && to[k] != from[k]);
    if (!drives) return {};
    if (!model_->map()) return refuse("Drive needs a map (open or build an analytic one)");
    const auto* cells = dynamic_cast<const mm::CellTree*>(model_->map().get());
    if (!cells && !dynamic_cast<const mm::PreciseMap*>(model_->map().get()))
        return refuse(QString::fromStdString("Drive needs an analytic or a cell-tree map; a " +
                                             model_->map()->method() + " map is neither"));
    // Over cells the drive is approximate: the dock says what it can claim.
    note_->setText(cells ? QString::fromStdString("note: " + mm::cellDriveNote(*cells))
                         : QString());
    note_->setVisible(cells != nullptr);
    next_ = mm::DriveRequest{{}, roles, to.values};
    if (!job_->running()) startNext();
    DriveOutcome outcome;
    outcome.kind = DriveOutcome::Kind::Started;
    return outcome;
}

void DrivePanel::startNext() {
    if (!next_) return;
    running_ = std::move(*next_);
    next_.reset();
    running_.from = model_->configuration().values;
    job_->start(model_->map(), running_);
}

bool DrivePanel::busy() const {
    return job_->running() || next_.has_value();
}

void DrivePanel::waitForDrives() {
    while (busy()) {
        job_->wait();
        QCoreApplication::processEvents();
    }
}

void DrivePanel::fail(const QString& why) {
    next_.reset();
    last_ = refuse(why);
    emit driveEnded(last_);
}

void DrivePanel::finish(const mm::DriveResult& r, const mm::DriveRequest& request) {
    DriveOutcome outcome;
    outcome.result = r;
    ++drives_;
    double moved = 0;
    for (std::size_t k = 0; k < r.end.size(); ++k)
        moved = std::max(moved, std::abs(r.end[k] - request.from[k]));
    // A jam is logged once, not again for every further push against it in the same drag.
    logDrive(r, r.jammed && !(jammed_ && moved <= 1e-9 * model_->scene().size()));
    // The trajectory goes on from where the last drive ended (its first state is ours).
    for (const auto& state : r.trajectory)
        if (trajectory_.empty() || state != trajectory_.back()) trajectory_.push_back(state);
    if (trajectory_.empty() || r.end != trajectory_.back()) trajectory_.push_back(r.end);
    if (slice_) slice_->setTrajectory(trajectory_);
    jammed_ = r.jammed;
    model_->placeAt(mm::Configuration{r.end});
    if (r.jammed) {
        outcome.kind = DriveOutcome::Kind::Jammed;
        showState(QString("jammed at t=%1: no admissible motion advances the driven DOFs")
                      .arg(r.t, 0, 'g', 6),
                  jamColour());
    } else {
        outcome.kind = DriveOutcome::Kind::Reached;
        showState("reached", QColor(40, 160, 60));
    }
    last_ = outcome;
    emit driveEnded(last_);
}

void DrivePanel::logDrive(const mm::DriveResult& r, bool logJam) {
    if (!truthTried_) {
        // The bodies at an event by the FCL route, at the tolerance `cspace drive --scene` uses
        // (docs/cspace.md "cspace drive"); a scene the checker cannot take is named from its
        // DOFs. Built at the first drive, not with every scene.
        truthTried_ = true;
        try {
            truth_ = std::make_unique<mm::InterferenceChecker>(model_->scene(),
                                                               1e-6 * model_->scene().size());
        } catch (const std::exception&) {
            truth_.reset();
        }
    }
    // Over cells an event's state is short of the contact (within a cell): named from the DOFs.
    const bool cells = dynamic_cast<const mm::CellTree*>(model_->map().get()) != nullptr;
    for (const mm::DriveContact& c :
         mm::driveContacts(r.events, model_->scene(), cells ? nullptr : truth_.get())) {
        auto* item =
            new QListWidgetItem(QString("#%1  t=%2  contact %3 %4")
                                    .arg(drives_)
                                    .arg(c.t, 0, 'g', 6)
                                    .arg(QString::fromStdString(c.a), QString::fromStdString(c.b)),
                                log_);
        item->setData(kTRole, c.t);
        item->setData(kBodiesRole, QString::fromStdString(c.a + " " + c.b));
    }
    if (logJam) {
        auto* item = new QListWidgetItem(
            QString("#%1  t=%2  jammed").arg(drives_).arg(r.t, 0, 'g', 6), log_);
        item->setData(kTRole, r.t);
        item->setData(kBodiesRole, QString());
        item->setForeground(jamColour());
    }
    log_->scrollToBottom();
}

} // namespace orienteer::ui
