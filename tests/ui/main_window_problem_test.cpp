// OMPL.app problems (.cfg) opened straight into the window (issue #13 item 5; docs/cspace.md
// "cspace import", "orienteer"): the scene is the one `cspace import` writes, File ▸ Save scene
// as… writes exactly that file (mesh paths relative to where it is saved, atomically), a broken
// .cfg ends in a message naming the file and line with the window unchanged, and the command
// line takes a .cfg as its SCENE.
#include "orienteer/mapmakers/io/ompl_problem.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/main_window.hpp"

#include "util/run_process.hpp"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace mm = orienteer::mapmakers;
using orienteer::ui::MainWindow;

const std::string kData = std::string(ORIENTEER_SOURCE_DIR) + "/tests/data/omplapp";
const QString kMaze = QString::fromStdString(kData + "/Maze_planar.cfg");

std::string slurp(const QString& path) {
    std::ifstream in(path.toStdString(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

QString write(const QTemporaryDir& dir, const QString& name, const std::string& text) {
    const QString path = dir.filePath(name);
    std::ofstream(path.toStdString(), std::ios::binary) << text;
    return path;
}

} // namespace

TEST(MainWindowProblem, AMazeCfgOpensAsThePlanarSceneCspaceImportMakes) {
    MainWindow window(false);
    ASSERT_TRUE(window.tryOpenScene(kMaze)) << window.lastError().toStdString();
    const mm::Scene& scene = window.model()->scene();
    EXPECT_EQ(scene.name, "Maze");
    EXPECT_EQ(scene.dims, 2);
    ASSERT_EQ(scene.dimension(), 3u);
    EXPECT_EQ(scene.dofs[0].fullName, "robot.x");
    EXPECT_EQ(scene.dofs[2].fullName, "robot.theta");
    // start becomes the initial configuration (start.x = 0.01, start.y = -0.15).
    EXPECT_NEAR(window.model()->configuration()[0], 0.01, 1e-12);
    EXPECT_NEAR(window.model()->configuration()[1], -0.15, 1e-12);
    EXPECT_TRUE(window.statusLabel()->text().contains("OMPL.app problem"))
        << window.statusLabel()->text().toStdString();
    // The same scene as a scene file beside the .cfg would be: the same content hash, so maps
    // built from either fit both.
    const mm::ImportedProblem beside = mm::importOmplProblem(kMaze.toStdString(), kData);
    EXPECT_EQ(scene.contentHash, mm::parseScene(beside.sceneJson, kData + "/x.json").contentHash);
}

TEST(MainWindowProblem, SaveSceneAsWritesTheImportWithMeshPathsFromItsFolder) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    ASSERT_TRUE(QDir(dir.path()).mkpath("scenes/maze"));
    const QString target = dir.filePath("scenes/maze/maze.json");
    MainWindow window(false);
    QAction* saveAs = nullptr;
    for (QAction* a : window.menuBar()->actions().front()->menu()->actions())
        if (a->text().startsWith("Save scene")) saveAs = a;
    ASSERT_NE(saveAs, nullptr) << "File ▸ Save scene as… is missing";
    EXPECT_FALSE(saveAs->isEnabled()) << "nothing to save without a scene";
    ASSERT_TRUE(window.tryOpenScene(kMaze)) << window.lastError().toStdString();
    EXPECT_TRUE(saveAs->isEnabled());
    ASSERT_TRUE(window.trySaveScene(target)) << window.lastError().toStdString();

    // Byte for byte what `cspace import Maze_planar.cfg -o scenes/maze/maze.json` writes.
    const std::string text = slurp(target);
    const std::string imported =
        mm::importOmplProblem(kMaze.toStdString(), dir.filePath("scenes/maze").toStdString())
            .sceneJson;
    EXPECT_EQ(text, imported);
    EXPECT_NE(text.find("\"file\": \"../../"), std::string::npos) << "not relative:\n" << text;
    // Only the file: no staging file left beside it.
    EXPECT_EQ(QDir(dir.filePath("scenes/maze")).entryList(QDir::Files), QStringList{"maze.json"});
    // It opens again, as the same scene (its hash differs: the mesh paths are other text).
    const mm::Scene saved = mm::loadScene(target.toStdString());
    EXPECT_EQ(saved.name, "Maze");
    EXPECT_EQ(saved.dimension(), 3u);
    EXPECT_EQ(saved.obstacles.size(), 1u);

    // A scene file saved elsewhere keeps finding its meshes.
    MainWindow again(false);
    ASSERT_TRUE(again.tryOpenScene(target)) << again.lastError().toStdString();
    const QString moved = dir.filePath("copy.json");
    ASSERT_TRUE(again.trySaveScene(moved)) << again.lastError().toStdString();
    EXPECT_NE(slurp(moved).find("\"file\": \"../"), std::string::npos) << slurp(moved);
    EXPECT_NO_THROW(mm::loadScene(moved.toStdString()));
}

TEST(MainWindowProblem, ABrokenCfgIsAMessageNamingItsFileAndLineAndTheWindowKeepsItsScene) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    std::string cfg = slurp(kMaze);
    // Relative mesh names resolve beside the .cfg: point them back at the data folder.
    for (const char* mesh : {"car2_planar_robot.dae", "Maze_planar_env.dae"})
        cfg.replace(cfg.find(mesh), std::string(mesh).size(), kData + "/" + mesh);
    MainWindow window(false);
    ASSERT_TRUE(window.tryOpenScene(write(dir, "good.cfg", cfg)))
        << window.lastError().toStdString();
    const std::string name = window.model()->scene().name;

    std::string badNumber = cfg;
    badNumber.replace(badNumber.find("start.y = -0.15"), 15, "start.y = abc");
    EXPECT_FALSE(window.tryOpenScene(write(dir, "badnum.cfg", badNumber)));
    EXPECT_TRUE(window.lastError().contains("Cannot open the scene"));
    EXPECT_TRUE(window.lastError().contains("badnum.cfg:6: start.y: expected a finite number"))
        << window.lastError().toStdString();

    std::string noSection = cfg;
    noSection.replace(noSection.find("[problem]"), 9, "[problem");
    EXPECT_FALSE(window.tryOpenScene(write(dir, "header.cfg", noSection)));
    EXPECT_TRUE(window.lastError().contains("header.cfg:1: expected a section header"))
        << window.lastError().toStdString();

    std::string noMesh = cfg;
    noMesh.replace(noMesh.find(kData + "/Maze_planar_env.dae"), kData.size() + 20, "gone.dae");
    EXPECT_FALSE(window.tryOpenScene(write(dir, "nomesh.cfg", noMesh)));
    EXPECT_TRUE(window.lastError().contains("nomesh.cfg:4: world: mesh file"))
        << window.lastError().toStdString();

    // A mesh file that is not a mesh: the loader's message, naming the .cfg.
    write(dir, "junk.dae", "this is not COLLADA");
    std::string junk = cfg;
    junk.replace(junk.find(kData + "/Maze_planar_env.dae"), kData.size() + 20, "junk.dae");
    EXPECT_FALSE(window.tryOpenScene(write(dir, "junk.cfg", junk)));
    EXPECT_TRUE(window.lastError().contains("junk.cfg")) << window.lastError().toStdString();
    EXPECT_TRUE(window.lastError().contains("junk.dae")) << window.lastError().toStdString();

    EXPECT_EQ(window.model()->scene().name, name) << "a failed open replaced the scene";
}

TEST(MainWindowProblem, TheCommandLineOpensACfg) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const std::string png = dir.filePath("maze.png").toStdString();
    auto r = orienteer::test::runProgram("orienteer",
                                         {kMaze.toStdString(), "--at",
                                          "robot.x=0.01,robot.y=-0.15,robot.theta=0",
                                          "--screenshot", png, "--size", "400x300"},
                                         {"DISPLAY=", "WAYLAND_DISPLAY=", "QT_QPA_PLATFORM="});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "classification: safe\n") << r.err;
    EXPECT_TRUE(QFile::exists(QString::fromStdString(png)));
}

// A URDF robot opens alone (docs/cspace.md "orienteer"): one manipulator with the URDF's joints as
// DOFs, a workspace that holds it, and File ▸ Save scene as… writes a scene file that finds the
// URDF from wherever it is saved.
TEST(MainWindowProblem, AUrdfOpensAsAManipulatorSceneAndSavesAsAScene) {
    const QString urdf =
        QString::fromStdString(std::string(ORIENTEER_SOURCE_DIR) +
                               "/resources/robots/six_axis_arm/urdf/six_axis_arm.urdf");
    MainWindow window(false);
    ASSERT_TRUE(window.tryOpenScene(urdf)) << window.lastError().toStdString();
    const mm::Scene& scene = window.model()->scene();
    EXPECT_EQ(scene.name, "six_axis_arm");
    EXPECT_EQ(scene.dims, 3);
    ASSERT_EQ(scene.manipulators.size(), 1u);
    EXPECT_EQ(scene.dimension(), 6u);
    EXPECT_TRUE(scene.obstacles.empty());
    EXPECT_EQ(scene.dofs[0].name, "shoulder_pan");
    EXPECT_TRUE(window.statusLabel()->text().contains("URDF robot"))
        << window.statusLabel()->text().toStdString();
    // The same arm as the resources scene reads it: the same links in the same places.
    const mm::Scene resource =
        mm::loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/six_axis_arm.json");
    ASSERT_EQ(resource.manipulators.size(), 1u);
    ASSERT_EQ(resource.manipulators[0].links.size(), scene.manipulators[0].links.size());
    for (std::size_t i = 0; i < resource.manipulators[0].links.size(); ++i) {
        EXPECT_EQ(resource.manipulators[0].links[i].name, scene.manipulators[0].links[i].name);
        EXPECT_TRUE(
            resource.manipulators[0].links[i].next.isApprox(scene.manipulators[0].links[i].next));
    }
    // The workspace holds the arm at full stretch.
    double reach = 0;
    for (const auto& l : scene.manipulators[0].links)
        reach += l.originTranslate.norm() + l.next.norm();
    for (int k = 0; k < 3; ++k)
        EXPECT_GE(scene.boxHi[k], reach);

    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString target = dir.filePath("arm.json");
    ASSERT_TRUE(window.trySaveScene(target)) << window.lastError().toStdString();
    const mm::Scene saved = mm::loadScene(target.toStdString());
    EXPECT_EQ(saved.dimension(), 6u);
    EXPECT_EQ(saved.manipulators[0].links.size(), scene.manipulators[0].links.size());
}

TEST(MainWindowProblem, ABrokenUrdfIsAMessageNamingItsFile) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString bad = write(dir, "broken.urdf", "<robot name=\"x\"><link name=\"a\"></robot");
    MainWindow window(false);
    EXPECT_FALSE(window.tryOpenScene(bad));
    EXPECT_TRUE(window.lastError().contains("broken.urdf")) << window.lastError().toStdString();
}
