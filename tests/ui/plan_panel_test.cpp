// The Plan panel (thesis §9.6.2; docs/cspace.md "cspace plan") in the main window, on the plan
// scenes of tests/data/plan: a path found is drawn as a polyline in the C-space slice (pixels
// read back where the path's points must land, worked out here from the DOF ranges) and as
// ghosts in the workspace (the blended colour at the goal's pixel); the bodies follow the path
// slider and Play, each place checked safe by the ground truth (FCL); a path round through ±π
// leaves the slice at one edge and comes back at the other; no path shows the proof's wall over
// the slice, its cells prohibited by FCL; Cancel; the CSV export read back.
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/plan_job.hpp"
#include "orienteer/ui/plan_panel.hpp"
#include "orienteer/ui/workspace_picture.hpp"
#include "orienteer/ui/workspace_view.hpp"

#include "ui/thin_wall_scene.hpp"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

constexpr double kPi = std::numbers::pi;

std::string dataPath(const std::string& file) {
    return (std::filesystem::path(ORIENTEER_SOURCE_DIR) / "tests/data/plan" / file).string();
}

/// A window on a plan scene with its collDetBSD map, shown at a fixed size.
struct PlanWindow {
    explicit PlanWindow(const std::string& scene, int depth = 7) : window(false) {
        window.openScene(QString::fromStdString(dataPath(scene)));
        mm::ProjectionOptions o;
        o.depth = depth;
        window.setMap(mm::buildOmnimodelMap(window.model()->scene(), "collDetBSD", o), "test");
        window.resize(1300, 900);
        window.show();
        QApplication::processEvents();
    }
    PlanPanel& panel() { return *window.planPanel(); }
    CSpaceSliceView& slice() { return *window.sliceView(); }
    const mm::Scene& scene() { return window.model()->scene(); }
    /// Plans and waits for the outcome.
    QString plan() {
        QSignalSpy ended(&panel(), &PlanPanel::planEnded);
        EXPECT_TRUE(panel().plan());
        EXPECT_TRUE(ended.wait(20000));
        return ended.isEmpty() ? QString() : ended.front().front().toString();
    }
    MainWindow window;
};

/// The slice pixel of DOF values (u, v), from the DOFs' ranges: u left to right, v bottom to
/// top, each over its whole range.
QPoint slicePixel(const CSpaceSliceView& view, const mm::Scene& scene, double u, double v) {
    const mm::Dof& du = scene.dofs[view.uDof()];
    const mm::Dof& dv = scene.dofs[view.vDof()];
    const QSize size = view.image().size();
    return QPoint(
        static_cast<int>(std::floor((u - du.lo) / (du.hi - du.lo) * size.width())),
        static_cast<int>(std::floor((1 - (v - dv.lo) / (dv.hi - dv.lo)) * size.height())));
}

/// With ORIENTEER_SCREENSHOT_DIR set, the window as a PNG there, to look at.
void saveToLookAt(MainWindow& window, const char* name) {
    if (const char* dir = std::getenv("ORIENTEER_SCREENSHOT_DIR"))
        window.grab().save(QString(dir) + "/" + name);
}

bool colourNear(const QImage& image, QPoint p, const QColor& c, int radius = 1) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const QPoint q = p + QPoint(dx, dy);
            if (image.rect().contains(q) && image.pixelColor(q) == c) return true;
        }
    return false;
}

int count(const QImage& image, const QColor& c, int rowFrom = 0, int rowTo = -1) {
    if (rowTo < 0) rowTo = image.height();
    int n = 0;
    for (int y = rowFrom; y < rowTo; ++y)
        for (int x = 0; x < image.width(); ++x)
            n += image.pixelColor(x, y) == c;
    return n;
}

TEST(PlanPanel, APathOutOfTheRoomShowsInTheSliceAndAsGhosts) {
    PlanWindow w("room_wide_doors.json");
    PlanPanel& panel = w.panel();
    ASSERT_EQ(panel.start().values, (std::vector<double>{0, 0})); // the initial configuration
    ASSERT_TRUE(panel.goal());
    EXPECT_EQ(panel.goal()->values, (std::vector<double>{6, 0})); // the scene's goal
    EXPECT_EQ(count(w.slice().image(), CSpaceSliceView::pathColour()), 0);
    // North of the room: out through a door and round a corner.
    w.window.requestMove(mm::Configuration{{0, 6}});
    QTest::mouseClick(panel.findChild<QPushButton*>("goalHere"), Qt::LeftButton);
    EXPECT_EQ(panel.goal()->values, (std::vector<double>{0, 6}));
    w.window.requestMove(mm::Configuration{{0, 0}});
    ASSERT_EQ(w.plan(), "found");
    const mm::PlanResult& r = *panel.result();
    ASSERT_GT(r.path.size(), 2u); // the straight way crosses the north wall
    EXPECT_EQ(panel.outcomeLabel()->text().toStdString(),
              "path: " + std::to_string(r.path.size()) + " waypoints, length " +
                  QString::number(r.length, 'g', 6).toStdString());

    // The polyline: every waypoint and points a third and two thirds along each segment are
    // drawn in the path colour (the crosshair may cover the exact pixel: a 3 × 3 neighbourhood).
    const QImage slice = w.slice().image();
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
        for (double t : {0.0, 1 / 3.0, 2 / 3.0}) {
            const double x = r.path[i][0] + t * (r.path[i + 1][0] - r.path[i][0]);
            const double y = r.path[i][1] + t * (r.path[i + 1][1] - r.path[i][1]);
            EXPECT_TRUE(colourNear(slice, slicePixel(w.slice(), w.scene(), x, y),
                                   CSpaceSliceView::pathColour()))
                << "segment " << i << " at " << t;
        }
    // Nowhere near the path (the room's south-east outside corner) there is none.
    EXPECT_FALSE(colourNear(slice, slicePixel(w.slice(), w.scene(), 6, -6),
                            CSpaceSliceView::pathColour(), 20));

    // Ghosts: kGhosts poses; the last at the goal, alone there, the body's colour blended over
    // the workspace at the ghosts' opacity.
    WorkspaceView& view = *w.window.workspaceView();
    EXPECT_EQ(view.ghostCount(), static_cast<std::size_t>(PlanPanel::kGhosts));
    const QImage workspace = view.image();
    const double scale = 1.04 * std::max(10.0, 10.0 * workspace.height() / workspace.width());
    const double k = workspace.height() / (2 * scale);
    const QPoint goal(static_cast<int>(workspace.width() / 2 + k * 0),
                      static_cast<int>(workspace.height() / 2 - k * 6));
    const QColor body = WorkspacePicture::bodyColour(0),
                 floor = WorkspacePicture::workspaceColour();
    const double a = WorkspacePicture::kGhostOpacity;
    const QColor seen = workspace.pixelColor(goal);
    EXPECT_NEAR(seen.redF(), a * body.redF() + (1 - a) * floor.redF(), 0.04);
    EXPECT_NEAR(seen.greenF(), a * body.greenF() + (1 - a) * floor.greenF(), 0.04);
    EXPECT_NEAR(seen.blueF(), a * body.blueF() + (1 - a) * floor.blueF(), 0.04);

    saveToLookAt(w.window, "plan_path.png");

    // The slider and Play move the bodies along the path; FCL finds each place free.
    const mm::InterferenceChecker truth(w.scene());
    EXPECT_EQ(w.window.model()->configuration().values, r.path.front());
    for (int tick : {100, 250, 500, 750, 900}) {
        panel.pathSlider()->setValue(tick);
        const mm::Configuration& q = w.window.model()->configuration();
        EXPECT_EQ(q.values, panel.pointAlongPath(tick / double(PlanPanel::kSliderTicks)).values);
        EXPECT_EQ(truth.classify(q), mm::Classification::Safe) << tick;
    }
    panel.pathSlider()->setValue(0);
    QTest::mouseClick(panel.playButton(), Qt::LeftButton);
    EXPECT_TRUE(panel.playing());
    EXPECT_EQ(panel.playButton()->text(), "Pause");
    QTest::qWait(PlanPanel::kPlayMilliseconds / 4);
    const double part = panel.pathSlider()->value() / double(PlanPanel::kSliderTicks);
    EXPECT_GT(part, 0.05);
    EXPECT_LT(part, 0.95);
    EXPECT_EQ(truth.classify(w.window.model()->configuration()), mm::Classification::Safe);
    QTRY_VERIFY_WITH_TIMEOUT(!panel.playing(), 3 * PlanPanel::kPlayMilliseconds);
    EXPECT_EQ(panel.pathSlider()->value(), PlanPanel::kSliderTicks);
    const mm::Configuration& end = w.window.model()->configuration();
    EXPECT_NEAR(end[0], 0, 1e-9);
    EXPECT_NEAR(end[1], 6, 1e-9);

    // A new map clears the path: it was planned on the old one.
    w.window.setMap(nullptr, "none");
    EXPECT_FALSE(panel.result());
    EXPECT_EQ(view.ghostCount(), 0u);
    EXPECT_EQ(count(w.slice().image(), CSpaceSliceView::pathColour()), 0);
    EXPECT_FALSE(panel.planButton()->isEnabled());
}

TEST(PlanPanel, APathRoundThroughPiLeavesTheSliceAtOneEdgeAndComesBackAtTheOther) {
    PlanWindow w("bar_through_seam.json");
    ASSERT_EQ(w.slice().uDof(), 0u); // bar.y across, bar.theta up
    ASSERT_EQ(w.slice().vDof(), 1u);
    ASSERT_EQ(w.plan(), "found"); // initial θ = 1.5 to the scene's goal θ = −1.5
    const QImage slice = w.slice().image();
    const int h = slice.height();
    const QColor path = CSpaceSliceView::pathColour();
    EXPECT_GT(count(slice, path, 0, 3), 0);     // up to θ = π at the top edge
    EXPECT_GT(count(slice, path, h - 3, h), 0); // and on from −π at the bottom
    // Not across the middle, where the block is: rows of θ in (−1.4, 1.4) hold no path.
    const int top = slicePixel(w.slice(), w.scene(), 0, 1.4).y();
    const int bottom = slicePixel(w.slice(), w.scene(), 0, -1.4).y();
    EXPECT_EQ(count(slice, path, top, bottom), 0);
    // The slider carries the bar the short way round: through π, never through 0.
    const mm::InterferenceChecker truth(w.scene());
    double closest = kPi;
    for (int tick = 0; tick <= PlanPanel::kSliderTicks; tick += 20) {
        w.panel().pathSlider()->setValue(tick);
        const mm::Configuration& q = w.window.model()->configuration();
        closest = std::min(closest, std::abs(q[1]));
        EXPECT_EQ(truth.classify(q), mm::Classification::Safe) << tick;
    }
    EXPECT_GT(closest, 1.4);
}

TEST(PlanPanel, NoPathShowsWhyAndTheWallOfTheProof) {
    PlanWindow w("room_narrow_doors.json"); // doors narrower than the disc
    ASSERT_EQ(w.plan(), "no path");
    const QString outcome = w.panel().outcomeLabel()->text();
    EXPECT_TRUE(outcome.startsWith("no path: ")) << outcome.toStdString();
    EXPECT_TRUE(outcome.contains("walled in by prohibited cells")) << outcome.toStdString();
    QLabel* label = w.panel().outcomeLabel(); // the whole sentence shows, wrapped
    EXPECT_GE(label->height(), label->heightForWidth(label->width()));
    EXPECT_GT(label->heightForWidth(label->width()), 2 * label->fontMetrics().height());
    EXPECT_FALSE(w.panel().exportButton()->isEnabled());
    EXPECT_FALSE(w.panel().playButton()->isEnabled());
    // The wall's cells are prohibited through and through: FCL at their centres and corners.
    const mm::PlanResult& r = *w.panel().result();
    ASSERT_FALSE(r.wall.empty());
    const mm::InterferenceChecker truth(w.scene());
    for (const mm::CellBox& box : r.wall)
        for (int corner = 0; corner < 5; ++corner) {
            // Corners pulled 1 % in (a corner may touch the free space).
            mm::Configuration q{{0, 0}};
            for (int k = 0; k < 2; ++k) {
                const double f = corner == 4 ? 0.5 : ((corner >> k) & 1 ? 0.99 : 0.01);
                q[k] = box.lo[k] + f * (box.hi[k] - box.lo[k]);
            }
            EXPECT_EQ(truth.classify(q), mm::Classification::Prohibited)
                << mm::formatConfiguration(w.scene(), q);
        }
    // Over the slice the wall lines the start's component: walking out of the room across each
    // wall (grown by the disc's radius 0.5, its inner face at ±2.5), the first pixel that is
    // neither safe nor contact is the wall's colour, not the prohibited colour beneath. The
    // room's middle, the goal outside and a far corner are not the wall's colour.
    saveToLookAt(w.window, "plan_no_path.png");
    const QImage slice = w.slice().image();
    const QColor wall = CSpaceSliceView::wallColour();
    const QColor safe = CSpaceSliceView::colour(mm::Classification::Safe);
    const QColor contact = CSpaceSliceView::colour(mm::Classification::Contact);
    struct Walk {
        double x0, y0, x1, y1;
    };
    for (const Walk& walk :
         {Walk{1, 2, 4, 2}, Walk{-1, -1, -4, -1}, Walk{1, 1, 1, 4}, Walk{1, -1, 1, -4}}) {
        const QPoint a = slicePixel(w.slice(), w.scene(), walk.x0, walk.y0);
        const QPoint b = slicePixel(w.slice(), w.scene(), walk.x1, walk.y1);
        const int steps = std::max(std::abs(b.x() - a.x()), std::abs(b.y() - a.y()));
        QColor first;
        for (int i = 0; i <= steps && !first.isValid(); ++i) {
            const QPoint p = a + (b - a) * i / steps;
            const QColor c = slice.pixelColor(p);
            if (c != safe && c != contact) first = c;
        }
        EXPECT_EQ(first, wall) << "walking from " << walk.x0 << "," << walk.y0;
    }
    for (auto [x, y] : {std::pair{1.0, 1.0}, {6.0, 1.0}, {-7.0, 7.0}, {1.0, -1.5}})
        EXPECT_NE(slice.pixelColor(slicePixel(w.slice(), w.scene(), x, y)), wall) << x << "," << y;
    // A new plan clears it.
    w.panel().setGoal(mm::Configuration{{1, 1}});
    ASSERT_EQ(w.plan(), "found");
    EXPECT_EQ(count(w.slice().image(), wall), 0);
}

TEST(PlanPanel, CancelLeavesNoPathAndPlanCanRunAgain) {
    PlanWindow w("room_wide_doors.json");
    PlanPanel& panel = w.panel();
    QSignalSpy ended(&panel, &PlanPanel::planEnded);
    ASSERT_TRUE(panel.plan());
    EXPECT_TRUE(panel.busyBar()->isVisible());
    EXPECT_TRUE(panel.cancelButton()->isEnabled());
    EXPECT_FALSE(panel.planButton()->isEnabled());
    EXPECT_FALSE(panel.plan()); // one at a time
    QTest::mouseClick(panel.cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(ended.wait(20000));
    EXPECT_EQ(ended.front().front().toString(), "cancelled");
    EXPECT_EQ(panel.outcomeLabel()->text(), "planning cancelled");
    EXPECT_FALSE(panel.result());
    EXPECT_FALSE(panel.busyBar()->isVisible());
    EXPECT_TRUE(panel.planButton()->isEnabled());
    EXPECT_EQ(w.window.workspaceView()->ghostCount(), 0u);
    EXPECT_EQ(count(w.slice().image(), CSpaceSliceView::pathColour()), 0);
    EXPECT_EQ(w.plan(), "found");
}

TEST(PlanPanel, ExportWritesThePathAsCspacePlanDoes) {
    PlanWindow w("room_wide_doors.json");
    ASSERT_EQ(w.plan(), "found"); // to the scene's goal, x = 6
    const mm::PlanResult& r = *w.panel().result();
    QTemporaryDir dir;
    const QString file = dir.filePath("path.csv");
    ASSERT_TRUE(w.panel().tryExportPath(file));
    std::ifstream in(file.toStdString());
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "puck.x,puck.y");
    std::vector<std::vector<double>> read;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::vector<double> q;
        for (std::string cell; std::getline(row, cell, ',');)
            q.push_back(std::stod(cell));
        read.push_back(q);
    }
    EXPECT_EQ(read, r.path); // 17 digits: exactly the path
    EXPECT_EQ(read.front(), (std::vector<double>{0, 0}));
    EXPECT_EQ(read.back(), (std::vector<double>{6, 0}));
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files), QStringList{"path.csv"}); // no staging
    // A folder that does not exist: an error naming the file, nothing written.
    const QString bad = dir.filePath("missing/path.csv");
    EXPECT_FALSE(w.panel().tryExportPath(bad));
    EXPECT_TRUE(w.window.lastError().startsWith("Cannot export the path: "));
    EXPECT_TRUE(w.window.lastError().contains("missing")) << w.window.lastError().toStdString();
    EXPECT_FALSE(QFileInfo::exists(bad));
}

TEST(PlanPanel, AStartInsideAnObstacleIsExplainedAndAPreciseMapPlans) {
    PlanWindow w("room_wide_doors.json");
    w.panel().setStart(mm::Configuration{{3.5, 2}}); // inside the east wall
    const QString outcome = w.plan();
    EXPECT_EQ(outcome, "start is prohibited by the map") << outcome.toStdString();
    EXPECT_TRUE(w.panel().outcomeLabel()->text().startsWith("cannot plan: "));
    EXPECT_FALSE(w.panel().result());

    // A precise map plans too (its own interval division): round the thin wall, whose C-space
    // obstacle spans y in [-3.5, 3.5].
    MainWindow window(false);
    window.setScene(mm::parseScene(orienteer::test::kThinWall, "thin_wall"));
    window.setMap(
        std::make_shared<const mm::PreciseMap>(mm::PreciseMap::build(window.model()->scene())),
        "test");
    PlanPanel& panel = *window.planPanel();
    panel.setGoal(mm::Configuration{{4, 0}});
    QSignalSpy ended(&panel, &PlanPanel::planEnded);
    ASSERT_TRUE(panel.plan());
    ASSERT_TRUE(ended.wait(20000));
    EXPECT_TRUE(panel.outcomeLabel()->text().startsWith("path: "))
        << panel.outcomeLabel()->text().toStdString();
    ASSERT_TRUE(panel.result());
    const auto& path = panel.result()->path;
    EXPECT_TRUE(std::any_of(path.begin(), path.end(),
                            [](const std::vector<double>& q) { return std::abs(q[1]) >= 3.5; }));
}

} // namespace
