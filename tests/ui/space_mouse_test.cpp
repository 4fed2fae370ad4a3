// SpaceMouse (thesis §4) without a device: the default axis → DOF mapping of
// space_mouse_mapping.hpp on resources scenes, the rates, dead zone, sensitivity, signs and
// range clamping of a step, and the window driven by motion events (act solid respected).
// The device itself (spacenavd) is absent here: the feature must then be simply off.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/space_mouse.hpp"
#include "orienteer/ui/space_mouse_mapping.hpp"

#include "ui/thin_wall_scene.hpp"

#include <QAction>
#include <QLabel>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

mm::Scene resource(const std::string& name) {
    return mm::loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + name + ".json");
}

std::array<int, kSpaceMouseAxes> dofsOf(const SpaceMouseMapping& m) {
    std::array<int, kSpaceMouseAxes> d{};
    for (std::size_t a = 0; a < kSpaceMouseAxes; ++a)
        d[a] = m.axes[a].dof;
    return d;
}

using Axes = std::array<int, kSpaceMouseAxes>;

TEST(SpaceMouseMapping, A2dNomadIsDrivenFromAbove) {
    // rectangles: slider.x, slider.y, slider.theta (about z).
    const SpaceMouseMapping m = defaultSpaceMouseMapping(resource("rectangles"));
    // x → x, y → z (push away), theta → ry (spin the cap); the rest unused.
    EXPECT_EQ(dofsOf(m), (Axes{0, -1, 1, -1, 2, -1}));
    EXPECT_EQ(m.sensitivity, 1);
    for (const SpaceMouseAxis& a : m.axes)
        EXPECT_EQ(a.sign, 1);
}

TEST(SpaceMouseMapping, A3dNomadGetsTranslationsThenRotations) {
    // cuboids: x y z, then z-y-z Euler angles phi (z), theta (y), psi (z).
    const SpaceMouseMapping m = defaultSpaceMouseMapping(resource("cuboids"));
    // phi takes rz, theta ry; psi (z again) the free rotation axis rx.
    EXPECT_EQ(dofsOf(m), (Axes{0, 1, 2, 5, 4, 3}));
}

TEST(SpaceMouseMapping, TheSelectedNomadsDofsAndNoOthers) {
    const mm::Scene scene = resource("six_nomads_2d");
    ASSERT_EQ(scene.dimension(), 18u);
    // Nomad 2 (n3) owns DOFs 6, 7, 8.
    EXPECT_EQ(dofsOf(defaultSpaceMouseMapping(scene, 2)), (Axes{6, -1, 7, -1, 8, -1}));
    EXPECT_EQ(dofsOf(defaultSpaceMouseMapping(scene, 0)), (Axes{0, -1, 1, -1, 2, -1}));
}

TEST(SpaceMouseMapping, AnArmWithoutNomadsGetsItsJointsInOrder) {
    const mm::Scene arm = resource("two_link_arm");
    EXPECT_EQ(dofsOf(defaultSpaceMouseMapping(arm)), (Axes{0, 1, -1, -1, -1, -1}));
    const mm::Scene six = resource("six_link_arm");
    EXPECT_EQ(dofsOf(defaultSpaceMouseMapping(six)), (Axes{0, 1, 2, 3, 4, 5}));
}

TEST(SpaceMouseStep, RatesScaleWithDeflectionSensitivityAndTime) {
    const mm::Scene scene = resource("rectangles"); // size 20: 5 units a second
    ASSERT_DOUBLE_EQ(scene.size(), 20);
    SpaceMouseMapping m = defaultSpaceMouseMapping(scene);
    const mm::Configuration q = mm::initialConfiguration(scene); // (-5, 0, 0)
    // Full deflection right for half a second: x += 2.5.
    mm::Configuration to = spaceMouseStep(scene, m, q, {350, 0, 0, 0, 0, 0}, 0.5);
    EXPECT_NEAR(to[0], -2.5, 1e-12);
    EXPECT_EQ(to[1], 0);
    EXPECT_EQ(to[2], 0);
    // Half deflection away and a full spin, sensitivity 2, 0.1 s: y += 2 * 5 * 0.5 * 0.1,
    // theta += 2 * 90° * 0.1.
    m.sensitivity = 2;
    to = spaceMouseStep(scene, m, q, {0, 0, 175, 0, 350, 0}, 0.1);
    EXPECT_NEAR(to[1], 0.5, 1e-12);
    EXPECT_NEAR(to[2], std::numbers::pi / 10, 1e-12);
    // Unmapped axes (device y, rx, rz) move nothing.
    EXPECT_EQ(spaceMouseStep(scene, m, q, {0, 350, 0, 350, 0, -350}, 1), q);
}

TEST(SpaceMouseStep, SmallDeflectionsAreNoneReversedAxesGoBackAndRangesHold) {
    const mm::Scene scene = resource("rectangles");
    SpaceMouseMapping m = defaultSpaceMouseMapping(scene);
    const mm::Configuration q = mm::initialConfiguration(scene);
    // Under 5 % of full scale: a resting hand on the cap does not drift.
    EXPECT_EQ(spaceMouseStep(scene, m, q, {17, 0, -17, 0, 17, 0}, 1), q);
    m.axes[0].sign = -1;
    EXPECT_NEAR(spaceMouseStep(scene, m, q, {350, 0, 0, 0, 0, 0}, 0.2)[0], -6, 1e-12);
    // Far beyond the range: clamped to its end (x in [-9, 9]).
    EXPECT_EQ(spaceMouseStep(scene, m, q, {350, 0, 0, 0, 0, 0}, 100)[0], -9);
    // An axis naming no DOF of the scene is ignored.
    m.axes[1].dof = 99;
    EXPECT_NO_THROW(spaceMouseStep(scene, m, q, {0, 350, 0, 0, 0, 0}, 1));
}

TEST(SpaceMouseDevice, WithoutSpacenavdTheFeatureIsSimplyOff) {
    // The test machine runs no spacenavd: open() fails quietly.
    SpaceMouse mouse;
    EXPECT_FALSE(mouse.open());
    EXPECT_FALSE(mouse.isOpen());
    EXPECT_TRUE(mouse.statusNote().startsWith("SpaceMouse: off"))
        << mouse.statusNote().toStdString();

    MainWindow window(false);
    window.enableSpaceMouse();
    EXPECT_TRUE(window.lastError().isEmpty());
    EXPECT_TRUE(window.spaceMouseLabel()->text().startsWith("SpaceMouse: off"));
}

TEST(SpaceMouseWindow, MotionEventsMoveTheSelectedDofsAndActSolidHolds) {
    const mm::Scene scene = mm::parseScene(orienteer::test::kThinWall, "thin_wall");
    MainWindow window(false);
    window.setScene(scene); // size 20: 5 units a second at full deflection
    EXPECT_EQ(dofsOf(window.spaceMouseMapping()), (Axes{0, -1, 1, -1, -1, -1}));
    // Away from the user for 0.2 s: y += 1.
    window.applySpaceMouse({0, 0, 350, 0, 0, 0}, 0.2);
    EXPECT_NEAR(window.model()->configuration()[1], 1, 1e-12);
    EXPECT_NEAR(window.model()->configuration()[0], -4, 1e-12);
    // With act solid on a precise map, pushing right for long stops at the wall's face.
    window.setMap(std::make_shared<const mm::PreciseMap>(mm::PreciseMap::build(scene)), "test");
    window.actSolidAction()->setChecked(true);
    for (int i = 0; i < 10; ++i)
        window.applySpaceMouse({350, 0, 0, 0, 0, 0}, 0.1); // 0.5 a step
    EXPECT_NEAR(window.model()->configuration()[0], orienteer::test::kWallLeft, 1e-7);
    // A chosen mapping: device rz drives x, reversed.
    SpaceMouseMapping m;
    m.axes[5] = {0, -1};
    window.setSpaceMouseMapping(m);
    window.applySpaceMouse({0, 0, 0, 0, 0, 350}, 0.2); // x -= 1: away from the wall
    EXPECT_NEAR(window.model()->configuration()[0], orienteer::test::kWallLeft - 1, 1e-7);
}

TEST(SpaceMouseWindow, ButtonZeroTogglesActSolidAndButtonOneResets) {
    const mm::Scene scene = mm::parseScene(orienteer::test::kThinWall, "thin_wall");
    MainWindow window(false);
    window.setScene(scene);
    // Without a map act solid is unavailable: button 0 leaves it off.
    window.applySpaceMouseButton(0, true);
    EXPECT_FALSE(window.model()->actSolid());
    window.setMap(std::make_shared<const mm::PreciseMap>(mm::PreciseMap::build(scene)), "test");
    window.applySpaceMouseButton(0, true);
    EXPECT_TRUE(window.model()->actSolid());
    EXPECT_TRUE(window.actSolidAction()->isChecked());
    window.applySpaceMouseButton(0, false); // the release does nothing
    EXPECT_TRUE(window.model()->actSolid());
    // Act solid holds: pushing right stops at the wall's face.
    for (int i = 0; i < 10; ++i)
        window.applySpaceMouse({350, 0, 0, 0, 0, 0}, 0.1);
    EXPECT_NEAR(window.model()->configuration()[0], orienteer::test::kWallLeft, 1e-7);
    // Button 1: back to the scene's initial configuration (x = -4, y = 0), panel included.
    window.applySpaceMouseButton(1, true);
    EXPECT_EQ(window.model()->configuration(), mm::initialConfiguration(scene));
    EXPECT_EQ(window.dofPanel()->configuration(), mm::initialConfiguration(scene));
    EXPECT_EQ(window.model()->configuration()[0], -4);
    // Button 0 again: act solid off, and the push goes through the wall.
    window.applySpaceMouseButton(0, true);
    EXPECT_FALSE(window.model()->actSolid());
    for (int i = 0; i < 10; ++i)
        window.applySpaceMouse({350, 0, 0, 0, 0, 0}, 0.1); // 0.5 a step: x = -4 + 5 = 1
    EXPECT_NEAR(window.model()->configuration()[0], 1, 1e-9);
    // Other buttons do nothing.
    window.applySpaceMouseButton(7, true);
    EXPECT_NEAR(window.model()->configuration()[0], 1, 1e-9);
    EXPECT_FALSE(window.model()->actSolid());
}

} // namespace
