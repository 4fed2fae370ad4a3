// Act solid (thesis ch. 4, §9.6.1) against real maps of a thin wall: PreciseMap::build (ch. 6)
// and an omnimodel cell tree (ch. 5). Ground truth is independent of both: the C-space
// obstacle worked out by hand (thin_wall_scene.hpp) and the FCL interference test.
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/ui/configuration_model.hpp"

#include "ui/thin_wall_scene.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace {

namespace mm = orienteer::mapmakers;
using orienteer::test::kWallLeft;
using orienteer::test::kWallRight;
using orienteer::test::kWallTop;
using orienteer::ui::ConfigurationModel;
using orienteer::ui::MoveOutcome;

mm::Configuration at(double x, double y) {
    return mm::Configuration{{x, y}};
}

const mm::Scene& thinWall() {
    static const mm::Scene scene = mm::parseScene(orienteer::test::kThinWall, "thin_wall");
    return scene;
}

std::shared_ptr<const mm::PreciseMap> preciseMap() {
    static const auto map =
        std::make_shared<const mm::PreciseMap>(mm::PreciseMap::build(thinWall()));
    return map;
}

const mm::InterferenceChecker& checker() {
    static const mm::InterferenceChecker c(thinWall());
    return c;
}

/// A model on the precise map with act solid on, at `q` (moved there with act solid off).
std::unique_ptr<ConfigurationModel> solidAt(const mm::Configuration& q) {
    auto model = std::make_unique<ConfigurationModel>(thinWall());
    model->setMap(preciseMap());
    model->requestMove(q);
    model->setActSolid(true);
    EXPECT_TRUE(model->actSolid());
    return model;
}

TEST(ActSolidPreciseMap, TheMapAgreesWithTheHandWorkedObstacle) {
    // Without this the other tests would test nothing.
    for (const auto& [q, c] : {std::pair{at(-4, 0), mm::Classification::Safe},
                               std::pair{at(4, 1), mm::Classification::Safe},
                               std::pair{at(0, 0), mm::Classification::Prohibited},
                               std::pair{at(kWallLeft, 1), mm::Classification::Contact},
                               std::pair{at(kWallRight, -2), mm::Classification::Contact},
                               std::pair{at(0.2, kWallTop), mm::Classification::Contact}}) {
        EXPECT_EQ(preciseMap()->classify(q.values), c) << q[0] << ", " << q[1];
        EXPECT_EQ(checker().classify(q), c) << q[0] << ", " << q[1];
    }
}

TEST(ActSolidPreciseMap, AStepThatWouldJumpTheThinWallStopsAtTheFirstContact) {
    auto model = solidAt(at(-4, 0));
    // Both ends are free: a membership test of the target alone would jump the wall.
    const MoveOutcome outcome = model->requestMove(at(4, 1));
    EXPECT_EQ(outcome.kind, MoveOutcome::Kind::Stopped);
    const double t = (kWallLeft + 4) / 8; // where x reaches the wall's left face
    EXPECT_NEAR(outcome.t, t, 1e-7);
    EXPECT_NEAR(model->configuration()[0], kWallLeft, 1e-7);
    EXPECT_NEAR(model->configuration()[1], t, 1e-7); // y went the same fraction
    EXPECT_EQ(model->classification(), mm::Classification::Contact);
    EXPECT_EQ(checker().classify(model->configuration()), mm::Classification::Contact);
    // A hair further along the step the bodies would overlap.
    EXPECT_EQ(checker().classify(at(model->configuration()[0] + 1e-4, model->configuration()[1])),
              mm::Classification::Prohibited);
}

TEST(ActSolidPreciseMap, AStepIntoTheObstacleIsRefusedAndTheBodiesNeverEnterIt) {
    auto model = solidAt(at(-4, 0));
    // Straight at a target inside the wall: the bodies stop on its face.
    EXPECT_EQ(model->requestMove(at(0.26, 0)).kind, MoveOutcome::Kind::Stopped);
    EXPECT_NEAR(model->configuration()[0], kWallLeft, 1e-7);
    const mm::Configuration contact = model->configuration();
    // From the contact any step that goes in is refused and nothing moves.
    for (const mm::Configuration& in : {at(0.26, 0), at(-0.4, 0), at(-0.3, 0.2), at(0, -3)}) {
        EXPECT_EQ(model->requestMove(in).kind, MoveOutcome::Kind::Refused)
            << in[0] << ", " << in[1];
        EXPECT_EQ(model->configuration(), contact);
        EXPECT_NE(checker().classify(model->configuration()), mm::Classification::Prohibited);
    }
    // Mostly along the face and a little in: the bodies may graze on along it, never enter.
    model->requestMove(at(-0.49, 1));
    EXPECT_LE(model->configuration()[0], kWallLeft + 1e-7);
    EXPECT_NE(checker().classify(model->configuration()), mm::Classification::Prohibited);
}

TEST(ActSolidPreciseMap, AtTheContactTheBodiesSlideAlongTheWallOrLeaveIt) {
    auto model = solidAt(at(-4, 0));
    model->requestMove(at(4, 0));
    ASSERT_EQ(model->classification(), mm::Classification::Contact);
    const double face = model->configuration()[0];

    // Along the face: carried out whole, still touching.
    EXPECT_EQ(model->requestMove(at(face, 2)).kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(model->configuration(), at(face, 2));
    EXPECT_EQ(checker().classify(model->configuration()), mm::Classification::Contact);
    // Along and a little away: carried out whole.
    EXPECT_EQ(model->requestMove(at(face - 1e-3, -2)).kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(model->configuration(), at(face - 1e-3, -2));
    EXPECT_EQ(model->classification(), mm::Classification::Safe);
    // Back to the face, then straight away from it.
    model->requestMove(at(1, -2));
    ASSERT_EQ(model->classification(), mm::Classification::Contact);
    EXPECT_EQ(model->requestMove(at(-3, -1)).kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(model->configuration(), at(-3, -1));

    // Sliding past the end of the wall leaves the contact; then the way across is open.
    model->requestMove(at(1, -1));
    ASSERT_EQ(model->classification(), mm::Classification::Contact);
    EXPECT_EQ(model->requestMove(at(model->configuration()[0], 4)).kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(model->classification(), mm::Classification::Safe);
    EXPECT_EQ(model->requestMove(at(3, 4)).kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(model->configuration(), at(3, 4));
}

TEST(ActSolidPreciseMap, AroundTheWallByItsFacesAndOverItsTop) {
    auto model = solidAt(at(-4, 2));
    model->requestMove(at(4, 2));
    ASSERT_EQ(model->classification(), mm::Classification::Contact);
    // From the left face straight towards (1, 5): x grows at once while y < 3.5, so the step
    // enters the obstacle at its start: refused.
    EXPECT_EQ(model->requestMove(at(1, 5)).kind, MoveOutcome::Kind::Refused);
    // Slide up the face past the top corner (free once y > 3.5)...
    EXPECT_EQ(model->requestMove(at(model->configuration()[0], kWallTop + 0.5)).kind,
              MoveOutcome::Kind::Moved);
    // ...then down and right: the step meets the obstacle's top face y = 3.5 at x = -0.325.
    const MoveOutcome down = model->requestMove(at(0.2, 2));
    EXPECT_EQ(down.kind, MoveOutcome::Kind::Stopped);
    EXPECT_NEAR(model->configuration()[0], -0.325, 1e-7);
    EXPECT_NEAR(model->configuration()[1], kWallTop, 1e-7);
    EXPECT_EQ(checker().classify(model->configuration()), mm::Classification::Contact);
    // On the top face, sliding right across it and off the far side is one free move.
    EXPECT_EQ(model->requestMove(at(2, model->configuration()[1])).kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(model->classification(), mm::Classification::Safe);
}

TEST(ActSolidCellTree, TheBodiesStopAtTheContactCellsAndCanLeaveThem) {
    // collDetBox at depth 7: cells 16/128 = 0.125 wide, the wall (0.02) thinner than a workspace
    // cell, so the map's wall is contact cells through and through, never prohibited.
    mm::ProjectionOptions options;
    options.depth = 7;
    options.threads = 1;
    std::shared_ptr<const mm::CSpaceMap> map =
        mm::buildOmnimodelMap(thinWall(), "collDetBox", options);
    ConfigurationModel model(thinWall());
    model.setMap(map);
    model.setActSolid(true);
    ASSERT_EQ(model.requestMove(at(4, 0)).kind, MoveOutcome::Kind::Stopped);
    // Conservative: the stop is at or before the true face, by at most a couple of cells.
    const double stop = model.configuration()[0];
    EXPECT_LE(stop, kWallLeft + 1e-6);
    EXPECT_GE(stop, kWallLeft - 0.25);
    EXPECT_EQ(model.classification(), mm::Classification::Contact);
    EXPECT_NE(checker().classify(model.configuration()), mm::Classification::Prohibited);
    // Pushing on into the contact cells is refused: no way through the wall...
    for (const mm::Configuration& in : {at(4, 0), at(0, 0.5), at(stop + 0.01, -1)}) {
        EXPECT_EQ(model.requestMove(in).kind, MoveOutcome::Kind::Refused) << in[0] << ", " << in[1];
        EXPECT_EQ(model.configuration()[0], stop);
    }
    // ...but leaving is carried out whole, and so is coming back to the wall elsewhere.
    EXPECT_EQ(model.requestMove(at(-2, 0)).kind, MoveOutcome::Kind::Moved);
    EXPECT_EQ(model.configuration(), at(-2, 0));
    EXPECT_EQ(model.requestMove(at(4, 2)).kind, MoveOutcome::Kind::Stopped);
    EXPECT_LE(model.configuration()[0], kWallLeft + 1e-6);
    EXPECT_EQ(model.requestMove(at(-3, 2.5)).kind, MoveOutcome::Kind::Moved);
}

} // namespace
