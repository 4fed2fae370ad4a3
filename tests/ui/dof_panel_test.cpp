// The DOF controller panel (thesis ch. 4) as the user sees it: a group per nomad and
// manipulator, per DOF a slider and a spin box over its range in its units (degrees for
// rotations), absolute and relative-step modes with step buttons and step sizes, keyboard
// nudging in either mode, and reset to the initial configuration — in the window also with act
// solid on and a wall in the way.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/main_window.hpp"

#include "ui/thin_wall_scene.hpp"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QPushButton>
#include <QSlider>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

mm::Scene resource(const std::string& name) {
    return mm::loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + name + ".json");
}

constexpr double kDegree = std::numbers::pi / 180;

/// The configurations the panel requested (moveRequested), in order.
struct Requests {
    explicit Requests(DofPanel& panel) {
        QObject::connect(&panel, &DofPanel::moveRequested,
                         [this](const mm::Configuration& q) { all.push_back(q); });
    }
    std::vector<mm::Configuration> all;
};

mm::Configuration lastRequest(const Requests& r) {
    EXPECT_FALSE(r.all.empty());
    return r.all.empty() ? mm::Configuration{} : r.all.back();
}

QPushButton* button(DofPanel& panel, std::size_t dof, const QString& text) {
    // The row's − / + buttons share the slider's group; find them by position in the row.
    QWidget* group = panel.slider(dof)->parentWidget();
    QPushButton* found = nullptr;
    const int y = panel.slider(dof)->geometry().center().y();
    for (QPushButton* b : group->findChildren<QPushButton*>())
        if (b->text() == text && std::abs(b->geometry().center().y() - y) < 4) found = b;
    return found;
}

TEST(DofPanel, EveryDofHasASliderAndASpinBoxOverItsRangeInItsUnits) {
    const mm::Scene scene = resource("six_nomads_2d");
    DofPanel panel(scene);
    QStringList groups;
    for (QGroupBox* g : panel.findChildren<QGroupBox*>())
        groups << g->title();
    EXPECT_EQ(groups.size(), 6);
    EXPECT_TRUE(groups.contains("nomad n1"));
    EXPECT_TRUE(groups.contains("nomad n6"));
    for (std::size_t i = 0; i < scene.dimension(); ++i) {
        const mm::Dof& d = scene.dofs[i];
        SCOPED_TRACE(d.fullName);
        QDoubleSpinBox* spin = panel.spinBox(i);
        if (d.type == mm::DofType::Rotate) {
            EXPECT_NEAR(spin->minimum(), d.lo / kDegree, 1e-2);
            EXPECT_NEAR(spin->maximum(), d.hi / kDegree, 1e-2);
            EXPECT_EQ(spin->suffix(), " °");
            EXPECT_TRUE(spin->toolTip().contains("degrees"));
        } else {
            EXPECT_DOUBLE_EQ(spin->minimum(), d.lo);
            EXPECT_DOUBLE_EQ(spin->maximum(), d.hi);
            EXPECT_TRUE(spin->toolTip().contains("scene units"));
        }
        EXPECT_EQ(panel.slider(i)->minimum(), 0);
        EXPECT_EQ(panel.slider(i)->maximum(), DofPanel::kSliderTicks);
        EXPECT_TRUE(panel.slider(i)->toolTip().contains(QString::fromStdString(d.fullName)));
    }
    // Manipulator joints get their own group.
    DofPanel arm(resource("two_link_arm"));
    ASSERT_EQ(arm.findChildren<QGroupBox*>().size(), 1);
    EXPECT_TRUE(arm.findChildren<QGroupBox*>().front()->title().startsWith("manipulator "));
}

TEST(DofPanel, TheModeBoxSwitchesBetweenSlidersAndStepButtons) {
    DofPanel panel(resource("rectangles"));
    panel.show();
    auto* mode = panel.findChild<QComboBox*>("mode");
    ASSERT_NE(mode, nullptr);
    EXPECT_EQ(panel.mode(), DofPanel::Mode::Absolute);
    QPushButton* plus = button(panel, 0, "+");
    ASSERT_NE(plus, nullptr);
    EXPECT_TRUE(panel.slider(0)->isEnabled());
    EXPECT_FALSE(plus->isEnabled());
    mode->setCurrentIndex(1); // as the user picks "relative step"
    EXPECT_EQ(panel.mode(), DofPanel::Mode::RelativeStep);
    EXPECT_FALSE(panel.slider(0)->isEnabled());
    EXPECT_FALSE(panel.spinBox(0)->isEnabled());
    EXPECT_TRUE(plus->isEnabled());
    mode->setCurrentIndex(0);
    EXPECT_EQ(panel.mode(), DofPanel::Mode::Absolute);
    EXPECT_TRUE(panel.slider(0)->isEnabled());
}

TEST(DofPanel, StepButtonsMoveByTheStepSizeInTheDofsUnits) {
    const mm::Scene scene = resource("rectangles");
    DofPanel panel(scene);
    panel.show();
    panel.setMode(DofPanel::Mode::RelativeStep);
    Requests moves(panel);
    // The user types the step sizes.
    auto* translate = panel.findChild<QDoubleSpinBox*>("translateStep");
    auto* rotate = panel.findChild<QDoubleSpinBox*>("rotateStep");
    ASSERT_NE(translate, nullptr);
    ASSERT_NE(rotate, nullptr);
    translate->setValue(0.75);
    rotate->setValue(15);
    QTest::mouseClick(button(panel, 0, "+"), Qt::LeftButton);
    EXPECT_NEAR(lastRequest(moves)[0], -5 + 0.75, 1e-12);
    QTest::mouseClick(button(panel, 2, "−"), Qt::LeftButton);
    EXPECT_NEAR(lastRequest(moves)[2], -15 * kDegree, 1e-12);
    // The panel requests; only setConfiguration (the owner's answer) moves its own state.
    EXPECT_EQ(panel.configuration(), mm::initialConfiguration(scene));
    // At the end of the range a step is clamped to it.
    panel.setConfiguration(mm::Configuration{{8.9, 0, 0}});
    QTest::mouseClick(button(panel, 0, "+"), Qt::LeftButton);
    EXPECT_DOUBLE_EQ(lastRequest(moves)[0], 9);
    // The spin boxes' own arrows step by the same sizes.
    EXPECT_DOUBLE_EQ(panel.spinBox(0)->singleStep(), 0.75);
    EXPECT_DOUBLE_EQ(panel.spinBox(2)->singleStep(), 15);
}

TEST(DofPanel, KeysNudgeInAbsoluteModeTooAndStayOnTheRows) {
    const mm::Scene scene = resource("rectangles");
    DofPanel panel(scene);
    panel.setSteps(0.5, 10);
    panel.show();
    panel.setFocus();
    Requests moves(panel);
    ASSERT_EQ(panel.mode(), DofPanel::Mode::Absolute);
    QTest::keyClick(&panel, Qt::Key_Up); // already on the first row
    EXPECT_EQ(panel.currentDof(), 0u);
    QTest::keyClick(&panel, Qt::Key_PageUp);
    EXPECT_NEAR(lastRequest(moves)[0], -5 + 10 * 0.5, 1e-12);
    for (int i = 0; i < 5; ++i)
        QTest::keyClick(&panel, Qt::Key_Down);
    EXPECT_EQ(panel.currentDof(), 2u); // the last row
    QTest::keyClick(&panel, Qt::Key_Right);
    EXPECT_NEAR(lastRequest(moves)[2], 10 * kDegree, 1e-12);
}

TEST(DofPanel, ResetGoesBackToTheInitialConfigurationEvenBehindAWallWithActSolid) {
    const mm::Scene scene = mm::parseScene(orienteer::test::kThinWall, "thin_wall");
    MainWindow window(false);
    window.setScene(scene);
    window.show();
    window.model()->requestMove(mm::Configuration{{3, 1}}); // act solid off: past the wall
    window.setMap(std::make_shared<const mm::PreciseMap>(mm::PreciseMap::build(scene)), "test");
    window.actSolidAction()->setChecked(true);
    auto* reset = window.dofPanel()->findChild<QPushButton*>("reset");
    ASSERT_NE(reset, nullptr);
    QTest::mouseClick(reset, Qt::LeftButton);
    EXPECT_EQ(window.model()->configuration(), mm::initialConfiguration(scene));
    EXPECT_EQ(window.dofPanel()->configuration(), mm::initialConfiguration(scene));
    EXPECT_DOUBLE_EQ(window.dofPanel()->spinBox(0)->value(), -4);
    EXPECT_TRUE(window.model()->actSolid()); // still on
}

} // namespace
