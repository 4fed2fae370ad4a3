#include "orienteer/ui/main_window.hpp"

#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/build_map_dialog.hpp"
#include "orienteer/ui/classification_indicator.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"
#include "orienteer/ui/design_readout.hpp"
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/drive_panel.hpp"
#include "orienteer/ui/placement_dialog.hpp"
#include "orienteer/ui/plan_panel.hpp"
#include "orienteer/ui/scene_editor.hpp"
#include "orienteer/ui/scene_source.hpp"
#include "orienteer/ui/space_mouse.hpp"
#include "orienteer/ui/workspace_view.hpp"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QLayout>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cstdio>
#include <stdexcept>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

namespace {

constexpr int kMaxRecent = 8;

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

} // namespace

MainWindow::MainWindow(bool useSettings, QWidget* parent)
    : QMainWindow(parent), useSettings_(useSettings), job_(new MapBuildJob(this)) {
    setWindowTitle("Orienteer");
    buildMenus();
    auto* placeholder = new QLabel("No scene. File ▸ Open scene… (or: orienteer SCENE)", this);
    placeholder->setAlignment(Qt::AlignCenter);
    setCentralWidget(placeholder);

    connect(job_, &MapBuildJob::progress, this,
            [this](double f) { progress_->setValue(static_cast<int>(f * 1000)); });
    auto ended = [this](const QString& outcome) {
        progress_->setVisible(false);
        cancel_->setVisible(false);
        refresh();
        emit buildEnded(outcome);
    };
    connect(job_, &MapBuildJob::finished, this,
            [this, ended](std::shared_ptr<const mm::CSpaceMap> map) {
                setMap(std::move(map), "built");
                ended("finished");
            });
    connect(job_, &MapBuildJob::cancelled, this, [this, ended] {
        status_->setText("map building cancelled");
        ended("cancelled");
    });
    connect(job_, &MapBuildJob::failed, this, [this, ended](const QString& message) {
        reportError("Building the map failed", message);
        ended(message);
    });

    if (useSettings_) {
        QSettings settings;
        recent_ = settings.value("recentScenes").toStringList();
        restoreGeometry(settings.value("geometry").toByteArray());
        restoreState(settings.value("windowState").toByteArray());
        mouseMapping_.sensitivity = settings.value("spaceMouseSensitivity", 1.0).toDouble();
        rebuildRecentMenu();
    }
    refresh();
}

MainWindow::~MainWindow() {
    delete editor_; // before the model and view it edits
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu("&File");
    file->addAction("&Open scene…", QKeySequence::Open, this, &MainWindow::openSceneDialog);
    recentMenu_ = file->addMenu("Open &recent");
    openMap_ = file->addAction("Open &map…", this, &MainWindow::openMapDialog);
    buildMap_ =
        file->addAction("&Build map…", QKeySequence("Ctrl+B"), this, &MainWindow::buildMapDialog);
    saveMap_ = file->addAction("&Save map…", QKeySequence::Save, this, &MainWindow::saveMapDialog);
    saveScene_ = file->addAction("Save scene &as…", QKeySequence::SaveAs, this,
                                 &MainWindow::saveSceneDialog);
    file->addSeparator();
    file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu("&Edit");
    undo_ = edit->addAction("&Undo", QKeySequence("Ctrl+Z"), this, [this] {
        if (editor_) editor_->undoStack()->undo();
    });
    redo_ = edit->addAction("&Redo", QKeySequence("Ctrl+Shift+Z"), this, [this] {
        if (editor_) editor_->undoStack()->redo();
    });
    edit->addSeparator();
    editMode_ = edit->addAction("&Edit obstacles");
    editMode_->setShortcut(QKeySequence("Ctrl+E"));
    editMode_->setCheckable(true);
    editMode_->setToolTip("Drag an obstacle, or a corner of a hull or polygon, in the 2-D "
                          "workspace view; the map is rebuilt as you go");
    connect(editMode_, &QAction::toggled, this, [this](bool on) {
        if (editor_) editor_->setEditMode(on);
    });
    placement_ = edit->addAction("Obstacle &placement…", this, &MainWindow::placementDialog);

    QMenu* viewMenu = viewMenu_ = menuBar()->addMenu("&View");
    viewMenu->addAction("&Reset view", QKeySequence("Ctrl+R"), this, [this] {
        if (view_) view_->resetView();
    });
    viewMenu->addAction("&SpaceMouse axes…", this, &MainWindow::spaceMouseDialog);

    QToolBar* bar = addToolBar("Main");
    bar->setObjectName("mainToolBar");
    bar->addAction(openMap_);
    bar->addAction(buildMap_);
    actSolid_ = bar->addAction("Act solid");
    actSolid_->setCheckable(true);
    connect(actSolid_, &QAction::toggled, this, [this](bool on) {
        if (model_) model_->setActSolid(on);
    });
    drive_ = bar->addAction("Drive");
    drive_->setObjectName("drive");
    drive_->setCheckable(true);
    connect(drive_, &QAction::toggled, this, &MainWindow::setDriveMode);
    bar->addSeparator();
    indicator_ = new ClassificationIndicator(this);
    indicator_->setObjectName("classification");
    bar->addWidget(indicator_);
    source_ = new QLabel(this);
    source_->setContentsMargins(8, 0, 8, 0);
    bar->addWidget(source_);

    status_ = new QLabel(this);
    statusBar()->addWidget(status_, 1);
    mouseLabel_ = new QLabel(this);
    mouseLabel_->setVisible(false);
    statusBar()->addPermanentWidget(mouseLabel_);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 1000);
    progress_->setMaximumWidth(220);
    progress_->setVisible(false);
    statusBar()->addPermanentWidget(progress_);
    cancel_ = new QPushButton("Cancel", this);
    cancel_->setObjectName("cancelBuild");
    cancel_->setVisible(false);
    connect(cancel_, &QPushButton::clicked, job_, &MapBuildJob::cancel);
    statusBar()->addPermanentWidget(cancel_);
}

void MainWindow::setScene(const mm::Scene& scene) {
    // Build the new widgets first: a scene that cannot be drawn leaves the window as it was.
    auto* model = new ConfigurationModel(scene, this);
    std::unique_ptr<WorkspaceView> view;
    try {
        view = std::make_unique<WorkspaceView>(scene, this);
    } catch (...) {
        delete model;
        throw;
    }
    job_->cancel();
    delete editor_; // it edits the old model and view
    editor_ = nullptr;
    // The old plan panel and slice view watch the old model (and view): they go first.
    if (auto* old = findChild<QDockWidget*>("planDock")) delete old->widget();
    plan_ = nullptr;
    if (auto* old = findChild<QDockWidget*>("driveDock")) delete old->widget();
    drivePanel_ = nullptr;
    if (auto* old = findChild<QDockWidget*>("sliceDock")) delete old->widget();
    slice_ = nullptr;
    delete model_;
    model_ = model;
    view_ = view.release();
    setCentralWidget(view_);
    sceneJson_.clear(); // openScene sets them again when the scene came from a file
    sceneBaseDir_.clear();

    panel_ = new DofPanel(scene, this);
    design_ = nullptr;
    if (panel_->designGroup()) {
        design_ = new DesignReadout(model_);
        panel_->addToDesignGroup(design_);
    }
    if (useSettings_) {
        QSettings settings;
        panel_->setMode(settings.value("dofMode").toInt() == 1 ? DofPanel::Mode::RelativeStep
                                                               : DofPanel::Mode::Absolute);
        if (settings.contains("translateStep"))
            panel_->setSteps(settings.value("translateStep").toDouble(),
                             settings.value("rotateStep").toDouble());
    }
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(panel_);
    scroll->setWidgetResizable(true);
    // Many DOFs scroll up and down, never sideways: the dock is as wide as the rows need.
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(panel_->minimumSizeHint().width() +
                            scroll->verticalScrollBar()->sizeHint().width() +
                            2 * scroll->frameWidth());
    // The docks are made with the first scene: only then can the kept layout place them.
    bool newDocks = false;
    auto* dock = findChild<QDockWidget*>("dofDock");
    if (!dock) {
        newDocks = true;
        dock = new QDockWidget("Degrees of freedom", this);
        dock->setObjectName("dofDock");
        dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
        addDockWidget(Qt::LeftDockWidgetArea, dock);
    }
    delete dock->widget();
    dock->setWidget(scroll);

    auto* slicePane = new QWidget(this);
    auto* sliceLayout = new QVBoxLayout(slicePane);
    auto* axes = new QHBoxLayout;
    auto* uBox = new QComboBox(slicePane);
    auto* vBox = new QComboBox(slicePane);
    for (const mm::Dof& d : scene.dofs) {
        uBox->addItem(q(d.fullName));
        vBox->addItem(q(d.fullName));
    }
    axes->addWidget(new QLabel("across", slicePane));
    axes->addWidget(uBox);
    axes->addWidget(new QLabel("up", slicePane));
    axes->addWidget(vBox);
    sliceLayout->addLayout(axes);
    slice_ = new CSpaceSliceView(model_, slicePane);
    sliceLayout->addWidget(slice_, 1);
    if (useSettings_) {
        // Kept axes that fit this scene (other scenes have other DOF counts).
        QSettings settings;
        const int u = settings.value("sliceU", -1).toInt(),
                  v = settings.value("sliceV", -1).toInt();
        const int n = static_cast<int>(scene.dimension());
        if (u >= 0 && v >= 0 && u < n && v < n && u != v)
            slice_->setAxes(static_cast<std::size_t>(u), static_cast<std::size_t>(v));
    }
    uBox->setCurrentIndex(static_cast<int>(slice_->uDof()));
    vBox->setCurrentIndex(static_cast<int>(slice_->vDof()));
    auto chooseAxes = [this, uBox, vBox] {
        if (uBox->currentIndex() != vBox->currentIndex())
            slice_->setAxes(static_cast<std::size_t>(uBox->currentIndex()),
                            static_cast<std::size_t>(vBox->currentIndex()));
    };
    connect(uBox, qOverload<int>(&QComboBox::currentIndexChanged), slice_, chooseAxes);
    connect(vBox, qOverload<int>(&QComboBox::currentIndexChanged), slice_, chooseAxes);
    auto* sliceDock = findChild<QDockWidget*>("sliceDock");
    if (!sliceDock) {
        sliceDock = new QDockWidget("C-space slice", this);
        sliceDock->setObjectName("sliceDock");
        sliceDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                               QDockWidget::DockWidgetClosable);
        addDockWidget(Qt::LeftDockWidgetArea, sliceDock);
        viewMenu_->addSeparator();
        viewMenu_->addAction(dock->toggleViewAction());
        viewMenu_->addAction(sliceDock->toggleViewAction());
    }
    delete sliceDock->widget();
    sliceDock->setWidget(slicePane);
    auto* planDock = findChild<QDockWidget*>("planDock");
    if (!planDock) {
        planDock = new QDockWidget("Plan", this);
        planDock->setObjectName("planDock");
        addDockWidget(Qt::RightDockWidgetArea, planDock);
        viewMenu_->addAction(planDock->toggleViewAction());
    }
    plan_ = new PlanPanel(model_, view_, slice_, planDock);
    connect(plan_, &PlanPanel::errorOccurred, this, &MainWindow::reportError);
    planDock->setWidget(plan_);
    auto* driveDock = findChild<QDockWidget*>("driveDock");
    if (!driveDock) {
        driveDock = new QDockWidget("Drive", this);
        driveDock->setObjectName("driveDock");
        addDockWidget(Qt::RightDockWidgetArea, driveDock);
        viewMenu_->addAction(driveDock->toggleViewAction());
    }
    drivePanel_ = new DrivePanel(model_, slice_, driveDock);
    driveDock->setWidget(drivePanel_);
    connect(drivePanel_, &DrivePanel::driveEnded, this, [this](const DriveOutcome& o) {
        if (o.kind == DriveOutcome::Kind::Jammed)
            status_->setText(QString("drive: jammed at t=%1").arg(o.result.t, 0, 'g', 6));
        else if (o.kind == DriveOutcome::Kind::Reached)
            status_->setText("drive: reached");
        else
            status_->setText("drive: " + o.message);
        // A jam stops the driven slider where the mechanism jammed.
        if (panel_) panel_->setConfiguration(model_->configuration());
    });
    driveDock->setVisible(false); // shown with Drive mode
    const bool restored =
        newDocks && useSettings_ && restoreState(QSettings().value("windowState").toByteArray());
    if (scene.dimension() < 2)
        sliceDock->setVisible(false); // nothing to slice
    else if (!restored)
        sliceDock->setVisible(true);

    connect(panel_, &DofPanel::moveRequested, model_,
            [this](const mm::Configuration& to) { requestMove(to); });
    connect(panel_, &DofPanel::resetRequested, model_, [this] { resetConfiguration(); });
    connect(model_, &ConfigurationModel::configurationChanged, this, &MainWindow::refresh);
    connect(model_, &ConfigurationModel::actSolidChanged, this, &MainWindow::refreshActSolid);
    connect(model_, &ConfigurationModel::mapChanged, this, &MainWindow::refreshActSolid);
    {
        const double sensitivity = mouseMapping_.sensitivity;
        mouseMapping_ = defaultSpaceMouseMapping(scene);
        mouseMapping_.sensitivity = sensitivity;
    }
    setWindowTitle(q("Orienteer - " + scene.name));
    status_->setText(q("scene " + scene.name + ": " + std::to_string(scene.dimension()) + " DOFs"));
    refreshActSolid();
    refresh();
}

void MainWindow::requestMove(const mm::Configuration& to) {
    if (!model_) return;
    if (drive_->isChecked() && drivePanel_ && panel_) {
        // Drive mode: a move of a driven DOF is the mechanism's drive; other moves are ordinary
        // steps (act solid respected), to set up the fixed and free DOFs.
        const DriveOutcome driven = drivePanel_->driveTo(to, panel_->roles());
        if (driven.kind == DriveOutcome::Kind::Refused) {
            status_->setText("drive: " + driven.message);
            panel_->setConfiguration(model_->configuration());
        }
        // Started: the bodies move when the drive ends (driveEnded); till then the slider stays
        // where the user put it.
        if (driven.kind != DriveOutcome::Kind::NotDriven) return;
    }
    const MoveOutcome outcome = model_->requestMove(to);
    if (outcome.kind == MoveOutcome::Kind::Stopped)
        status_->setText(QString("act solid: stopped at the first contact, %1 % of the step")
                             .arg(100 * outcome.t, 0, 'f', 1));
    else if (outcome.kind == MoveOutcome::Kind::Refused)
        status_->setText("act solid: move refused (it enters an obstacle)");
    // Refused or stopped: the panel must show where the bodies really are.
    if (panel_) panel_->setConfiguration(model_->configuration());
}

void MainWindow::enableSpaceMouse() {
    if (!spaceMouse_) {
        spaceMouse_ = new SpaceMouse(this);
        connect(spaceMouse_, &SpaceMouse::motion, this, &MainWindow::applySpaceMouse);
        connect(spaceMouse_, &SpaceMouse::button, this, &MainWindow::applySpaceMouseButton);
    }
    spaceMouse_->open();
    mouseLabel_->setText(spaceMouse_->statusNote());
    mouseLabel_->setVisible(true);
}

void MainWindow::applySpaceMouse(const SpaceMouseValues& values, double seconds) {
    if (!model_) return;
    const mm::Configuration to =
        spaceMouseStep(model_->scene(), mouseMapping_, model_->configuration(), values, seconds);
    if (to != model_->configuration()) requestMove(to);
}

void MainWindow::applySpaceMouseButton(int number, bool pressed) {
    if (!model_ || !pressed) return;
    if (number == 0 && actSolid_->isEnabled())
        actSolid_->setChecked(!actSolid_->isChecked());
    else if (number == 1)
        resetConfiguration();
}

void MainWindow::resetConfiguration() {
    if (!model_) return;
    model_->reset();
    if (panel_) panel_->setConfiguration(model_->configuration());
}

void MainWindow::setSpaceMouseMapping(const SpaceMouseMapping& mapping) {
    mouseMapping_ = mapping;
    const int n = model_ ? static_cast<int>(model_->scene().dimension()) : 0;
    for (SpaceMouseAxis& a : mouseMapping_.axes)
        if (a.dof >= n) a.dof = -1;
}

void MainWindow::spaceMouseDialog() {
    if (!model_) return;
    const mm::Scene& scene = model_->scene();
    QDialog dialog(this);
    dialog.setWindowTitle("SpaceMouse axes");
    auto* form = new QFormLayout(&dialog);
    auto* nomad = new QComboBox(&dialog);
    for (const mm::Nomad& n : scene.nomads)
        nomad->addItem(q(n.name));
    if (!scene.nomads.empty()) form->addRow("Defaults for nomad", nomad);
    static const char* kAxisNames[kSpaceMouseAxes] = {
        "x (right)", "y (up)", "z (away)", "rx (tilt forward)", "ry (spin)", "rz (tilt sideways)"};
    std::array<QComboBox*, kSpaceMouseAxes> dofs{};
    std::array<QCheckBox*, kSpaceMouseAxes> reverse{};
    for (std::size_t a = 0; a < kSpaceMouseAxes; ++a) {
        auto* row = new QHBoxLayout;
        dofs[a] = new QComboBox(&dialog);
        dofs[a]->addItem("(none)");
        for (const mm::Dof& d : scene.dofs)
            dofs[a]->addItem(q(d.fullName));
        reverse[a] = new QCheckBox("reverse", &dialog);
        row->addWidget(dofs[a], 1);
        row->addWidget(reverse[a]);
        form->addRow(kAxisNames[a], row);
    }
    auto show = [&](const SpaceMouseMapping& m) {
        for (std::size_t a = 0; a < kSpaceMouseAxes; ++a) {
            dofs[a]->setCurrentIndex(m.axes[a].dof + 1);
            reverse[a]->setChecked(m.axes[a].sign < 0);
        }
    };
    show(mouseMapping_);
    connect(nomad, qOverload<int>(&QComboBox::currentIndexChanged), &dialog, [&](int i) {
        if (i >= 0) show(defaultSpaceMouseMapping(scene, static_cast<std::size_t>(i)));
    });
    auto* sensitivity = new QDoubleSpinBox(&dialog);
    sensitivity->setRange(0.01, 100);
    sensitivity->setDecimals(2);
    sensitivity->setValue(mouseMapping_.sensitivity);
    form->addRow("Sensitivity", sensitivity);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted) return;
    SpaceMouseMapping m;
    for (std::size_t a = 0; a < kSpaceMouseAxes; ++a) {
        m.axes[a].dof = dofs[a]->currentIndex() - 1;
        m.axes[a].sign = reverse[a]->isChecked() ? -1 : 1;
    }
    m.sensitivity = sensitivity->value();
    setSpaceMouseMapping(m);
}

void MainWindow::openScene(const QString& path) {
    SceneSource source = openSceneSource(path.toStdString());
    setScene(source.scene);
    sceneJson_ = std::move(source.json);
    sceneBaseDir_ = std::move(source.baseDir);
    makeEditor(sceneJson_, path);
    refresh();
    rememberScene(path);
    sceneDir_ = QFileInfo(path).absolutePath();
    if (source.kind != "scene file")
        status_->setText(q(source.kind) + " " + QFileInfo(path).fileName() +
                         " opened (File ▸ Save scene as… writes it as a scene file)");
}

void MainWindow::makeEditor(const std::string& json, const QString& path) {
    editor_ = new SceneEditor(model_, view_, json, path.toStdString(), this);
    editor_->setEditMode(editMode_->isChecked());
    connect(editor_->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::refreshEdit);
    connect(editor_, &SceneEditor::edited, this, [this] {
        sceneJson_ = editor_->json(); // what Save scene as… writes
        job_->cancel();               // a build of the scene before the edit maps nothing shown
        status_->setText(editor_->rebuild() ? q("scene edited: rebuilding the " +
                                                editor_->rebuild()->method + " map…")
                                            : QString("scene edited"));
        refreshEdit();
    });
    connect(editor_, &SceneEditor::rebuilt, this, [this] {
        status_->setText(QString("map rebuilt for the edit (%1 ms after it)")
                             .arg(editor_->lastEditToMapMs(), 0, 'f', 0));
        refresh();
    });
    connect(editor_, &SceneEditor::problem, this, [this](const QString& message) {
        lastError_ = message;
        status_->setText(message); // no box: a drag goes on
    });
    refreshEdit();
}

void MainWindow::refreshEdit() {
    const QUndoStack* stack = editor_ ? editor_->undoStack() : nullptr;
    undo_->setEnabled(stack && stack->canUndo());
    redo_->setEnabled(stack && stack->canRedo());
    undo_->setText(stack && stack->canUndo() ? "&Undo " + stack->undoText() : "&Undo");
    redo_->setText(stack && stack->canRedo() ? "&Redo " + stack->redoText() : "&Redo");
    editMode_->setEnabled(editor_ != nullptr);
    placement_->setEnabled(editor_ && !model_->scene().obstacles.empty());
}

void MainWindow::placementDialog() {
    if (!editor_ || model_->scene().obstacles.empty()) return;
    const int dims = model_->scene().dims;
    PlacementDialog dialog(
        model_->scene(),
        [this, dims](std::size_t i) { return mm::obstaclePlacement(editor_->json(), dims, i); },
        editor_->selected().value_or(0), this);
    if (dialog.exec() != QDialog::Accepted) return;
    if (const auto placement = dialog.placement())
        editor_->placeObstacle(dialog.obstacle(), *placement);
}

void MainWindow::saveScene(const QString& path) const {
    if (sceneJson_.empty()) throw std::logic_error("the scene came from no file to save");
    SceneSource source;
    source.json = sceneJson_;
    source.baseDir = sceneBaseDir_;
    saveSceneSource(source, path.toStdString());
}

void MainWindow::openMap(const QString& path) {
    if (!model_) throw std::logic_error("open a scene before its map");
    std::unique_ptr<mm::CSpaceMap> map =
        mm::loadMap(path.toStdString(), model_->scene().contentHash);
    setMap(std::shared_ptr<const mm::CSpaceMap>(std::move(map)), path);
}

void MainWindow::setMap(std::shared_ptr<const mm::CSpaceMap> map, const QString& origin) {
    if (!model_) throw std::logic_error("open a scene before its map");
    model_->setMap(std::move(map));
    if (editor_) {
        // An edit rebuilds what is shown: this map's method, with the options it was built with.
        std::optional<MapBuildRequest> rebuild;
        if (const auto& m = model_->map()) {
            rebuild = lastRequest_ && lastRequest_->method == m->method() ? *lastRequest_
                                                                          : MapBuildRequest{};
            rebuild->method = m->method();
        }
        editor_->setRebuild(rebuild);
    }
    status_->setText(model_->map() ? "map: " + origin : "no map");
    refresh();
}

void MainWindow::saveMap(const QString& path) const {
    if (!model_ || !model_->map()) throw std::logic_error("there is no map to save");
    const mm::Scene& scene = model_->scene();
    const mm::CSpaceMap& map = *model_->map();
    if (map.method() == "analytic" && scene.hasConservativeGeometry()) {
        // As `cspace map` does (docs/maps.md "Precise maps"): hulls grew some mesh, so the map
        // is conservative, not precise, and its header says so.
        const std::string staging = path.toStdString() + ".unmarked";
        map.save(staging, scene);
        mm::copyMapWithParameters(staging, path.toStdString(), {{"geometry", "conservative"}});
        return;
    }
    map.save(path.toStdString(), scene);
}

bool MainWindow::startBuild(const MapBuildRequest& request) {
    if (!model_ || job_->running()) return false;
    if (!job_->start(model_->scene(), request)) return false;
    lastRequest_ = request;
    progress_->setValue(0);
    progress_->setVisible(true);
    cancel_->setVisible(true);
    status_->setText(q("building a " + request.method + " map…"));
    refresh();
    return true;
}

void MainWindow::reportError(const QString& title, const QString& message) {
    lastError_ = title + ": " + message;
    status_->setText(lastError_);
    if (QGuiApplication::platformName() != "offscreen") QMessageBox::warning(this, title, message);
}

bool MainWindow::tryOpenScene(const QString& path) {
    try {
        openScene(path);
        return true;
    } catch (const std::exception& e) {
        reportError("Cannot open the scene", e.what());
        return false;
    }
}

bool MainWindow::tryOpenMap(const QString& path) {
    try {
        openMap(path);
        return true;
    } catch (const std::exception& e) {
        reportError("Cannot open the map", e.what());
        return false;
    }
}

bool MainWindow::trySaveMap(const QString& path) {
    try {
        saveMap(path);
        status_->setText("map saved to " + path);
        return true;
    } catch (const std::exception& e) {
        reportError("Cannot save the map", e.what());
        return false;
    }
}

bool MainWindow::trySaveScene(const QString& path) {
    try {
        saveScene(path);
        status_->setText("scene saved to " + path);
        return true;
    } catch (const std::exception& e) {
        reportError("Cannot save the scene", e.what());
        return false;
    }
}

void MainWindow::saveSceneDialog() {
    const QString path = QFileDialog::getSaveFileName(this, "Save scene as", sceneDir_,
                                                      "Scene files (*.json);;All files (*)");
    if (!path.isEmpty()) trySaveScene(path);
}

void MainWindow::openSceneDialog() {
    const QString path =
        QFileDialog::getOpenFileName(this, "Open scene", sceneDir_, sceneFileFilter());
    if (!path.isEmpty()) tryOpenScene(path);
}

void MainWindow::openMapDialog() {
    const QString path = QFileDialog::getOpenFileName(this, "Open map", sceneDir_,
                                                      "Maps (*.map *.cmap);;All files (*)");
    if (!path.isEmpty()) tryOpenMap(path);
}

void MainWindow::saveMapDialog() {
    const QString path =
        QFileDialog::getSaveFileName(this, "Save map", sceneDir_, "Maps (*.map);;All files (*)");
    if (!path.isEmpty()) trySaveMap(path);
}

void MainWindow::buildMapDialog() {
    if (!model_) return;
    BuildMapDialog dialog(model_->scene().mapmaker.method.value_or(""), this);
    if (dialog.exec() != QDialog::Accepted) return;
    startBuild(dialog.request());
}

void MainWindow::setDriveMode(bool on) {
    if (on && !(model_ && model_->map())) on = false;
    {
        const QSignalBlocker block(drive_);
        drive_->setChecked(on);
    }
    if (panel_) {
        panel_->setRolesVisible(on);
        // The role selectors widen the rows: the DOF dock grows to fit them, never scrolls
        // sideways.
        auto* dofDock = findChild<QDockWidget*>("dofDock");
        if (auto* scroll = dofDock ? qobject_cast<QScrollArea*>(dofDock->widget()) : nullptr) {
            scroll->setMinimumWidth(panel_->minimumSizeHint().width() +
                                    scroll->verticalScrollBar()->sizeHint().width() +
                                    2 * scroll->frameWidth());
            resizeDocks({dofDock}, {scroll->minimumWidth()}, Qt::Horizontal);
        }
    }
    if (auto* dock = findChild<QDockWidget*>("driveDock")) dock->setVisible(on);
    if (on) status_->setText("Drive mode: mark DOFs driven or free, then drag a driven slider");
}

void MainWindow::refreshActSolid() {
    const bool available = model_ && model_->actSolidAvailable();
    drive_->setEnabled(available);
    drive_->setToolTip(available ? "Drive mode: a driven DOF's slider drives the mechanism, the "
                                   "free DOFs move only as contact pushes them (analytic maps)"
                                 : "Drive mode needs a map (open or build an analytic one)");
    if (!available && drive_->isChecked()) setDriveMode(false);
    actSolid_->setEnabled(available);
    {
        const QSignalBlocker block(actSolid_);
        actSolid_->setChecked(model_ && model_->actSolid());
    }
    actSolid_->setToolTip(available
                              ? "Act solid: a move stops at the first contact (the whole step is "
                                "traced exactly through the map)"
                              : "Act solid needs a map (open or build one): without a map the "
                                "step cannot be traced exactly");
}

void MainWindow::refresh() {
    const bool scene = model_ != nullptr;
    openMap_->setEnabled(scene);
    buildMap_->setEnabled(scene && !job_->running());
    saveMap_->setEnabled(scene && model_->map() != nullptr);
    saveScene_->setEnabled(scene && !sceneJson_.empty());
    refreshEdit();
    if (!scene) {
        source_->setText("no scene");
        return;
    }
    if (model_->classified())
        indicator_->setClassification(model_->classification());
    else
        indicator_->setUnknown();
    source_->setText(q("classified by " + model_->classificationSource()));
    const auto& report = model_->report();
    view_->showConfiguration(model_->configuration(), report ? &*report : nullptr);
    if (panel_) panel_->setConfiguration(model_->configuration());
}

void MainWindow::rememberScene(const QString& path) {
    const QString full = QFileInfo(path).absoluteFilePath();
    recent_.removeAll(full);
    recent_.prepend(full);
    while (recent_.size() > kMaxRecent)
        recent_.removeLast();
    rebuildRecentMenu();
    if (useSettings_) QSettings().setValue("recentScenes", recent_);
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    for (const QString& path : recent_)
        recentMenu_->addAction(path, this, [this, path] { tryOpenScene(path); });
    recentMenu_->setEnabled(!recent_.isEmpty());
}

void MainWindow::saveSettings() const {
    if (!useSettings_) return;
    QSettings settings;
    settings.setValue("geometry", saveGeometry());
    settings.setValue("windowState", saveState());
    settings.setValue("recentScenes", recent_);
    if (panel_) {
        settings.setValue("dofMode", panel_->mode() == DofPanel::Mode::Absolute ? 0 : 1);
        settings.setValue("translateStep", panel_->translateStep());
        settings.setValue("rotateStep", panel_->rotateStepDegrees());
    }
    settings.setValue("spaceMouseSensitivity", mouseMapping_.sensitivity);
    if (slice_) {
        settings.setValue("sliceU", static_cast<int>(slice_->uDof()));
        settings.setValue("sliceV", static_cast<int>(slice_->vDof()));
    }
}

void MainWindow::closeEvent(QCloseEvent* event) {
    job_->cancel();
    saveSettings();
    QMainWindow::closeEvent(event);
}

} // namespace orienteer::ui
