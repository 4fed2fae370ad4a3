// Act solid in the window (thesis ch. 4, §9.6.1) with a real precise map of a thin wall: the
// user's slider, spin box and key nudges stop at the wall instead of jumping it, slide along
// it and go round it; the panel and the indicator show where the bodies really are. Ground
// truth: the hand-worked C-space obstacle of thin_wall_scene.hpp.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/classification_indicator.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/main_window.hpp"

#include "ui/thin_wall_scene.hpp"

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QTest>

#include <gtest/gtest.h>

#include <memory>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;
using orienteer::test::kWallLeft;
using orienteer::test::kWallRight;

struct SolidWindow {
    MainWindow window{false};
    SolidWindow() {
        const mm::Scene scene = mm::parseScene(orienteer::test::kThinWall, "thin_wall");
        window.setScene(scene);
        window.setMap(std::make_shared<const mm::PreciseMap>(mm::PreciseMap::build(scene)),
                      "built in the test");
        window.actSolidAction()->setChecked(true);
        window.resize(1000, 700);
        window.show();
        QApplication::processEvents();
    }
    double x() const { return window.model()->configuration()[0]; }
    double y() const { return window.model()->configuration()[1]; }
    void keys(Qt::Key key, int times) {
        for (int i = 0; i < times; ++i)
            QTest::keyClick(window.dofPanel(), key);
    }
};

TEST(MainWindowActSolid, TheSpinBoxStopsAtTheWallAndShowsWhereTheBodiesAre) {
    SolidWindow w;
    ASSERT_TRUE(w.window.model()->actSolid());
    QDoubleSpinBox* spin = w.window.dofPanel()->spinBox(0);
    spin->setValue(4); // beyond the wall; both ends free
    QApplication::processEvents();
    EXPECT_NEAR(w.x(), kWallLeft, 1e-7);
    EXPECT_NEAR(spin->value(), kWallLeft, 1e-4);
    EXPECT_EQ(w.window.indicator()->text(), "contact");
    EXPECT_TRUE(w.window.statusLabel()->text().contains("stopped at the first contact"))
        << w.window.statusLabel()->text().toStdString();
    // Further in: refused, and the panel does not pretend otherwise.
    spin->setValue(0.3);
    QApplication::processEvents();
    EXPECT_NEAR(w.x(), kWallLeft, 1e-7);
    EXPECT_NEAR(spin->value(), kWallLeft, 1e-4);
    EXPECT_TRUE(w.window.statusLabel()->text().contains("refused"));
    // Act solid off: straight through to the far side.
    w.window.actSolidAction()->setChecked(false);
    spin->setValue(4);
    QApplication::processEvents();
    EXPECT_DOUBLE_EQ(w.x(), 4);
    EXPECT_EQ(w.window.indicator()->text(), "safe");
}

TEST(MainWindowActSolid, KeyNudgesStopAtTheWallThenSlideAlongItAndGoRoundIt) {
    SolidWindow w;
    DofPanel* panel = w.window.dofPanel();
    panel->setMode(DofPanel::Mode::RelativeStep);
    panel->setSteps(0.3, 5);
    panel->setFocus();
    // x from -4 in steps of 0.3: the 12th step would cross x = -0.5; it stops there.
    w.keys(Qt::Key_Right, 20);
    EXPECT_NEAR(w.x(), kWallLeft, 1e-7);
    EXPECT_DOUBLE_EQ(w.y(), 0);
    EXPECT_EQ(w.window.indicator()->text(), "contact");
    // Along the wall (y): nudges are carried out whole while touching, and past its end.
    QTest::keyClick(panel, Qt::Key_Down);
    w.keys(Qt::Key_Right, 5);
    EXPECT_NEAR(w.y(), 1.5, 1e-12);
    EXPECT_EQ(w.window.indicator()->text(), "contact");
    QTest::keyClick(panel, Qt::Key_PageUp); // ten steps: y = 4.5, above the wall
    EXPECT_NEAR(w.y(), 4.5, 1e-12);
    EXPECT_EQ(w.window.indicator()->text(), "safe");
    // Over the top in x, then down the far side and back at the wall from the right.
    QTest::keyClick(panel, Qt::Key_Up);
    w.keys(Qt::Key_Right, 5);
    EXPECT_NEAR(w.x(), kWallLeft + 1.5, 1e-6);
    QTest::keyClick(panel, Qt::Key_Down);
    w.keys(Qt::Key_PageDown, 2); // y 4.5 → -1.5, clear of the wall on its right
    EXPECT_NEAR(w.y(), -1.5, 1e-12);
    QTest::keyClick(panel, Qt::Key_Up);
    w.keys(Qt::Key_Left, 5);
    EXPECT_NEAR(w.x(), kWallRight, 1e-7);
    EXPECT_EQ(w.window.indicator()->text(), "contact");
    // And away from it again.
    w.keys(Qt::Key_Right, 1);
    EXPECT_NEAR(w.x(), kWallRight + 0.3, 1e-7);
    EXPECT_EQ(w.window.indicator()->text(), "safe");
}

} // namespace
