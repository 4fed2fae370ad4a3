// Drive mode in the window (thesis §9.6.1, Figure 9.2; docs/ui.md "Drive mode") on the indexing
// stroke of resources/scenes/indexing_2d.json: the user marks the bar driven and the wheel free
// (or fixed) and drags the bar's slider; the wheel's slider follows to where `cspace drive` on
// the same scene says the wheel ends, the log lists the contact events the CLI prints, a jam
// shows and stops the bar's slider, and the C-space slice draws the drive's states. Ground
// truth: the `cspace drive` program (its FCL naming of the bodies) and, for the trajectory,
// mapmakers drive() called directly.
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/drive_panel.hpp"
#include "orienteer/ui/drive_start.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/orienteer_args.hpp"
#include "orienteer/ui/window_screenshot.hpp"
#include "util/run_process.hpp"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;
using orienteer::test::runProgram;

const std::string kScene = std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/indexing_2d.json";
constexpr std::size_t kWheel = 0, kBar = 1; // the scene's DOF order: wheel.angle, bar.y

/// What `cspace drive` prints for a stroke of the bar to 4 from the scene's initial
/// configuration: the contact lines (t, bodies) and the end.
struct CliDrive {
    std::vector<std::pair<double, std::string>> contacts;
    std::vector<double> end;
    bool jammed = false;
    double t = 1;
};

CliDrive cliDrive(bool wheelFree) {
    const fs::path map =
        fs::temp_directory_path() / ("drive_ui_" + std::to_string(getpid()) + ".map");
    const auto built =
        runProgram("cspace", {"map", kScene, "-o", map.string(), "--method", "analytic"});
    EXPECT_EQ(built.status, 0) << built.err;
    std::vector<std::string> args = {"drive",   map.string(), "--from",  "wheel.angle=0,bar.y=-1",
                                     "--drive", "bar.y=4",    "--scene", kScene};
    if (wheelFree) args.insert(args.end(), {"--free", "wheel.angle"});
    const auto r = runProgram("cspace", args);
    fs::remove(map);
    EXPECT_EQ(r.status, 0) << r.err;
    CliDrive d;
    const std::regex contact(R"(t=(\S+) contact (\S+) (\S+))");
    const std::regex end(R"(end: wheel\.angle=(\S+),bar\.y=(\S+) (reached|jammed at t=(\S+)))");
    std::istringstream in(r.out);
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_match(line, m, contact))
            d.contacts.push_back({std::stod(m[1]), m[2].str() + " " + m[3].str()});
        else if (std::regex_match(line, m, end)) {
            d.end = {std::stod(m[1]), std::stod(m[2])};
            d.jammed = m[3].str() != "reached";
            if (d.jammed) d.t = std::stod(m[4]);
        }
    }
    EXPECT_EQ(d.end.size(), 2u) << r.out;
    return d;
}

struct DriveWindow {
    MainWindow window{false};
    mm::Scene scene = mm::loadScene(kScene);
    std::shared_ptr<const mm::PreciseMap> map =
        std::make_shared<const mm::PreciseMap>(mm::PreciseMap::build(scene));
    DriveWindow(mm::DriveRole wheel) {
        window.openScene(QString::fromStdString(kScene));
        window.setMap(map, "built in the test");
        window.resize(1100, 750);
        window.show();
        QApplication::processEvents();
        // The user's clicks: Drive mode on, then the roles in the DOF panel's selectors.
        window.driveAction()->trigger();
        window.dofPanel()->roleBox(kBar)->setCurrentIndex(1); // driven
        window.dofPanel()->roleBox(kWheel)->setCurrentIndex(wheel == mm::DriveRole::Free ? 2 : 0);
        QApplication::processEvents();
    }
    DrivePanel* drive() const { return window.drivePanel(); }
    double value(std::size_t k) const { return window.model()->configuration()[k]; }
    /// Drags the bar's slider to `ticks` and waits for the drives to end.
    void dragBar(int ticks) {
        window.dofPanel()->slider(kBar)->setValue(ticks);
        drive()->waitForDrives();
        QApplication::processEvents();
    }
    /// The drive the window ran, run again directly on the same map.
    mm::DriveResult direct(mm::DriveRole wheel) const {
        return mm::drive(*map, {{0, -1}, {wheel, mm::DriveRole::Driven}, {0, 4}});
    }
};

TEST(DriveMode, TheRoleSelectorsShowWithDriveModeAndDriveModeNeedsAMap) {
    MainWindow window(false);
    window.openScene(QString::fromStdString(kScene));
    window.show();
    QApplication::processEvents();
    EXPECT_FALSE(window.driveAction()->isEnabled()); // no map yet
    EXPECT_FALSE(window.dofPanel()->roleBox(kBar)->isVisible());
    window.setMap(
        std::make_shared<const mm::PreciseMap>(mm::PreciseMap::build(window.model()->scene())),
        "test");
    ASSERT_TRUE(window.driveAction()->isEnabled());
    window.driveAction()->trigger();
    QApplication::processEvents();
    EXPECT_TRUE(window.dofPanel()->roleBox(kBar)->isVisible());
    EXPECT_TRUE(window.drivePanel()->isVisible());
    window.driveAction()->trigger();
    QApplication::processEvents();
    EXPECT_FALSE(window.dofPanel()->roleBox(kBar)->isVisible());
}

TEST(DriveMode, TheBarsStrokeTurnsTheWheelSliderToTheCliAnswerAndLogsItsContact) {
    const CliDrive cli = cliDrive(true);
    ASSERT_FALSE(cli.jammed);
    ASSERT_EQ(cli.contacts.size(), 1u);
    DriveWindow w(mm::DriveRole::Free);
    w.dragBar(DofPanel::kSliderTicks); // the stroke's end, bar.y = 4
    EXPECT_EQ(w.drive()->lastOutcome().kind, DriveOutcome::Kind::Reached);
    EXPECT_DOUBLE_EQ(w.value(kBar), 4);
    EXPECT_NEAR(w.value(kWheel), cli.end[0], 1e-9);
    // The thesis' closed form, atan2(sqrt(5.09), 2) + atan2(0.3, 3), within the drive's chord
    // tolerance on the curved contact.
    EXPECT_NEAR(w.value(kWheel), std::atan2(std::sqrt(5.09), 2) + std::atan2(0.3, 3), 1e-3);
    // The wheel's slider and spin box followed (the spin box in degrees).
    EXPECT_NEAR(w.window.dofPanel()->spinBox(kWheel)->value(), cli.end[0] * 180 / std::numbers::pi,
                0.01);
    const mm::Dof& wheel = w.scene.dofs[kWheel];
    EXPECT_EQ(
        w.window.dofPanel()->slider(kWheel)->value(),
        std::lround((cli.end[0] - wheel.lo) / (wheel.hi - wheel.lo) * DofPanel::kSliderTicks));
    // The log: the CLI's one contact line, same t, same bodies.
    QListWidget* log = w.drive()->log();
    ASSERT_EQ(log->count(), 1);
    EXPECT_NEAR(log->item(0)->data(DrivePanel::kTRole).toDouble(), cli.contacts[0].first, 1e-9);
    EXPECT_EQ(log->item(0)->data(DrivePanel::kBodiesRole).toString().toStdString(),
              cli.contacts[0].second);
    EXPECT_TRUE(log->item(0)->text().contains("contact wheel bar"))
        << log->item(0)->text().toStdString();
    EXPECT_TRUE(w.drive()->stateLabel()->text().contains("reached"));
}

TEST(DriveMode, TheSlicesTrajectoryIsTheDrivesStatesAndIsDrawn) {
    DriveWindow w(mm::DriveRole::Free);
    w.dragBar(DofPanel::kSliderTicks);
    const mm::DriveResult r = w.direct(mm::DriveRole::Free);
    // The drive's states, a state repeated at once (where a stretch began at an event) kept once.
    std::vector<std::vector<double>> states;
    for (const auto& q : r.trajectory)
        if (states.empty() || q != states.back()) states.push_back(q);
    if (states.back() != r.end) states.push_back(r.end);
    const auto& drawn = w.window.sliceView()->trajectory();
    ASSERT_GE(drawn.size(), 3u); // straight up to the arm, then along it
    EXPECT_EQ(drawn, states);
    EXPECT_EQ(drawn, w.drive()->trajectory());
    // The first stretch (only the bar moves: wheel 0, bar from -1 to the contact at -0.3) is
    // drawn in the trajectory colour, across the slice (wheel.angle) and up (bar.y).
    ASSERT_EQ(w.window.sliceView()->uDof(), kWheel);
    const QImage image = w.window.sliceView()->image();
    const QPoint p = w.window.sliceView()->pixelOf(0, -0.65);
    EXPECT_EQ(image.pixelColor(p), CSpaceSliceView::trajectoryColour());
    // Clear empties the log and the polyline.
    w.drive()->clearButton()->click();
    EXPECT_TRUE(w.window.sliceView()->trajectory().empty());
    EXPECT_EQ(w.drive()->log()->count(), 0);
}

TEST(DriveMode, AWheelHeldFixedJamsTheBarWhichStopsAtTheJamPoint) {
    const CliDrive cli = cliDrive(false);
    ASSERT_TRUE(cli.jammed);
    DriveWindow w(mm::DriveRole::Fixed);
    w.dragBar(DofPanel::kSliderTicks);
    EXPECT_EQ(w.drive()->lastOutcome().kind, DriveOutcome::Kind::Jammed);
    EXPECT_NEAR(w.drive()->lastOutcome().result.t, cli.t, 1e-9);
    EXPECT_NEAR(w.value(kBar), cli.end[1], 1e-9);
    EXPECT_DOUBLE_EQ(w.value(kWheel), 0);
    // The bar's slider stops at the jam point (bar.y = -0.3: 14 % of [-1, 4]), not at the end.
    EXPECT_EQ(w.window.dofPanel()->slider(kBar)->value(), 140);
    EXPECT_NEAR(w.window.dofPanel()->spinBox(kBar)->value(), cli.end[1], 1e-4);
    // Shown clearly: "jammed" on the jam colour, and in the status bar and the log.
    QLabel* state = w.drive()->stateLabel();
    EXPECT_TRUE(state->text().contains("jammed")) << state->text().toStdString();
    const QImage label = state->grab().toImage();
    EXPECT_EQ(label.pixelColor(2, label.height() / 2), DrivePanel::jamColour());
    EXPECT_TRUE(w.window.statusLabel()->text().contains("jammed"));
    QListWidget* log = w.drive()->log();
    ASSERT_EQ(log->count(), 2); // the contact, then the jam
    EXPECT_EQ(log->item(0)->data(DrivePanel::kBodiesRole).toString().toStdString(),
              cli.contacts.at(0).second);
    EXPECT_TRUE(log->item(1)->text().contains("jammed"));
    // Pushing on against the jam: the bar stays, and the jam is not logged again.
    w.dragBar(900);
    EXPECT_NEAR(w.value(kBar), cli.end[1], 1e-9);
    EXPECT_EQ(log->count(), 2);
}

TEST(DriveMode, ADragInManyStepsFollowsTheContactAndLogsItOnce) {
    const CliDrive cli = cliDrive(true);
    DriveWindow w(mm::DriveRole::Free);
    QSlider* bar = w.window.dofPanel()->slider(kBar);
    // Slider events faster than drives end: they wait and are coalesced, the last one driven.
    for (int ticks = 20; ticks <= DofPanel::kSliderTicks; ticks += 20)
        bar->setValue(ticks);
    w.drive()->waitForDrives();
    QApplication::processEvents();
    EXPECT_DOUBLE_EQ(w.value(kBar), 4);
    // Piecewise drives meet the same arm and slide it the same way (chord tolerance apart).
    EXPECT_NEAR(w.value(kWheel), cli.end[0], 1e-3);
    ASSERT_EQ(w.drive()->log()->count(), 1);
    EXPECT_EQ(w.drive()->log()->item(0)->data(DrivePanel::kBodiesRole).toString().toStdString(),
              cli.contacts.at(0).second);
}

// On a cell-tree map the drive runs over the cells (docs/cspace.md "cspace drive", approximate):
// the bar moves, the dock shows the approximate note, and every state the drive passed through
// is in a safe cell of the map.
TEST(DriveMode, OnACellTreeMapTheDriveRunsAndSaysItIsApproximate) {
    MainWindow window(false);
    window.openScene(QString::fromStdString(kScene));
    mm::ProjectionOptions o;
    o.depth = 7;
    o.threads = 1;
    std::shared_ptr<const mm::CellTree> cells =
        mm::buildOmnimodelMap(window.model()->scene(), "collDetBSD", o);
    window.setMap(cells, "test");
    window.resize(1100, 750);
    window.show();
    QApplication::processEvents();
    ASSERT_TRUE(window.driveAction()->isEnabled());
    window.driveAction()->trigger();
    window.dofPanel()->setRole(kBar, mm::DriveRole::Driven);
    window.dofPanel()->setRole(kWheel, mm::DriveRole::Free);
    window.dofPanel()->slider(kBar)->setValue(DofPanel::kSliderTicks);
    window.drivePanel()->waitForDrives();
    QApplication::processEvents();
    const QString state = window.drivePanel()->stateLabel()->text();
    EXPECT_FALSE(state.startsWith("no drive:")) << state.toStdString();
    const QLabel* note = window.drivePanel()->noteLabel();
    EXPECT_TRUE(note->isVisible());
    EXPECT_TRUE(note->text().startsWith("note: cell-tree map (collDetBSD, depth 7): approximate"))
        << note->text().toStdString();
    // The bar was pushed up from y = −1.
    EXPECT_GT(window.model()->configuration()[kBar], 0);
    ASSERT_FALSE(window.drivePanel()->trajectory().empty());
    for (const auto& q : window.drivePanel()->trajectory())
        EXPECT_EQ(cells->classify(q), mm::Classification::Safe);
    EXPECT_EQ(cells->classify(window.model()->configuration().values), mm::Classification::Safe);
}

TEST(DriveMode, StartsFromTheCommandLineAndRefusesBadInputNamingTheOption) {
    const std::string map =
        (fs::temp_directory_path() / ("drive_ui_start_" + std::to_string(getpid()) + ".map"))
            .string();
    ASSERT_EQ(runProgram("cspace", {"map", kScene, "-o", map, "--method", "analytic"}).status, 0);
    const WindowScreenshot shot =
        screenshotMainWindow(kScene, map, "wheel.angle=0,bar.y=-1", QSize(900, 600),
                             [](MainWindow& w) { startDrive(w, "bar.y=4", "wheel.angle"); });
    // The trajectory's colour is in the picture (the slice dock shows it).
    int orange = 0;
    for (int y = 0; y < shot.image.height(); ++y)
        for (int x = 0; x < shot.image.width(); ++x)
            orange += shot.image.pixelColor(x, y) == CSpaceSliceView::trajectoryColour();
    EXPECT_GT(orange, 20);
    for (const auto& [drive, message] :
         std::vector<std::pair<std::string, std::string>>{{"z=3", "--drive: unknown DOF 'z'"},
                                                          {"bar.y", "--drive: expected dof=value"},
                                                          {"bar.y=9", "--drive: "}}) {
        try {
            screenshotMainWindow(kScene, map, "wheel.angle=0,bar.y=-1", QSize(900, 600),
                                 [&](MainWindow& w) { startDrive(w, drive, std::nullopt); });
            ADD_FAILURE() << drive << " was accepted";
        } catch (const ScreenshotInputError& e) {
            EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
        }
    }
    fs::remove(map);
}

} // namespace

namespace {

TEST(DriveModeArgs, DriveNeedsAMapAndFreeNeedsDrive) {
    using orienteer::ui::parseOrienteerArgs;
    using orienteer::ui::UsageError;
    const auto args = parseOrienteerArgs(
        {"s.json", "--map", "m.map", "--drive", "bar.y=4", "--free=wheel.angle"});
    EXPECT_EQ(args.drive, "bar.y=4");
    EXPECT_EQ(args.free, "wheel.angle");
    const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
        {{"s.json", "--drive", "bar.y=4"}, "--drive needs --map"},
        {{"s.json", "--map", "m.map", "--free", "wheel.angle"}, "--free needs --drive"},
        {{"--drive", "bar.y=4"}, "--drive needs a SCENE"},
    };
    for (const auto& [argv, message] : bad) {
        try {
            parseOrienteerArgs(argv);
            ADD_FAILURE() << message;
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
        }
    }
}

} // namespace
