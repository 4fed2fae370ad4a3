// Act solid and membership test (thesis ch. 4, §9.6.1) of ConfigurationModel, against a map
// whose obstacle and trace are worked out analytically here: the C-space slab a ≤ x ≤ b of
// the rectangles scene (a thin wall in slider.x), independent of every mapmaker.
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/ui/configuration_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

namespace mm = orienteer::mapmakers;
using orienteer::ui::ConfigurationModel;
using orienteer::ui::MoveOutcome;

/// Prohibited for a < x < b, contact within tol of x = a or x = b (x is DOF 0). Its contact
/// means a surface unless told otherwise.
class SlabMap : public mm::CSpaceMap {
  public:
    SlabMap(std::size_t dofs, double a, double b,
            mm::ContactMeaning meaning = mm::ContactMeaning::Surface)
        : dofs_(dofs), a_(a), b_(b), meaning_(meaning) {}
    std::string method() const override { return "test-slab"; }
    std::size_t dofCount() const override { return dofs_; }
    bool conservative() const override { return true; }
    mm::ContactMeaning contactMeaning() const override { return meaning_; }
    mm::Classification classify(std::span<const double> q) const override {
        const double x = q[0];
        if (x < a_ - tol_ || x > b_ + tol_) return mm::Classification::Safe;
        if (x > a_ + tol_ && x < b_ - tol_) return mm::Classification::Prohibited;
        return mm::Classification::Contact;
    }
    mm::TraceResult trace(std::span<const double> from, std::span<const double> to) const override {
        ++traces;
        if (classify(from) != mm::Classification::Safe) return {0, classify(from)};
        const double x0 = from[0], x1 = to[0];
        // The closed contact band [a - tol, b + tol] met first along x0 → x1.
        const double entry = x0 < a_ ? a_ - tol_ : b_ + tol_;
        if ((x0 < a_ && x1 < entry) || (x0 > b_ && x1 > entry) || x1 == x0)
            return {1, mm::Classification::Safe};
        return {(entry - x0) / (x1 - x0), mm::Classification::Contact};
    }
    mm::TraceResult traceProhibited(std::span<const double> from,
                                    std::span<const double> to) const override {
        ++prohibitedTraces;
        // The closed prohibited slab [a + tol, b - tol], met first along x0 → x1.
        const double lo = a_ + tol_, hi = b_ - tol_, x0 = from[0], x1 = to[0];
        if (x0 > lo && x0 < hi) return {0, mm::Classification::Prohibited};
        const double face = x0 <= lo ? lo : hi;
        if ((x0 <= lo && x1 < lo) || (x0 >= hi && x1 > hi) || x1 == x0)
            return {1, mm::Classification::Safe};
        return {(face - x0) / (x1 - x0), mm::Classification::Contact};
    }
    mm::MapStats stats() const override { return {}; }
    mutable int traces = 0;
    mutable int prohibitedTraces = 0;

  private:
    std::size_t dofs_;
    double a_, b_, tol_ = 1e-9;
    mm::ContactMeaning meaning_;
};

mm::Scene rectangles() {
    return mm::loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/rectangles.json");
}

mm::Configuration at(double x, double y, double theta) {
    return mm::Configuration{{x, y, theta}};
}

TEST(ConfigurationModel, WithoutAMapClassifiesByTheInterferenceTest) {
    ConfigurationModel model(rectangles());
    const mm::InterferenceChecker checker(model.scene());
    EXPECT_EQ(model.configuration(), mm::initialConfiguration(model.scene()));
    EXPECT_NE(model.classificationSource().find("no map"), std::string::npos);
    // The block is [2, 4] x [-1, 1]; the slider is 2 x 1 about its origin.
    for (const mm::Configuration& q : {at(-5, 0, 0), at(3, 0, 0), at(1, 0, 0), at(3, 5, 1)}) {
        model.requestMove(q);
        EXPECT_EQ(model.configuration(), q);
        EXPECT_EQ(model.classification(), checker.classify(q));
    }
    model.requestMove(at(3, 0, 0));
    EXPECT_EQ(model.classification(), mm::Classification::Prohibited);
    ASSERT_TRUE(model.report());
    EXPECT_FALSE(model.report()->colliding.empty());
    model.requestMove(at(1, 0, 0));
    EXPECT_EQ(model.classification(), mm::Classification::Contact);
}

TEST(ConfigurationModel, ActSolidIsUnavailableWithoutAMap) {
    ConfigurationModel model(rectangles());
    EXPECT_FALSE(model.actSolidAvailable());
    model.setActSolid(true);
    EXPECT_FALSE(model.actSolid());
    // So moves go straight into the block.
    model.requestMove(at(3, 0, 0));
    EXPECT_EQ(model.configuration(), at(3, 0, 0));
}

TEST(ConfigurationModel, MovesAreClampedIntoTheDofRanges) {
    ConfigurationModel model(rectangles());
    model.requestMove(at(-100, 100, 0));
    EXPECT_EQ(model.configuration(), at(-9, 9, 0));
}

TEST(ConfigurationModel, ActSolidStopsAtTheFirstContactInsteadOfJumpingAThinWall) {
    ConfigurationModel model(rectangles());
    auto map = std::make_shared<SlabMap>(3, 0.0, 0.01);
    model.setMap(map);
    model.setActSolid(true);
    ASSERT_TRUE(model.actSolid());
    // Both ends of the step are safe; only a trace of the whole step sees the wall between.
    ASSERT_EQ(map->classify(at(-5, 0, 0).values), mm::Classification::Safe);
    ASSERT_EQ(map->classify(at(5, 0, 0).values), mm::Classification::Safe);
    const MoveOutcome outcome = model.requestMove(at(5, 2, 0));
    EXPECT_EQ(outcome.kind, MoveOutcome::Kind::Stopped);
    EXPECT_NEAR(outcome.t, 0.5, 1e-6);
    EXPECT_NEAR(model.configuration()[0], 0.0, 1e-6);
    EXPECT_NEAR(model.configuration()[1], 1.0, 1e-6); // the same fraction of every DOF
    EXPECT_EQ(model.classification(), mm::Classification::Contact);
    EXPECT_GE(map->traces, 1);

    // In contact: a step further in is refused, a step back out is carried out.
    const mm::Configuration contact = model.configuration();
    EXPECT_EQ(model.requestMove(at(0.005, 1, 0)).kind, MoveOutcome::Kind::Refused);
    EXPECT_EQ(model.configuration(), contact);
    EXPECT_EQ(model.requestMove(at(-2, 1, 0)).kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(model.configuration(), at(-2, 1, 0));
    EXPECT_EQ(model.classification(), mm::Classification::Safe);
}

TEST(ConfigurationModel, TurningActSolidOffReachesTheFarSideOfTheWall) {
    ConfigurationModel model(rectangles());
    model.setMap(std::make_shared<SlabMap>(3, 0.0, 0.01));
    model.setActSolid(true);
    model.setActSolid(false);
    EXPECT_EQ(model.requestMove(at(5, 0, 0)).kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(model.configuration(), at(5, 0, 0));
    // Then act solid again: the wall is behind, and safe moves on this side go through.
    model.setActSolid(true);
    EXPECT_EQ(model.requestMove(at(7, 0, 0)).kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(model.requestMove(at(-7, 0, 0)).kind, MoveOutcome::Kind::Stopped);
    EXPECT_NEAR(model.configuration()[0], 0.01, 1e-6);
}

TEST(ConfigurationModel, InsideAnObstacleActSolidOnlyLetsTheBodiesOut) {
    ConfigurationModel model(rectangles());
    model.setMap(std::make_shared<SlabMap>(3, -1.0, 1.0));
    model.requestMove(at(0, 0, 0));
    EXPECT_EQ(model.classification(), mm::Classification::Prohibited);
    model.setActSolid(true);
    EXPECT_EQ(model.requestMove(at(0.5, 0, 0)).kind, MoveOutcome::Kind::Refused);
    EXPECT_EQ(model.requestMove(at(3, 0, 0)).kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(model.classification(), mm::Classification::Safe);
}

TEST(ConfigurationModel, TheMapDecidesTheClassificationAndRemovingItTurnsActSolidOff) {
    ConfigurationModel model(rectangles());
    model.setMap(std::make_shared<SlabMap>(3, -6.0, -4.0));
    // The slab covers the initial x = -5, where the scene itself is free.
    EXPECT_EQ(model.classification(), mm::Classification::Prohibited);
    EXPECT_NE(model.classificationSource().find("test-slab"), std::string::npos);
    model.setActSolid(true);
    model.setMap(nullptr);
    EXPECT_FALSE(model.actSolid());
    EXPECT_EQ(model.classification(), mm::Classification::Safe);
    EXPECT_THROW(model.setMap(std::make_shared<SlabMap>(2, 0, 1)), std::invalid_argument);
}

TEST(ConfigurationModel, InContactActSolidAsksTheMapsMeaningOfContact) {
    // The same slab twice: once its contact is a surface (as a precise map's), once it means
    // "undecided" (as a cell tree's). From contact, only the surface is traced "until
    // prohibited" (where contact may hide the obstacle itself, the model probes instead); a
    // slide along the face is carried out and a step in refused either way.
    for (const mm::ContactMeaning meaning :
         {mm::ContactMeaning::Surface, mm::ContactMeaning::Undecided}) {
        const bool surface = meaning == mm::ContactMeaning::Surface;
        ConfigurationModel model(rectangles());
        auto map = std::make_shared<SlabMap>(3, 0.0, 0.01, meaning);
        model.setMap(map);
        model.setActSolid(true);
        ASSERT_EQ(model.requestMove(at(5, 0, 0)).kind, MoveOutcome::Kind::Stopped);
        ASSERT_EQ(model.classification(), mm::Classification::Contact);
        EXPECT_EQ(map->prohibitedTraces, 0); // from a safe start: the ordinary trace
        mm::Configuration slide = model.configuration();
        slide[1] = 2;
        EXPECT_EQ(model.requestMove(slide).kind, MoveOutcome::Kind::Moved) << surface;
        EXPECT_EQ(model.configuration(), slide);
        EXPECT_EQ(map->prohibitedTraces > 0, surface);
        const mm::Configuration contact = model.configuration();
        EXPECT_EQ(model.requestMove(at(0.005, 2, 0)).kind, MoveOutcome::Kind::Refused) << surface;
        EXPECT_EQ(model.configuration(), contact);
        EXPECT_EQ(model.requestMove(at(-2, 0, 0)).kind, MoveOutcome::Kind::Moved) << surface;
    }
}

} // namespace
