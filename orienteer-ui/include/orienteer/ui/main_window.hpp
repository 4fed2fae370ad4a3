#pragma once
// The Orienteer main window (thesis ch. 4, §9.6.1): workspace view in the centre, the DOF
// controller panel docked at the side, the C-space slice view docked below it, the membership-test
// indicator, the act-solid and Drive-mode toggles in the tool bar (Drive mode: docs/ui.md); scene
// and map files from the File menu (dialog, recent files, command line); map building on a worker
// thread with a progress bar and Cancel in the status bar.
//
// Bad files never crash the window: the error is shown in a message box (and kept in
// lastError(); on Qt's offscreen platform there is no box to click, so only lastError()).
// QSettings keeps the layout (geometry, docks), the recent scenes and the view options: the DOF
// panel's mode and steps, the C-space slice axes, the SpaceMouse sensitivity. They are written when
// the window closes and read when it opens (the slice axes and DOF options when a scene opens).
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"
#include "orienteer/ui/map_build_job.hpp"
#include "orienteer/ui/space_mouse_mapping.hpp"

#include <QMainWindow>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <string>

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;

namespace orienteer::ui {

class ClassificationIndicator;
class CSpaceSliceView;
class ConfigurationModel;
class DesignReadout;
class DofPanel;
class DrivePanel;
class PlanPanel;
class SceneEditor;
class SpaceMouse;
class WorkspaceView;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    /// `useSettings` false: neither read nor write QSettings (headless screenshots, tests).
    explicit MainWindow(bool useSettings = true, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Loads and shows a scene file or an OMPL.app problem (.cfg, converted in memory as
    /// `cspace import` does; scene_source.hpp). Throws mapmakers::SceneError, ProblemError,
    /// RenderError, PieceError; the window keeps its previous scene then.
    void openScene(const QString& path);
    /// Shows a scene that came from no file (File ▸ Save scene as… is then unavailable).
    void setScene(const mapmakers::Scene& scene);
    /// Writes the open scene as a scene file (atomically; mesh paths relative to `path`'s
    /// folder). Throws mapmakers::SceneWriteError, std::logic_error when there is no source.
    void saveScene(const QString& path) const;
    /// Loads a map file of the current scene (its hash must match). Throws MapFileError,
    /// std::invalid_argument, std::logic_error when no scene is open.
    void openMap(const QString& path);
    void setMap(std::shared_ptr<const mapmakers::CSpaceMap> map, const QString& origin);
    /// Writes the current map (omnimodel and precise maps). Throws MapFileError,
    /// std::logic_error when there is none or its kind cannot be saved.
    void saveMap(const QString& path) const;
    /// Starts building a map of the current scene on the worker thread; false when a build is
    /// running or there is no scene.
    bool startBuild(const MapBuildRequest& request);

    /// openScene / openMap / saveMap reporting an error (reportError) instead of throwing;
    /// false then. The dialogs, the recent-files menu and the command line use these.
    bool tryOpenScene(const QString& path);
    bool tryOpenMap(const QString& path);
    bool trySaveMap(const QString& path);
    bool trySaveScene(const QString& path);
    /// The same actions with dialogs, reporting errors instead of throwing.
    void openSceneDialog();
    void openMapDialog();
    void buildMapDialog();
    void saveMapDialog();
    void saveSceneDialog();
    /// Edit ▸ Obstacle placement…: types an obstacle's placement (SceneEditor).
    void placementDialog();
    /// The live editor of the open scene (scene_editor.hpp); null when the scene came from no
    /// file (setScene alone).
    SceneEditor* editor() const { return editor_; }
    /// Edit ▸ Edit obstacles (drags in the 2-D view move obstacles and corners), Undo, Redo.
    QAction* editModeAction() const { return editMode_; }
    QAction* undoAction() const { return undo_; }
    QAction* redoAction() const { return redo_; }

    /// Requests a move of the bodies as the DOF panel does (act solid respected); the panel,
    /// the view and the status bar show the outcome.
    void requestMove(const mapmakers::Configuration& to);

    /// Connects to a SpaceMouse through spacenavd (libspnav). Without the daemon the feature is
    /// simply off: a note in the status bar, no error. The application calls this; tests do not.
    void enableSpaceMouse();
    /// One SpaceMouse motion event through the current mapping (what the device's events do).
    void applySpaceMouse(const SpaceMouseValues& values, double seconds);
    /// One SpaceMouse button event (what the device's buttons do). On press, button 0 toggles
    /// act solid (when a map makes it available), button 1 puts the bodies back in the initial
    /// configuration (as the DOF panel's Reset); releases and other buttons do nothing.
    void applySpaceMouseButton(int number, bool pressed);
    const SpaceMouseMapping& spaceMouseMapping() const { return mouseMapping_; }
    /// Axes that name no DOF of the scene are left unused.
    void setSpaceMouseMapping(const SpaceMouseMapping& mapping);
    void spaceMouseDialog();
    QLabel* spaceMouseLabel() const { return mouseLabel_; }

    /// Shows a readable error (message box unless on the offscreen platform) and keeps it.
    void reportError(const QString& title, const QString& message);

    ConfigurationModel* model() const { return model_; }
    WorkspaceView* workspaceView() const { return view_; }
    DofPanel* dofPanel() const { return panel_; }
    /// The Design group's safe-interval readout (null when the scene has no design parameters).
    DesignReadout* designReadout() const { return design_; }
    CSpaceSliceView* sliceView() const { return slice_; }
    /// The Plan dock's panel (null until a scene is open).
    PlanPanel* planPanel() const { return plan_; }
    ClassificationIndicator* indicator() const { return indicator_; }
    QAction* actSolidAction() const { return actSolid_; }
    /// Drive mode (thesis §9.6.1): a driven slider's move runs the mechanism's drive.
    QAction* driveAction() const { return drive_; }
    /// The Drive dock's panel (null until a scene is open).
    DrivePanel* drivePanel() const { return drivePanel_; }
    MapBuildJob* buildJob() const { return job_; }
    QProgressBar* buildProgress() const { return progress_; }
    QLabel* sourceLabel() const { return source_; }
    /// The status bar's message: scene, map, act-solid outcomes, errors.
    QLabel* statusLabel() const { return status_; }
    const QString& lastError() const { return lastError_; }
    QStringList recentScenes() const { return recent_; }
    /// File ▸ Open recent: one action a scene, newest first.
    QMenu* recentMenu() const { return recentMenu_; }
    /// Writes the settings now (also done on close); nothing when useSettings is false.
    void saveSettings() const;

  signals:
    void buildEnded(const QString& outcome); ///< "finished", "cancelled" or the error

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void buildMenus();
    void refresh();
    void refreshActSolid();
    void setDriveMode(bool on);
    void resetConfiguration();
    void rememberScene(const QString& path);
    void rebuildRecentMenu();
    void makeEditor(const std::string& json, const QString& path);
    void refreshEdit();

    bool useSettings_;
    ConfigurationModel* model_ = nullptr;
    WorkspaceView* view_ = nullptr;
    DofPanel* panel_ = nullptr;
    DesignReadout* design_ = nullptr;
    CSpaceSliceView* slice_ = nullptr;
    PlanPanel* plan_ = nullptr;
    ClassificationIndicator* indicator_ = nullptr;
    QLabel* source_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* mouseLabel_ = nullptr;
    SpaceMouse* spaceMouse_ = nullptr;
    SpaceMouseMapping mouseMapping_;
    QAction* actSolid_ = nullptr;
    QAction* drive_ = nullptr;
    DrivePanel* drivePanel_ = nullptr;
    QAction* saveMap_ = nullptr;
    QAction* saveScene_ = nullptr;
    QAction* buildMap_ = nullptr;
    QAction* openMap_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QPushButton* cancel_ = nullptr;
    MapBuildJob* job_ = nullptr;
    QString lastError_;
    QStringList recent_;
    QString sceneDir_;
    /// The open scene as scene-file JSON and the folder its mesh paths are relative to (empty
    /// JSON: the scene came from setScene alone).
    std::string sceneJson_;
    std::string sceneBaseDir_;
    SceneEditor* editor_ = nullptr;
    QAction* editMode_ = nullptr;
    QAction* undo_ = nullptr;
    QAction* redo_ = nullptr;
    QAction* placement_ = nullptr;
    std::optional<MapBuildRequest> lastRequest_; ///< the last build started (its options)
};

} // namespace orienteer::ui
