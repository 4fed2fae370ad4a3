// Periodic rotate DOFs in the application (docs/scene-format.md "Periodic DOFs"): the DOF panel
// wraps a periodic DOF when it is stepped, typed or dragged past an end; act solid turns the
// short way round, across the seam, and stops at an obstacle there (the ground truth agreeing);
// the C-space slice draws its crosshair with the configuration on the seam.
#include "orienteer/mapmakers/periodic.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"
#include "orienteer/ui/dof_panel.hpp"

#include "ui/test_scenes.hpp"
#include "util/periodic_scene.hpp"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QMouseEvent>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;
using orienteer::test::periodicBarScene;

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180;
constexpr std::size_t kTheta = 1; // bar.x, bar.theta

struct Requests {
    explicit Requests(DofPanel& panel) {
        QObject::connect(&panel, &DofPanel::moveRequested,
                         [this](const mm::Configuration& q) { all.push_back(q); });
    }
    double lastTheta() const {
        EXPECT_FALSE(all.empty());
        return all.empty() ? 0 : all.back()[kTheta];
    }
    std::vector<mm::Configuration> all;
};

mm::Configuration at(double x, double theta) {
    return mm::Configuration{{x, theta}};
}

TEST(PeriodicDofPanel, SteppingPastHiGoesOnFromLo) {
    DofPanel panel(periodicBarScene());
    Requests r(panel);
    panel.setMode(DofPanel::Mode::RelativeStep);
    panel.setSteps(0.01, 2);
    panel.setConfiguration(at(0, kPi - 1 * kDegree));
    panel.nudge(kTheta, 1); // 179° + 2° is −179°
    EXPECT_NEAR(r.lastTheta(), -kPi + 1 * kDegree, 1e-12);
    panel.setConfiguration(at(0, -kPi + 0.5 * kDegree));
    panel.setCurrentDof(kTheta);
    QTest::keyClick(&panel, Qt::Key_Left); // −179.5° − 2° is 178.5°
    EXPECT_NEAR(r.lastTheta(), kPi - 1.5 * kDegree, 1e-12);
    QTest::keyClick(&panel, Qt::Key_PageUp); // −179.5° + 20°
    EXPECT_NEAR(r.lastTheta(), -kPi + 20.5 * kDegree, 1e-12);

    // "periodic": false: the same step stops at the end.
    DofPanel bounded(periodicBarScene(false));
    Requests b(bounded);
    bounded.setMode(DofPanel::Mode::RelativeStep);
    bounded.setSteps(0.01, 2);
    bounded.setConfiguration(at(0, kPi - 1 * kDegree));
    bounded.nudge(kTheta, 1);
    EXPECT_EQ(b.lastTheta(), kPi);
}

TEST(PeriodicDofPanel, TypingOrSpinningBeyondTheRangeWraps) {
    DofPanel panel(periodicBarScene());
    Requests r(panel);
    QDoubleSpinBox* spin = panel.spinBox(kTheta);
    spin->setValue(190); // typed: a value past the end is taken modulo a turn
    EXPECT_NEAR(r.lastTheta(), -170 * kDegree, 1e-9);
    panel.setConfiguration(at(0, kPi - 1 * kDegree));
    spin->setSingleStep(2);
    spin->stepUp(); // 179° + 2°
    EXPECT_NEAR(r.lastTheta(), -kPi + 1 * kDegree, 1e-9);
    // The bounded rotation's box ends at its range.
    DofPanel bounded(periodicBarScene(false));
    EXPECT_NEAR(bounded.spinBox(kTheta)->maximum(), 180, 1e-9);
    Requests b(bounded);
    bounded.spinBox(kTheta)->setValue(190);
    EXPECT_NEAR(b.lastTheta(), kPi, 1e-9);
}

TEST(PeriodicDofPanel, TheSliderStepsAndDragsOnPastItsEnd) {
    DofPanel panel(periodicBarScene());
    panel.resize(700, 300);
    panel.show();
    QApplication::processEvents();
    Requests r(panel);
    QSlider* slider = panel.slider(kTheta);
    const double tick = 2 * kPi / DofPanel::kSliderTicks;
    panel.setConfiguration(at(0, kPi)); // the seam, at the slider's hi end
    ASSERT_EQ(slider->value(), DofPanel::kSliderTicks);
    slider->triggerAction(QAbstractSlider::SliderSingleStepAdd);
    EXPECT_NEAR(r.lastTheta(), -kPi + tick, 1e-12);
    panel.setConfiguration(at(0, -kPi + tick));
    slider->triggerAction(QAbstractSlider::SliderPageStepSub); // one page back: past lo
    EXPECT_NEAR(r.lastTheta(), kPi + tick - slider->pageStep() * tick, 1e-12);

    // Drag the handle from 90 % of the way along on, 30 % of the groove beyond its end.
    panel.setConfiguration(at(0, -kPi + 0.9 * 2 * kPi));
    QStyleOptionSlider opt;
    opt.initFrom(slider);
    opt.orientation = Qt::Horizontal;
    opt.minimum = slider->minimum();
    opt.maximum = slider->maximum();
    opt.sliderPosition = opt.sliderValue = slider->value();
    opt.subControls = QStyle::SC_All;
    const QRect handle =
        slider->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, slider);
    const int groove =
        slider->width() - slider->style()->pixelMetric(QStyle::PM_SliderLength, nullptr, slider);
    ASSERT_GT(groove, 50);
    QPointF p = handle.center();
    auto send = [&](QEvent::Type type, Qt::MouseButton button, Qt::MouseButtons buttons) {
        QMouseEvent e(type, p, slider->mapToGlobal(p), button, buttons, Qt::NoModifier);
        QApplication::sendEvent(slider, &e);
    };
    send(QEvent::MouseButtonPress, Qt::LeftButton, Qt::LeftButton);
    ASSERT_TRUE(slider->isSliderDown());
    r.all.clear();
    const int steps = 30;
    for (int i = 0; i < steps; ++i) {
        p.rx() += 0.3 * groove / steps;
        send(QEvent::MouseMove, Qt::NoButton, Qt::LeftButton);
    }
    send(QEvent::MouseButtonRelease, Qt::LeftButton, Qt::NoButton);
    ASSERT_FALSE(r.all.empty());
    double highest = -kPi;
    for (const auto& q : r.all)
        highest = std::max(highest, q[kTheta]);
    EXPECT_GT(highest, kPi - 0.1) << "the drag passed through the seam";
    // 0.9 + 0.3 of a turn: 0.2 of the way from lo.
    EXPECT_NEAR(r.lastTheta(), -kPi + 0.2 * 2 * kPi, 0.05);
}

/// The bar at x = 0.2 turned to theta, with a precise map and act solid on.
struct ActSolid {
    explicit ActSolid(mm::Scene s) : scene(s), checker(scene), model(std::move(s)) {
        model.setMap(std::make_shared<mm::PreciseMap>(mm::PreciseMap::build(scene)));
    }
    void start(double theta) {
        model.setActSolid(false);
        model.requestMove(at(0.2, theta));
        model.setActSolid(true);
        ASSERT_EQ(model.classification(), mm::Classification::Safe);
    }
    mm::Scene scene;
    mm::InterferenceChecker checker;
    ConfigurationModel model;
};

TEST(PeriodicActSolid, AStepAcrossTheSeamStopsAtTheObstacleThere) {
    ActSolid a(periodicBarScene());
    a.start(3.0);
    const MoveOutcome o = a.model.requestMove(at(0.2, -3.0));
    ASSERT_EQ(o.kind, MoveOutcome::Kind::Stopped);
    const double theta = a.model.configuration()[kTheta];
    EXPECT_GT(theta, 3.0) << "turned the short way, towards pi"; // not through 0
    EXPECT_LT(theta, kPi);
    EXPECT_NEAR(o.t, (theta - 3.0) / (2 * kPi - 6), 1e-9);
    EXPECT_EQ(a.model.classification(), mm::Classification::Contact);
    // The ground truth: the stop is not inside the block, a little further on is.
    EXPECT_NE(a.checker.classify(a.model.configuration()), mm::Classification::Prohibited);
    EXPECT_EQ(a.checker.classify(at(0.2, theta + 1e-4)), mm::Classification::Prohibited);
    EXPECT_EQ(a.checker.classify(at(0.2, theta - 1e-4)), mm::Classification::Safe);

    // Without periodic the same step goes the long way and stops at the block at 0.
    ActSolid b(periodicBarScene(false));
    b.start(3.0);
    ASSERT_EQ(b.model.requestMove(at(0.2, -3.0)).kind, MoveOutcome::Kind::Stopped);
    const double zero = b.model.configuration()[kTheta];
    EXPECT_GT(zero, 0.0);
    EXPECT_LT(zero, 0.2);
    EXPECT_EQ(b.checker.classify(at(0.2, zero - 1e-4)), mm::Classification::Prohibited);
}

TEST(PeriodicActSolid, AClearStepCrossesTheSeamAndATargetATurnAwayIsWrapped) {
    ActSolid a(periodicBarScene(true, false)); // no block at the seam
    a.start(3.0);
    MoveOutcome o = a.model.requestMove(at(0.2, -3.0));
    EXPECT_EQ(o.kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(a.model.configuration()[kTheta], -3.0);
    EXPECT_EQ(a.checker.classify(a.model.configuration()), mm::Classification::Safe);
    // Every point of the short way is clear by the ground truth too.
    for (double t = 0; t <= 1; t += 1.0 / 64)
        EXPECT_EQ(
            a.checker.classify(mm::Configuration{mm::shortWayPoint(
                a.scene.dofs, std::vector<double>{0.2, 3.0}, std::vector<double>{0.2, -3.0}, t)}),
            mm::Classification::Safe)
            << t;
    // A requested value a turn away is wrapped, not clamped to the end.
    o = a.model.requestMove(at(0.2, -3.0 + 2 * kPi + 0.1));
    EXPECT_EQ(o.kind, MoveOutcome::Kind::Moved);
    EXPECT_NEAR(a.model.configuration()[kTheta], -2.9, 1e-12);
    // From −3 to 0.3 the short way (2π − 3.3) is down through the seam and on from π, which
    // never reaches the block at 0; the straight way up through −π/2 would.
    a.start(-3.0);
    o = a.model.requestMove(at(0.2, 0.3));
    EXPECT_EQ(o.kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(a.model.configuration()[kTheta], 0.3);
    EXPECT_EQ(a.checker.classify(at(0.2, -0.05)), mm::Classification::Prohibited);
}

TEST(PeriodicSliceView, TheCrosshairSitsOnTheEdgeWhenTheConfigurationIsOnTheSeam) {
    ConfigurationModel model(periodicBarScene());
    CSpaceSliceView view(&model);
    view.resize(160, 160);
    view.show();
    for (double theta : {kPi, -kPi}) {
        SCOPED_TRACE(theta);
        model.requestMove(at(0.4, theta));
        QApplication::processEvents();
        const QPoint c = view.pixelOf(0.4, theta);
        EXPECT_EQ(c.y(), theta > 0 ? 0 : view.height() - 1);
        // The horizontal line of the crosshair runs along that edge row, dark over the slice.
        int dark = 0;
        for (int col = 0; col < view.width(); col += 8)
            dark += orienteer::test::rgbAt(view.image(), col, c.y()).lightness() < 60;
        EXPECT_GE(dark, view.width() / 8 - 3);
    }
    // The slice is drawn over the range: the seam block shows at both ends, the block at 0 in
    // the middle (the bar at x = 0.4, direct interference test).
    EXPECT_EQ(view.sample(view.samplesU() / 2, 0), mm::Classification::Prohibited);
    EXPECT_EQ(view.sample(view.samplesU() / 2, view.samplesV() - 1),
              mm::Classification::Prohibited);
    EXPECT_EQ(view.sample(view.samplesU() / 2, view.samplesV() / 2),
              mm::Classification::Prohibited);
    EXPECT_EQ(view.sample(view.samplesU() / 2, view.samplesV() / 4), mm::Classification::Safe);
}

} // namespace
