// The Orienteer window driven as a user would (QTest, offscreen): sliders move the bodies in the
// picture and the indicator follows; act solid needs a map; map builds run on a worker thread
// and can be cancelled; bad files leave the window as it was. Pixel positions are worked out
// from the scene and WorkspacePicture::frame's documented framing (a parallel camera on the
// workspace box centre, half-height 1.04 max(h/2, w/2/aspect)), independently of VTK.
#include "orienteer/mapmakers/scene/pose.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/classification_indicator.hpp"
#include "orienteer/ui/collision_highlight.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/workspace_picture.hpp"
#include "orienteer/ui/workspace_view.hpp"

#include "ui/test_scenes.hpp"

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QProgressBar>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

const QString kRectangles = QString(ORIENTEER_SOURCE_DIR) + "/resources/scenes/rectangles.json";

/// Pixel of world (x, y) in a 2-D scene's workspace view of `size`.
QPoint project(const mm::Scene& scene, QSize size, double x, double y) {
    const double aspect = double(size.width()) / size.height();
    const Eigen::Vector3d extent = scene.boxHi - scene.boxLo;
    const double s = 1.04 * std::max(extent.y() / 2, extent.x() / 2 / aspect);
    const double k = size.height() / (2 * s);
    const Eigen::Vector3d c = (scene.boxLo + scene.boxHi) / 2;
    return QPoint(int(std::floor(size.width() / 2.0 + k * (x - c.x()))),
                  int(std::floor(size.height() / 2.0 - k * (y - c.y()))));
}

bool near(const QColor& a, const QColor& b, int tol = 6) {
    return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol &&
           std::abs(a.blue() - b.blue()) <= tol;
}

struct Window {
    MainWindow window{false};
    Window() {
        window.openScene(kRectangles);
        window.resize(1100, 700);
        window.show();
        QApplication::processEvents();
    }
    QImage picture() const { return window.workspaceView()->image(); }
    QColor at(double x, double y) const {
        const QImage image = picture();
        const QPoint p = project(window.model()->scene(), image.size(), x, y);
        return orienteer::test::rgbAt(image, p.x(), p.y());
    }
};

TEST(MainWindow, ASliderMovesTheNomadInThePictureAndTheIndicatorFollows) {
    Window w;
    const QColor nomad = WorkspacePicture::bodyColour(0);
    const QColor free = WorkspacePicture::workspaceColour();
    ASSERT_EQ(w.window.model()->configuration(),
              mm::initialConfiguration(w.window.model()->scene()));
    EXPECT_TRUE(near(w.at(-5, 0), nomad));
    EXPECT_TRUE(near(w.at(3, 0.25), WorkspacePicture::obstacleColour()));
    EXPECT_EQ(w.window.indicator()->classification(), mm::Classification::Safe);
    EXPECT_EQ(w.window.indicator()->text(), "safe");

    // slider.x from -5 to 3 (into the block): x = -9 + 18 t / ticks.
    QSlider* slider = w.window.dofPanel()->slider(0);
    const int tick = int(std::lround((3.0 + 9) / 18 * DofPanel::kSliderTicks));
    slider->setFocus();
    slider->setValue(tick);
    QApplication::processEvents();
    const double x = -9 + 18.0 * tick / DofPanel::kSliderTicks; // 3.006: the tick nearest 3
    EXPECT_NEAR(w.window.model()->configuration()[0], x, 1e-12);
    EXPECT_EQ(w.window.indicator()->classification(), mm::Classification::Prohibited);
    EXPECT_EQ(w.window.indicator()->text(), "prohibited");
    EXPECT_NEAR(w.window.dofPanel()->spinBox(0)->value(), x, 1e-4);
    // The nomad left x = -5 (workspace shows again) and covers the block at x = 3.
    EXPECT_TRUE(near(w.at(-5, 0), free));
    EXPECT_TRUE(near(w.at(3, 0.25), nomad));
    // Both bodies of the colliding pair are outlined.
    const auto& lit = w.window.workspaceView()->highlight().highlighted();
    EXPECT_NE(std::find(lit.begin(), lit.end(), "slider"), lit.end());
    EXPECT_NE(std::find(lit.begin(), lit.end(), "block"), lit.end());

    // Touching the block's face x = 2 from the left: contact, amber.
    w.window.dofPanel()->spinBox(0)->setValue(1.0);
    QApplication::processEvents();
    EXPECT_EQ(w.window.indicator()->classification(), mm::Classification::Contact);
    EXPECT_EQ(w.window.indicator()->text(), "contact");
}

TEST(MainWindow, RotationsAreShownInDegreesAndTurnTheBody) {
    Window w;
    // theta = 90°: the 2 x 1 slider at (-5, 0) now spans y in [-1, 1], x in [-5.5, -4.5].
    EXPECT_TRUE(near(w.at(-5, 0.8), WorkspacePicture::workspaceColour()));
    w.window.dofPanel()->spinBox(2)->setValue(90);
    QApplication::processEvents();
    EXPECT_NEAR(w.window.model()->configuration()[2], std::numbers::pi / 2, 1e-9);
    EXPECT_TRUE(near(w.at(-5, 0.8), WorkspacePicture::bodyColour(0)));
    EXPECT_TRUE(near(w.at(-5.8, 0), WorkspacePicture::workspaceColour()));
}

TEST(MainWindow, KeyboardNudgesStepTheCurrentDofAndResetReturnsToTheInitialConfiguration) {
    Window w;
    DofPanel* panel = w.window.dofPanel();
    panel->setMode(DofPanel::Mode::RelativeStep);
    panel->setSteps(0.5, 10);
    panel->setFocus();
    QTest::keyClick(panel, Qt::Key_Right);
    QTest::keyClick(panel, Qt::Key_Right);
    EXPECT_NEAR(w.window.model()->configuration()[0], -4.0, 1e-12);
    QTest::keyClick(panel, Qt::Key_Down); // to slider.y
    QTest::keyClick(panel, Qt::Key_PageDown);
    EXPECT_NEAR(w.window.model()->configuration()[1], -5.0, 1e-12);
    QTest::keyClick(panel, Qt::Key_Down); // to slider.theta: 10° a step
    QTest::keyClick(panel, Qt::Key_Left);
    EXPECT_NEAR(w.window.model()->configuration()[2], -std::numbers::pi / 18, 1e-12);
    EXPECT_FALSE(panel->slider(0)->isEnabled()); // relative mode: the step buttons drive
    w.window.model()->reset();
    EXPECT_EQ(w.window.model()->configuration(),
              mm::initialConfiguration(w.window.model()->scene()));
    EXPECT_NEAR(panel->spinBox(0)->value(), -5, 1e-12);
}

TEST(MainWindow, ActSolidNeedsAMapAndSaysSo) {
    Window w;
    QAction* act = w.window.actSolidAction();
    EXPECT_FALSE(act->isEnabled());
    EXPECT_TRUE(act->toolTip().contains("needs a map"));
    EXPECT_TRUE(w.window.sourceLabel()->text().contains("no map"));
}

TEST(MainWindow, ABadSceneFileIsAnErrorAndTheWindowKeepsItsScene) {
    Window w;
    const std::string before = w.window.model()->scene().name;
    const QString bad = QString(ORIENTEER_SOURCE_DIR) + "/tests/ui/no_such_scene.json";
    EXPECT_THROW(w.window.openScene(bad), mm::SceneError);
    EXPECT_EQ(w.window.model()->scene().name, before);
    w.window.reportError("Cannot open the scene", "x");
    EXPECT_EQ(w.window.lastError(), "Cannot open the scene: x");
    EXPECT_THROW(w.window.openMap(bad), std::exception);
}

TEST(MainWindow, AMapBuildRunsOffTheGuiThreadAndCanBeCancelled) {
    Window w;
    QSignalSpy ended(&w.window, &MainWindow::buildEnded);
    MapBuildRequest deep;
    deep.method = "collDetBSD";
    deep.depth = 12; // far too fine to finish in this test
    deep.threads = 1;
    ASSERT_TRUE(w.window.startBuild(deep));
    EXPECT_TRUE(w.window.buildProgress()->isVisible());
    EXPECT_FALSE(w.window.startBuild(deep)); // one at a time
    // The event loop keeps running while it builds.
    QTest::qWait(50);
    w.window.buildJob()->cancel();
    ASSERT_TRUE(ended.wait(30000));
    EXPECT_EQ(ended.takeFirst().at(0).toString(), "cancelled");
    EXPECT_FALSE(w.window.buildProgress()->isVisible());
    EXPECT_EQ(w.window.model()->map(), nullptr);
}

TEST(MainWindow, ABuiltMapClassifiesAndEnablesActSolid) {
    Window w;
    QSignalSpy ended(&w.window, &MainWindow::buildEnded);
    MapBuildRequest coarse;
    coarse.method = "collDetBox";
    coarse.depth = 3;
    coarse.workspaceDepth = 4;
    coarse.threads = 1;
    ASSERT_TRUE(w.window.startBuild(coarse));
    ASSERT_TRUE(ended.wait(120000));
    ASSERT_EQ(ended.takeFirst().at(0).toString(), "finished");
    ASSERT_NE(w.window.model()->map(), nullptr);
    EXPECT_EQ(w.window.model()->map()->method(), "collDetBox");
    EXPECT_TRUE(w.window.actSolidAction()->isEnabled());
    EXPECT_TRUE(w.window.sourceLabel()->text().contains("collDetBox"));
    w.window.actSolidAction()->setChecked(true);
    EXPECT_TRUE(w.window.model()->actSolid());
}

} // namespace
