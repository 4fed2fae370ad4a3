// The Orienteer window's files and what it keeps between runs, driven as a user would: a map
// built in the window (MapBuildJob) is saved and opened again with the same classification;
// recent scenes and view options survive a restart (QSettings in a temporary INI scope); the
// status bar's Cancel stops a build and keeps the map the window had; every bad file ends in a
// readable message that names it, and the window keeps what it showed.
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/main_window.hpp"

#include "ui/thin_wall_scene.hpp"

#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QDockWidget>
#include <QFile>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include <vector>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

const QString kRectangles = QString(ORIENTEER_SOURCE_DIR) + "/resources/scenes/rectangles.json";

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

/// Builds a map in the window and waits for the outcome ("finished", "cancelled", or the error).
QString build(MainWindow& window, const MapBuildRequest& request) {
    QSignalSpy ended(&window, &MainWindow::buildEnded);
    if (!window.startBuild(request)) return "not started";
    if (!ended.wait(300000)) return "timed out";
    return ended.takeFirst().at(0).toString();
}

/// Classifications of the window's map on a grid through the configuration space.
std::vector<mm::Classification> grid(const MainWindow& window) {
    const mm::Scene& scene = window.model()->scene();
    std::vector<mm::Classification> out;
    mm::Configuration q = mm::initialConfiguration(scene);
    const int n = 23;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            q[0] = scene.dofs[0].lo + (scene.dofs[0].hi - scene.dofs[0].lo) * (i + 0.5) / n;
            q[1] = scene.dofs[1].lo + (scene.dofs[1].hi - scene.dofs[1].lo) * (j + 0.5) / n;
            out.push_back(window.model()->map()->classify(q.values));
        }
    return out;
}

/// QSettings of these tests go to an INI file in a temporary folder; the application's names
/// and the default format are put back afterwards.
class TemporarySettings {
  public:
    TemporarySettings()
        : organisation_(QCoreApplication::organizationName()),
          application_(QCoreApplication::applicationName()), format_(QSettings::defaultFormat()) {
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.path());
        QCoreApplication::setOrganizationName("OrienteerTest");
        QCoreApplication::setApplicationName("orienteer-ui-tests");
        QSettings().clear();
    }
    ~TemporarySettings() {
        QCoreApplication::setOrganizationName(organisation_);
        QCoreApplication::setApplicationName(application_);
        QSettings::setDefaultFormat(format_);
    }
    QString dir() const { return dir_.path(); }

  private:
    QTemporaryDir dir_;
    QString organisation_, application_;
    QSettings::Format format_;
};

TEST(MainWindowFiles, AMapBuiltInTheWindowIsSavedAndOpensAgainWithTheSameClassification) {
    QTemporaryDir dir;
    const QString scenePath = dir.filePath("thin_wall.json");
    writeFile(scenePath, orienteer::test::kThinWall);
    for (const char* method : {"analytic", "collDetBox"}) {
        SCOPED_TRACE(method);
        const QString mapPath = dir.filePath(QString(method) + ".map");
        std::vector<mm::Classification> before;
        mm::Classification here{};
        {
            MainWindow window(false);
            window.openScene(scenePath);
            window.model()->requestMove(mm::Configuration{{-0.5, 1}}); // touching the wall
            MapBuildRequest request;
            request.method = method;
            request.depth = 6;
            request.threads = 1;
            ASSERT_EQ(build(window, request), "finished");
            ASSERT_NE(window.model()->map(), nullptr);
            EXPECT_EQ(window.model()->map()->method(), method);
            before = grid(window);
            here = window.model()->classification();
            ASSERT_TRUE(window.trySaveMap(mapPath)) << window.lastError().toStdString();
        }
        EXPECT_EQ(here, mm::Classification::Contact);
        MainWindow window(false);
        window.openScene(scenePath);
        ASSERT_TRUE(window.tryOpenMap(mapPath)) << window.lastError().toStdString();
        ASSERT_NE(window.model()->map(), nullptr);
        EXPECT_EQ(window.model()->map()->method(), method);
        EXPECT_TRUE(window.actSolidAction()->isEnabled());
        EXPECT_EQ(grid(window), before);
        window.model()->requestMove(mm::Configuration{{-0.5, 1}});
        EXPECT_EQ(window.model()->classification(), here);
    }
}

TEST(MainWindowFiles, RecentScenesAndViewOptionsAreKeptBetweenRuns) {
    TemporarySettings settings;
    QTemporaryDir dir;
    const QString thin = dir.filePath("thin_wall.json");
    writeFile(thin, orienteer::test::kThinWall);
    {
        MainWindow window;
        EXPECT_TRUE(window.recentScenes().isEmpty());
        window.openScene(thin);
        window.openScene(kRectangles);
        window.dofPanel()->setMode(DofPanel::Mode::RelativeStep);
        window.dofPanel()->setSteps(0.25, 7.5);
        window.sliceView()->setAxes(0, 2); // slider.x across, slider.theta up
        window.show();
        // The user drags the slice dock to the right and floats the DOF dock.
        auto* slice = window.findChild<QDockWidget*>("sliceDock");
        ASSERT_NE(slice, nullptr);
        window.addDockWidget(Qt::RightDockWidgetArea, slice);
        ASSERT_EQ(window.dockWidgetArea(slice), Qt::RightDockWidgetArea);
        QApplication::processEvents();
        window.close(); // as the user quits: the settings are written
    }
    MainWindow window;
    // Newest first, as absolute paths.
    ASSERT_EQ(window.recentScenes().size(), 2);
    EXPECT_EQ(window.recentScenes().at(0), QFileInfo(kRectangles).absoluteFilePath());
    EXPECT_EQ(window.recentScenes().at(1), QFileInfo(thin).absoluteFilePath());
    const QList<QAction*> actions = window.recentMenu()->actions();
    ASSERT_EQ(actions.size(), 2);
    EXPECT_TRUE(window.recentMenu()->isEnabled());
    // Open recent ▸ the thin wall: the scene opens with the kept DOF options.
    actions.at(1)->trigger();
    ASSERT_NE(window.model(), nullptr);
    EXPECT_EQ(window.model()->scene().name, "thin_wall");
    EXPECT_EQ(window.dofPanel()->mode(), DofPanel::Mode::RelativeStep);
    EXPECT_DOUBLE_EQ(window.dofPanel()->translateStep(), 0.25);
    EXPECT_DOUBLE_EQ(window.dofPanel()->rotateStepDegrees(), 7.5);
    // The docks are where the user left them.
    auto* slice = window.findChild<QDockWidget*>("sliceDock");
    ASSERT_NE(slice, nullptr);
    EXPECT_EQ(window.dockWidgetArea(slice), Qt::RightDockWidgetArea);
    EXPECT_EQ(window.dockWidgetArea(window.findChild<QDockWidget*>("dofDock")),
              Qt::LeftDockWidgetArea);
    // Slice axes 0 and 2 do not fit a 2-DOF scene: the default ones are kept...
    EXPECT_EQ(window.sliceView()->uDof(), 0u);
    EXPECT_EQ(window.sliceView()->vDof(), 1u);
    // ...and on the rectangles they come back.
    window.openScene(kRectangles);
    EXPECT_EQ(window.sliceView()->uDof(), 0u);
    EXPECT_EQ(window.sliceView()->vDof(), 2u);
    // Reopening moved the rectangles to the front again; nothing doubled.
    EXPECT_EQ(window.recentScenes().size(), 2);
    EXPECT_EQ(window.recentScenes().at(0), QFileInfo(kRectangles).absoluteFilePath());
}

TEST(MainWindowFiles, TheWindowWithoutSettingsNeitherReadsNorWritesThem) {
    TemporarySettings settings;
    QSettings().setValue("recentScenes", QStringList{"/somewhere/else.json"});
    MainWindow window(false);
    EXPECT_TRUE(window.recentScenes().isEmpty());
    window.openScene(kRectangles);
    window.saveSettings();
    EXPECT_EQ(QSettings().value("recentScenes").toStringList(),
              QStringList{"/somewhere/else.json"});
}

TEST(MainWindowFiles, CancelInTheStatusBarStopsTheBuildAndKeepsTheMapTheWindowHad) {
    MainWindow window(false);
    window.openScene(kRectangles);
    window.show();
    MapBuildRequest coarse;
    coarse.method = "collDetBox";
    coarse.depth = 3;
    coarse.workspaceDepth = 4;
    coarse.threads = 1;
    ASSERT_EQ(build(window, coarse), "finished");
    const auto kept = window.model()->map();
    ASSERT_NE(kept, nullptr);

    QSignalSpy ended(&window, &MainWindow::buildEnded);
    MapBuildRequest deep;
    deep.method = "collDetBSD";
    deep.depth = 12; // far too fine to finish in this test
    deep.threads = 1;
    ASSERT_TRUE(window.startBuild(deep));
    auto* cancel = window.findChild<QPushButton*>("cancelBuild");
    ASSERT_NE(cancel, nullptr);
    EXPECT_TRUE(cancel->isVisible());
    QTest::qWait(50);
    QTest::mouseClick(cancel, Qt::LeftButton);
    ASSERT_TRUE(ended.wait(30000));
    EXPECT_EQ(ended.takeFirst().at(0).toString(), "cancelled");
    EXPECT_FALSE(cancel->isVisible());
    EXPECT_FALSE(window.buildProgress()->isVisible());
    EXPECT_EQ(window.model()->map(), kept); // the cancelled build replaced nothing
    // And the next build runs to the end.
    EXPECT_EQ(build(window, coarse), "finished");
    EXPECT_NE(window.model()->map(), kept);
}

TEST(MainWindowFiles, APreciseBuildIsCancelledTooAndTheWindowCarriesOn) {
    MainWindow window(false);
    window.openScene(QString(ORIENTEER_SOURCE_DIR) + "/resources/scenes/housing_catch_2d.json");
    QSignalSpy ended(&window, &MainWindow::buildEnded);
    MapBuildRequest analytic;
    analytic.method = "analytic";
    ASSERT_TRUE(window.startBuild(analytic));
    // Cancelled before the result reaches the window: no map, however fast the build was.
    QTest::mouseClick(window.findChild<QPushButton*>("cancelBuild"), Qt::LeftButton);
    ASSERT_TRUE(ended.wait(120000));
    EXPECT_EQ(ended.takeFirst().at(0).toString(), "cancelled");
    EXPECT_EQ(window.model()->map(), nullptr);
    EXPECT_TRUE(window.lastError().isEmpty());
    EXPECT_FALSE(window.buildJob()->running());
}

TEST(MainWindowFiles, BadFilesEndInAReadableMessageAndTheWindowKeepsItsSceneAndMap) {
    QTemporaryDir dir;
    MainWindow window(false);
    window.openScene(kRectangles);
    MapBuildRequest coarse;
    coarse.method = "collDetBox";
    coarse.depth = 3;
    coarse.workspaceDepth = 4;
    coarse.threads = 1;
    ASSERT_EQ(build(window, coarse), "finished");
    const auto map = window.model()->map();

    struct Case {
        QString file;
        QByteArray bytes; ///< empty: the file does not exist
        QString words;    ///< what the message must say besides the file name
    };
    const std::vector<Case> scenes{
        {"missing.json", {}, "Cannot open the scene"},
        {"truncated.json", R"({"name": "x", "workspace": {"dims": 2,)", "Cannot open the scene"},
        {"bad_dof.json",
         R"({"name": "x", "workspace": {"dims": 2, "box": [[0, 1], [0, 1]]}, "obstacles": [],
             "nomads": [{"name": "n", "shape": {"box": [[0, 1], [0, 1]]},
                         "dofs": [{"name": "x", "type": "slide", "axis": "x", "range": [0, 1]}]}],
             "manipulators": []})",
         "Cannot open the scene"},
        {"image.json", QByteArray("\x89PNG\r\n\x1a\n\0\0\0", 11), "Cannot open the scene"},
    };
    for (const Case& c : scenes) {
        SCOPED_TRACE(c.file.toStdString());
        const QString path = dir.filePath(c.file);
        if (!c.bytes.isEmpty()) writeFile(path, c.bytes);
        EXPECT_FALSE(window.tryOpenScene(path));
        EXPECT_TRUE(window.lastError().startsWith(c.words)) << window.lastError().toStdString();
        EXPECT_TRUE(window.lastError().contains(c.file)) << window.lastError().toStdString();
        EXPECT_EQ(window.model()->scene().name, "rectangles");
        EXPECT_EQ(window.model()->map(), map);
    }

    // Maps: not a map at all, a truncated one, and a good map of another scene.
    const QString otherScene = dir.filePath("thin_wall.json");
    writeFile(otherScene, orienteer::test::kThinWall);
    const QString otherMap = dir.filePath("thin_wall.map");
    {
        MainWindow other(false);
        other.openScene(otherScene);
        ASSERT_EQ(build(other, coarse), "finished");
        ASSERT_TRUE(other.trySaveMap(otherMap));
    }
    QFile good(otherMap);
    ASSERT_TRUE(good.open(QIODevice::ReadOnly));
    const QByteArray mapBytes = good.readAll();
    const QString notAMap = dir.filePath("notes.map");
    writeFile(notAMap, "these are my notes\n");
    const QString cut = dir.filePath("cut.map");
    writeFile(cut, mapBytes.left(mapBytes.size() / 2));
    for (const QString& path : {notAMap, cut, otherMap, dir.filePath("missing.map")}) {
        SCOPED_TRACE(path.toStdString());
        EXPECT_FALSE(window.tryOpenMap(path));
        EXPECT_TRUE(window.lastError().startsWith("Cannot open the map"))
            << window.lastError().toStdString();
        EXPECT_TRUE(window.lastError().contains(QFileInfo(path).fileName()))
            << window.lastError().toStdString();
        EXPECT_EQ(window.model()->map(), map);
    }

    // Saving where no file can be written.
    EXPECT_FALSE(window.trySaveMap(dir.filePath("no_such_folder/x.map")));
    EXPECT_TRUE(window.lastError().startsWith("Cannot save the map"))
        << window.lastError().toStdString();
    EXPECT_TRUE(window.lastError().contains("no_such_folder")) << window.lastError().toStdString();

    // A recent scene that has gone since: its menu entry reports, nothing else happens.
    const QString gone = dir.filePath("gone.json");
    writeFile(gone, orienteer::test::kThinWall);
    window.openScene(gone);
    window.openScene(kRectangles);
    QFile::remove(gone);
    QAction* entry = nullptr;
    for (QAction* a : window.recentMenu()->actions())
        if (a->text().contains("gone.json")) entry = a;
    ASSERT_NE(entry, nullptr);
    entry->trigger();
    EXPECT_TRUE(window.lastError().startsWith("Cannot open the scene"));
    EXPECT_TRUE(window.lastError().contains("gone.json"));
    EXPECT_EQ(window.model()->scene().name, "rectangles");
}

TEST(MainWindowFiles, WithoutAMapThereIsNothingToSaveAndTheMessageSaysSo) {
    QTemporaryDir dir;
    MainWindow window(false);
    EXPECT_FALSE(window.trySaveMap(dir.filePath("x.map")));
    EXPECT_TRUE(window.lastError().contains("no map")) << window.lastError().toStdString();
    window.openScene(kRectangles);
    EXPECT_FALSE(window.trySaveMap(dir.filePath("x.map")));
    EXPECT_TRUE(window.lastError().contains("no map")) << window.lastError().toStdString();
    EXPECT_FALSE(QFile::exists(dir.filePath("x.map")));
}

} // namespace
