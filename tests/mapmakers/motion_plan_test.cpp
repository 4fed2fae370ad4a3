// Motion over cell-tree maps (docs/cspace.md "cspace plan"): the short-way trace (periodic.hpp;
// its segment arithmetic is tested in periodic_test.cpp) across a cell tree's seam, the leaves'
// face adjacency, and plans checked against the ground truth (FCL, densely
// along every segment) and against the map's own exact trace; proofs of no path on scenes built
// to be disconnected (tests/data/plan), on cell-tree maps and on analytic maps (whose cells the
// planner divides by interval arithmetic).
#include "orienteer/mapmakers/motion/cell_graph.hpp"
#include "orienteer/mapmakers/motion/plan.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/periodic.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include "orienteer/kernel/cancelled.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

using namespace orienteer::mapmakers;
using Kind = CellTree::Kind;
using Node = CellTree::Node;

namespace {

constexpr double kPi = std::numbers::pi;

std::string dataPath(const std::string& file) {
    return (std::filesystem::path(ORIENTEER_SOURCE_DIR) / "tests/data/plan" / file).string();
}

std::unique_ptr<CellTree> mapOf(const Scene& scene, int depth,
                                ProjectionMethod method = ProjectionMethod::CollDetBSD) {
    ProjectionOptions o;
    o.method = method;
    o.depth = depth;
    return buildOmnimodelMap(scene, methodName(method), o);
}

/// Every segment of the path: safe by the map's trace (short way round), and safe by the
/// ground truth at points no further apart than `step` along it (and at least 64 a segment).
void expectPathSafe(const Scene& scene, const CSpaceMap& map, const std::vector<Dof>& dofs,
                    const PlanResult& r, double step = 0.01) {
    ASSERT_EQ(r.status, PlanStatus::Found) << r.why;
    ASSERT_GE(r.path.size(), 2u);
    const InterferenceChecker truth(scene);
    double length = 0;
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
        const auto& a = r.path[i];
        const auto& b = r.path[i + 1];
        const TraceResult t = traceShortWay(map, dofs, a, b);
        EXPECT_EQ(t.classification, Classification::Safe) << "segment " << i << " at t=" << t.t;
        // The short way computed here independently of periodic.cpp: each wrapping DOF's
        // difference reduced into [−π, π], points wrapped back into the range.
        std::vector<double> d(a.size());
        double len = 0;
        for (std::size_t k = 0; k < a.size(); ++k) {
            d[k] = b[k] - a[k];
            if (wraps(dofs[k])) {
                while (d[k] > kPi)
                    d[k] -= 2 * kPi;
                while (d[k] < -kPi)
                    d[k] += 2 * kPi;
            }
            len += d[k] * d[k];
        }
        len = std::sqrt(len);
        length += len;
        const int samples = std::max(64, static_cast<int>(std::ceil(len / step)));
        for (int s = 0; s <= samples; ++s) {
            Configuration q;
            for (std::size_t k = 0; k < a.size(); ++k) {
                double v = a[k] + d[k] * s / samples;
                if (wraps(dofs[k])) {
                    if (v > dofs[k].hi) v -= 2 * kPi;
                    if (v < dofs[k].lo) v += 2 * kPi;
                }
                q.values.push_back(std::clamp(v, dofs[k].lo, dofs[k].hi));
            }
            ASSERT_EQ(truth.classify(q), Classification::Safe)
                << "segment " << i << " sample " << s << " of " << samples << ": "
                << formatConfiguration(scene, q);
        }
    }
    EXPECT_NEAR(r.length, length, 1e-9 * (1 + length));
}

/// Some segment of the path crosses ±π of DOF k: its rows differ there by more than half a turn,
/// the short way round.
bool crossesSeam(const PlanResult& r, std::size_t k) {
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
        if (std::abs(r.path[i + 1][k] - r.path[i][k]) > kPi) return true;
    return false;
}

/// [0, 4] × [−π, π] (θ periodic when asked): x < 2 → (θ < 0 ? A safe : B contact);
/// x ≥ 2 → C prohibited.
CellTree seamTree() {
    std::vector<Node> n = {
        {Kind::Split, 0, 4, 2.0},    // 0: x at 2
        {Kind::Split, 1, 3, 0.0},    // 1: θ at 0
        {Kind::Safe, 0, 0, 0},       // 2: A
        {Kind::Contact, 0, 0, 0},    // 3: B
        {Kind::Prohibited, 0, 0, 0}, // 4: C
    };
    return CellTree("collDetBSD", true, {{"a.x", 0, 4}, {"a.t", -kPi, kPi}}, n);
}

std::vector<Dof> seamDofs(bool periodic) {
    Dof x, t;
    x.name = "x";
    x.fullName = "a.x";
    x.hi = 4;
    t.name = "t";
    t.fullName = "a.t";
    t.type = DofType::Rotate;
    t.axis = Axis::Z;
    t.lo = -kPi;
    t.hi = kPi;
    t.periodic = periodic;
    return {x, t};
}

} // namespace

TEST(ShortWay, TraceAcrossTheSeamSeesTheCellsOnTheOtherSide) {
    const CellTree t = seamTree();
    // From A (θ < 0) the short way up from θ = 2.5... is in B; down from −2.5 to 2.5 crosses
    // the seam at θ = −π straight into B's hi face: contact at the cut.
    const std::vector<Dof> dofs = seamDofs(true);
    const std::vector<double> a{1, -2.5}, b{1, 2.5};
    const TraceResult across = traceShortWay(t, dofs, a, b);
    EXPECT_EQ(across.classification, Classification::Contact);
    EXPECT_NEAR(across.t, (kPi - 2.5) / (2 * kPi - 5), 1e-12);
    // The direct way reaches B at θ = 0.
    const TraceResult direct = t.trace(a, b);
    EXPECT_EQ(direct.classification, Classification::Contact);
    EXPECT_NEAR(direct.t, 0.5, 1e-12);
    // Inside A across nothing: safe.
    EXPECT_EQ(traceShortWay(t, dofs, a, std::vector<double>{1.5, -0.5}).classification,
              Classification::Safe);
    // The planner's step across the seam, from A's θ = −π face to B's θ = π face, joins one
    // configuration to itself: no length. Not wrapping, the two are a whole turn apart, the
    // turn through θ = 0 into B.
    const std::vector<double> onA{1, -kPi}, onB{1, kPi};
    EXPECT_EQ(shortWayLength(dofs, onA, onB), 0.0);
    EXPECT_EQ(shortWayLength(seamDofs(false), onA, onB), 2 * kPi);
    EXPECT_EQ(traceShortWay(t, seamDofs(false), onA, onB).classification, Classification::Contact);
}

TEST(CellGraph, FaceNeighboursIncludeTheSeamOnlyForPeriodicDofs) {
    const CellTree t = seamTree();
    for (bool periodic : {false, true}) {
        const CellGraph g(t, seamDofs(periodic));
        ASSERT_EQ(g.leafCount(), 3u);
        EXPECT_EQ(g.kind(0), Kind::Safe);
        EXPECT_EQ(g.kind(2), Kind::Prohibited);
        EXPECT_EQ(std::vector<double>(g.lo(1).begin(), g.lo(1).end()), (std::vector<double>{0, 0}));
        std::vector<CellGraph::Adjacency> next;
        g.neighbours(0, next); // A
        std::vector<std::pair<CellGraph::Leaf, double>> got;
        for (const auto& e : next)
            got.emplace_back(e.leaf, e.theirs);
        // A meets C across x = 2 and B across θ = 0; across the seam, A's θ = −π face is B's
        // θ = π face.
        std::vector<std::pair<CellGraph::Leaf, double>> want{{2, 2.0}, {1, 0.0}};
        if (periodic) want.emplace_back(1, kPi);
        EXPECT_EQ(got, want) << "periodic " << periodic;
        if (periodic) {
            std::vector<double> mine, theirs;
            g.facePoint(0, next.back(), mine, theirs);
            EXPECT_EQ(mine, (std::vector<double>{1, -kPi}));
            EXPECT_EQ(theirs, (std::vector<double>{1, kPi}));
        }
        // A point on A's and B's common face lies in both; a point on three cells in three.
        EXPECT_EQ(g.leavesAt(std::vector<double>{1, 0}).size(), 2u);
        EXPECT_EQ(g.leavesAt(std::vector<double>{2, 0}).size(), 3u);
        EXPECT_TRUE(g.leavesAt(std::vector<double>{5, 0}).empty());
        EXPECT_EQ(g.depth(0, 0), 1);
        EXPECT_EQ(g.depth(2, 1), 0);
    }
}

TEST(CellGraph, ARangeOfTwoTurnsGluesEachEndFaceToThePlaneATurnAway) {
    // [0, 4] × [−2π, 2π], θ split at 0: L = [−2π, 0], U = [0, 2π]. Wrapping, L's θ = −2π face
    // is the plane θ = 0 (U's lower face) and L's θ = 0 face is U's θ = 2π face.
    const std::vector<Node> n = {
        {Kind::Split, 1, 2, 0.0}, // 0: θ at 0
        {Kind::Safe, 0, 0, 0},    // 1: L
        {Kind::Safe, 0, 0, 0},    // 2: U
    };
    const CellTree t("collDetBSD", true, {{"a.x", 0, 4}, {"a.t", -2 * kPi, 2 * kPi}}, n);
    auto theirsFromL = [&](std::vector<Dof> dofs) {
        const CellGraph g(t, std::move(dofs));
        std::vector<CellGraph::Adjacency> next;
        g.neighbours(0, next);
        std::vector<std::pair<double, double>> got; // (mine, theirs), all to U across θ
        for (const auto& e : next) {
            EXPECT_EQ(e.leaf, 1u);
            EXPECT_EQ(e.dof, 1u);
            got.emplace_back(e.mine, e.theirs);
        }
        return got;
    };
    std::vector<Dof> dofs = seamDofs(true);
    dofs[1].lo = -2 * kPi;
    dofs[1].hi = 2 * kPi;
    using Faces = std::vector<std::pair<double, double>>;
    EXPECT_EQ(theirsFromL(dofs), (Faces{{0, 0}, {-2 * kPi, 0}, {0, 2 * kPi}}));
    // Flagged periodic but its range narrowed below a turn: an interval, no seam.
    const CellTree narrow("collDetBSD", true, {{"a.x", 0, 4}, {"a.t", -1, 1}}, n);
    std::vector<Dof> window = seamDofs(true);
    window[1].lo = -1;
    window[1].hi = 1;
    const CellGraph g(narrow, window);
    std::vector<CellGraph::Adjacency> next;
    g.neighbours(0, next);
    ASSERT_EQ(next.size(), 1u);
    EXPECT_EQ(next[0].theirs, 0.0);
    dofs[1].periodic = false;
    EXPECT_EQ(theirsFromL(dofs), (Faces{{0, 0}}));
}

TEST(PlanOnCellTree, FindsAPathOutOfARoomThatFcalAndTheTraceAccept) {
    const Scene scene = loadScene(dataPath("room_wide_doors.json"));
    const auto map = mapOf(scene, 7);
    const std::vector<Dof>& dofs = scene.dofs;
    // From the middle of the room to a point north of it: out of a door and round a corner.
    const PlanResult r = planOnCellTree(*map, dofs, {0, 0}, {0, 6});
    expectPathSafe(scene, *map, dofs, r);
    EXPECT_EQ(r.path.front(), (std::vector<double>{0, 0}));
    EXPECT_EQ(r.path.back(), (std::vector<double>{0, 6}));
    EXPECT_GT(r.path.size(), 2u); // the straight line crosses the north wall
    // Out through a door (|y| < 0.8 at x = ±3.5), up past the room's corner (|x| > 4.5) and
    // back: at least 2·4.5 + 5.2 long, and the shortcuts keep it well under twice that.
    EXPECT_GT(r.length, 9.0);
    EXPECT_LT(r.length, 20.0);
}

TEST(PlanOnCellTree, TheSameSeedGivesTheSamePath) {
    const Scene scene = loadScene(dataPath("room_wide_doors.json"));
    const auto map = mapOf(scene, 7);
    const std::vector<Dof>& dofs = scene.dofs;
    PlanOptions o;
    o.seed = 5;
    const PlanResult a = planOnCellTree(*map, dofs, {0.3, -1}, {-6, 5}, o);
    const PlanResult b = planOnCellTree(*map, dofs, {0.3, -1}, {-6, 5}, o);
    EXPECT_EQ(a.path, b.path);
    o.seed = 6;
    const PlanResult c = planOnCellTree(*map, dofs, {0.3, -1}, {-6, 5}, o);
    expectPathSafe(scene, *map, dofs, a);
    expectPathSafe(scene, *map, dofs, c);
}

TEST(PlanOnCellTree, ProvesThatADiscCannotLeaveARoomWithNarrowDoors) {
    const Scene scene = loadScene(dataPath("room_narrow_doors.json"));
    const std::vector<Dof>& dofs = scene.dofs;
    // Depth 7 resolves the doors: prohibited cells wall the room in.
    const PlanResult proved = planOnCellTree(*mapOf(scene, 7), dofs, {0, 0}, {6, 0});
    EXPECT_EQ(proved.status, PlanStatus::NoPath) << proved.why;
    EXPECT_NE(proved.why.find("walled in by prohibited cells"), std::string::npos) << proved.why;
    // Depth 6 leaves each door a contact cell wide: undecided, and says so.
    const PlanResult open = planOnCellTree(*mapOf(scene, 6), dofs, {0, 0}, {6, 0});
    EXPECT_EQ(open.status, PlanStatus::Undecided) << open.why;
    EXPECT_GT(open.contactCellsOnRoute, 0u);
    EXPECT_EQ(open.contactDepth, 6);
    EXPECT_NE(open.why.find("only through contact cells"), std::string::npos) << open.why;
    // Inside the room paths exist all the same.
    const auto map = mapOf(scene, 7);
    expectPathSafe(scene, *map, dofs, planOnCellTree(*map, dofs, {-2, -2}, {2, 2.1}));
}

TEST(PlanOnCellTree, ProvesThatADiscCannotLeaveARing) {
    const Scene scene = loadScene(dataPath("disc_in_ring.json"));
    const PlanResult r = planOnCellTree(*mapOf(scene, 6), scene.dofs, {0, 0}, {6, 0});
    EXPECT_EQ(r.status, PlanStatus::NoPath) << r.why;
}

TEST(PlanOnCellTree, ABarTurnsThroughTheSeamWhenZeroIsBlocked) {
    const Scene scene = loadScene(dataPath("bar_through_seam.json"));
    const auto map = mapOf(scene, 7);
    const std::vector<Dof>& dofs = scene.dofs;
    ASSERT_TRUE(wraps(dofs[1]));
    const PlanResult r = planOnCellTree(*map, dofs, {0, 1.5}, {0, -1.5});
    expectPathSafe(scene, *map, dofs, r);
    EXPECT_TRUE(crossesSeam(r, 1));
    // Round through π: 2π − 3 at least, and the shortcuts come close.
    EXPECT_GT(r.length, 2 * kPi - 3 - 1e-9);
    EXPECT_LT(r.length, 2 * kPi - 3 + 0.5);
    // Without the seam the block walls the two ends apart: a proof.
    std::vector<Dof> plain = dofs;
    plain[1].periodic = false;
    EXPECT_EQ(planOnCellTree(*map, plain, {0, 1.5}, {0, -1.5}).status, PlanStatus::NoPath);
}

TEST(PlanOnCellTree, TraceAcrossTheSeamOfARealMap) {
    const Scene scene = loadScene(dataPath("bar_through_seam.json"));
    const auto map = mapOf(scene, 7);
    const std::vector<Dof>& dofs = scene.dofs;
    const std::vector<double> a{0.1, 2.5}, b{-0.1, -2.5};
    // The short way turns through π, clear of the block; the direct way through 0 hits it.
    EXPECT_EQ(traceShortWay(*map, dofs, a, b).classification, Classification::Safe);
    EXPECT_NE(map->trace(a, b).classification, Classification::Safe);
    const InterferenceChecker truth(scene);
    for (double t = 0; t <= 1; t += 1.0 / 256) {
        const double th = wrapValue(dofs[1], 2.5 + t * (2 * kPi - 5));
        EXPECT_EQ(truth.classify(Configuration{{0.1 - 0.2 * t, th}}), Classification::Safe) << t;
    }
}

TEST(PlanOnCellTree, StartOrGoalNotSafeIsRefusedWithAReason) {
    const Scene scene = loadScene(dataPath("room_wide_doors.json"));
    const auto map = mapOf(scene, 6);
    const std::vector<Dof>& dofs = scene.dofs;
    auto message = [&](std::vector<double> from, std::vector<double> to) -> std::string {
        try {
            planOnCellTree(*map, dofs, from, to);
        } catch (const PlanInputError& e) {
            return std::string(e.end == PlanInputError::End::Start ? "start: " : "goal: ") +
                   e.what();
        }
        return "accepted";
    };
    // Inside the north wall (y ∈ [3, 4]): prohibited.
    EXPECT_EQ(message({0, 3.5}, {0, 0}), "start: start is prohibited by the map");
    EXPECT_EQ(message({0, 0}, {0, 3.5}), "goal: goal is prohibited by the map");
    // Touching the wall's inner face (y = 3 − 0.5): a contact cell at any depth.
    const std::string contact = message({0, 0}, {0.1, 2.5});
    EXPECT_NE(contact.find("goal: goal lies in a contact cell (depth"), std::string::npos)
        << contact;
    EXPECT_NE(contact.find("a deeper map may"), std::string::npos) << contact;
    EXPECT_NE(message({0.1, 2.5}, {0, 0}).find("start lies in a contact cell"), std::string::npos);
    EXPECT_THROW(planOnCellTree(*map, dofs, {0, 0, 0}, {0, 0}), std::invalid_argument);
}

TEST(PlanOnCellTree, TimeLimitAndCancellation) {
    const Scene scene = loadScene(dataPath("room_narrow_doors.json"));
    const auto map = mapOf(scene, 7);
    const std::vector<Dof>& dofs = scene.dofs;
    PlanOptions o;
    o.timeLimit = 1e-12; // spent before the search starts
    const PlanResult r = planOnCellTree(*map, dofs, {0, 0}, {6, 0}, o);
    EXPECT_EQ(r.status, PlanStatus::Undecided);
    EXPECT_NE(r.why.find("time limit of 1e-12 s reached"), std::string::npos) << r.why;
    std::atomic<bool> cancel{true};
    o = {};
    o.cancel = &cancel;
    EXPECT_THROW(planOnCellTree(*map, dofs, {0, 0}, {6, 0}, o), orienteer::kernel::Cancelled);
}

TEST(PlanOnCellTree, ANonConservativeMapProvesNothing) {
    const Scene scene = loadScene(dataPath("room_narrow_doors.json"));
    const auto map = mapOf(scene, 7, ProjectionMethod::CollDetPoint);
    ASSERT_FALSE(map->conservative());
    const PlanResult r = planOnCellTree(*map, scene.dofs, {0.1, 0.1}, {6.1, 0.1});
    EXPECT_EQ(r.status, PlanStatus::Undecided);
    EXPECT_NE(r.why.find("not conservative"), std::string::npos) << r.why;
}

// Six DOFs: the cuboid of resources/scenes/cuboids.json round its block, x y z over the full
// ranges and the three Euler angles over a window of ±0.3 rad (over full turns coarse angle
// cells leave every cell contact at an affordable depth: tests/mapmakers/omnimodel_scenes_test).
TEST(PlanOnCellTree, SixDofCuboidRoundABlock) {
    std::ifstream in(std::filesystem::path(ORIENTEER_SOURCE_DIR) / "resources/scenes/cuboids.json");
    nlohmann::json j = nlohmann::json::parse(in);
    for (auto& d : j["nomads"][0]["dofs"])
        if (d["type"] == "rotate") d["range"] = {-0.3, 0.3};
    const Scene scene = parseScene(j.dump(), "cuboids, angles within 0.3");
    ASSERT_EQ(scene.dofs.size(), 6u);
    ProjectionOptions o;
    o.depth = 3;
    o.dofDepths = {3, 3, 3, 1, 1, 1};
    const auto map = buildOmnimodelMap(scene, "collDetBSD", o);
    const std::vector<Dof>& dofs = scene.dofs;
    // From one side of the block to the other, above it: the straight line crosses contact
    // cells (the block, and where coarse angle cells leave the map undecided).
    const std::vector<double> from{-6.2, 5.0, 0.3, 0.1, -0.1, 0.05},
        to{6.5, -6.0, 5.5, -0.1, 0.1, 0.15};
    EXPECT_NE(map->trace(from, to).classification, Classification::Safe);
    const PlanResult r = planOnCellTree(*map, dofs, from, to);
    expectPathSafe(scene, *map, dofs, r, 0.02);
}

TEST(PlanOnCellTree, TheWallOfANoPathProofIsProhibitedAndSurroundsTheStart) {
    const Scene scene = loadScene(dataPath("room_narrow_doors.json"));
    const PlanResult r = planOnCellTree(*mapOf(scene, 7), scene.dofs, {0, 0}, {6, 0});
    ASSERT_EQ(r.status, PlanStatus::NoPath) << r.why;
    ASSERT_FALSE(r.wall.empty());
    // FCL finds every wall cell prohibited at its centre and near each corner.
    const InterferenceChecker truth(scene);
    for (const CellBox& box : r.wall) {
        ASSERT_EQ(box.lo.size(), 2u);
        for (int corner = 0; corner < 5; ++corner) {
            Configuration q{{0, 0}};
            for (int k = 0; k < 2; ++k) {
                const double f = corner == 4 ? 0.5 : ((corner >> k) & 1 ? 0.99 : 0.01);
                q[k] = box.lo[k] + f * (box.hi[k] - box.lo[k]);
            }
            EXPECT_EQ(truth.classify(q), Classification::Prohibited)
                << formatConfiguration(scene, q);
        }
    }
    // It surrounds the start: every ray out of the room (to radius 7, the doors included)
    // enters some wall cell.
    for (int ray = 0; ray < 72; ++ray) {
        const double a = ray * kPi / 36;
        bool walled = false;
        for (int s = 0; s <= 700 && !walled; ++s) {
            const double x = 0.01 * s * std::cos(a), y = 0.01 * s * std::sin(a);
            for (const CellBox& box : r.wall)
                walled = walled ||
                         (box.lo[0] <= x && x <= box.hi[0] && box.lo[1] <= y && y <= box.hi[1]);
        }
        EXPECT_TRUE(walled) << "ray at " << ray * 5 << "°";
    }
    // A path found carries no wall.
    EXPECT_TRUE(planOnCellTree(*mapOf(scene, 7), scene.dofs, {-2, -2}, {2, 2.1}).wall.empty());
}

// --- Precise (analytic) maps: the planner's own interval division of the map's set ---

namespace {

Scene planScene(const std::string& file) {
    return loadScene(dataPath(file));
}

/// The square room with its doors `width` wide (room_narrow_doors.json's are 0.6).
Scene squareRoomWithDoors(double width) {
    std::ifstream in(dataPath("square_room_narrow_doors.json"));
    nlohmann::json j = nlohmann::json::parse(in);
    for (auto& o : j["obstacles"]) {
        auto& y = o["shape"]["box"][1];
        if (y[0] == 0.3) y[0] = width / 2;
        if (y[1] == -0.3) y[1] = -width / 2;
    }
    return parseScene(j.dump(), "square room, doors " + std::to_string(width));
}

} // namespace

TEST(PlanOnPreciseMap, FindsAPathOutOfARoomThatFclAndTheExactTraceAccept) {
    const Scene scene = planScene("square_room_wide_doors.json");
    const PreciseMap map = PreciseMap::build(scene);
    const PlanResult r = planOnPreciseMap(map, {0, 0}, {0, 6});
    expectPathSafe(scene, map, scene.dofs, r);
    EXPECT_EQ(r.path.front(), (std::vector<double>{0, 0}));
    EXPECT_EQ(r.path.back(), (std::vector<double>{0, 6}));
    // Out of a door (|y| < 0.3 for the square's centre at x = ±3.5), up past the room's corner
    // (|x| > 4.5) and back.
    EXPECT_GT(r.path.size(), 2u);
    EXPECT_GT(r.length, 9.0);
    EXPECT_LT(r.length, 20.0);
}

TEST(PlanOnPreciseMap, RefinesTheUndecidedCellsOfANarrowDoorUntilItIsPassed) {
    // Doors 1.1 wide for a unit square: a passage 0.1 wide in C-space, which the coarse division
    // leaves undecided; the route's cells are refined until it is safe.
    const Scene scene = squareRoomWithDoors(1.1);
    const PreciseMap map = PreciseMap::build(scene);
    PlanOptions o;
    o.startDepth = 3;
    const PlanResult r = planOnPreciseMap(map, {0, 0}, {6, 0}, o);
    expectPathSafe(scene, map, scene.dofs, r, 0.005);
    EXPECT_GT(r.searches, 1u);
    // Through the east door: the path stays within the door's 0.05 of y = 0 at x = 3.5.
    EXPECT_LT(r.length, 6.2);
    // With refinement stopped above the passage's width, undecided, and it says so.
    o.maxDepth = 4;
    const PlanResult coarse = planOnPreciseMap(map, {0, 0}, {6, 0}, o);
    EXPECT_EQ(coarse.status, PlanStatus::Undecided) << coarse.why;
    EXPECT_NE(coarse.why.find("at the deepest division"), std::string::npos) << coarse.why;
}

TEST(PlanOnPreciseMap, DividesDeepOnlyWhereTheRoutePassesTheNarrowDoor) {
    // The door's passage is 0.1 wide in C-space, so a uniform division that resolves it has
    // cells of at most 0.05 in y: 2^9 and more of them across each DOF's range. Refined along
    // the routes tried, the division stays a small fraction of that (a start depth of 6 alone
    // would be 2^12 cells).
    const Scene scene = squareRoomWithDoors(1.1);
    const PreciseMap map = PreciseMap::build(scene);
    const PlanResult r = planOnPreciseMap(map, {0, 0}, {6, 0.5});
    expectPathSafe(scene, map, scene.dofs, r, 0.005);
    const double width = scene.dofs[1].hi - scene.dofs[1].lo;
    const double uniform = std::pow(2.0, 2 * std::ceil(std::log2(width / 0.05)));
    EXPECT_LT(static_cast<double>(r.cellsInMap), uniform / 200) << r.cellsInMap << " cells";
    EXPECT_GT(r.searches, 1u);
}

TEST(PlanOnPreciseMap, ProvesThatASquareCannotLeaveARoomWithNarrowDoors) {
    const Scene scene = planScene("square_room_narrow_doors.json");
    const PreciseMap map = PreciseMap::build(scene);
    const PlanResult r = planOnPreciseMap(map, {0, 0}, {6, 0});
    EXPECT_EQ(r.status, PlanStatus::NoPath) << r.why;
    EXPECT_NE(r.why.find("walled in by prohibited cells"), std::string::npos) << r.why;
    // The proof's premise, checked by FCL: the door's middle is prohibited for the square.
    const InterferenceChecker truth(scene);
    EXPECT_EQ(truth.classify(Configuration{{3.5, 0}}), Classification::Prohibited);
    // Inside the room paths exist all the same.
    expectPathSafe(scene, map, scene.dofs, planOnPreciseMap(map, {-2, -2}, {2, 2.1}));
}

TEST(PlanOnPreciseMap, ProvesThatAnOctagonCannotLeaveARing) {
    const Scene scene = planScene("octagon_in_ring.json");
    const PreciseMap map = PreciseMap::build(scene);
    const PlanResult r = planOnPreciseMap(map, {0, 0}, {6, 0});
    EXPECT_EQ(r.status, PlanStatus::NoPath) << r.why;
    // Outside the ring it moves freely.
    expectPathSafe(scene, map, scene.dofs, planOnPreciseMap(map, {6, 0}, {-6, 1}));
}

TEST(PlanOnPreciseMap, EveryWallCellOfANoPathProofIsProhibitedByFclAndTheMap) {
    // The division prunes its cells' tapes to classes only (PruneMode::Band at the map's
    // tolerance, precise_division.cpp): a wall cell must still be prohibited everywhere. FCL
    // checks each near its corners and at its centre, the map's own classify at random points
    // and at the very corners (its closed box).
    for (const char* file : {"square_room_narrow_doors.json", "octagon_in_ring.json"}) {
        SCOPED_TRACE(file);
        const Scene scene = planScene(file);
        const PreciseMap map = PreciseMap::build(scene);
        const PlanResult r = planOnPreciseMap(map, {0, 0}, {6, 0});
        ASSERT_EQ(r.status, PlanStatus::NoPath) << r.why;
        ASSERT_FALSE(r.wall.empty());
        const InterferenceChecker truth(scene);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> unit(0, 1);
        for (const CellBox& box : r.wall) {
            const std::size_t n = box.lo.size();
            ASSERT_EQ(n, scene.dofs.size());
            for (int sample = 0; sample < 12; ++sample) {
                Configuration q{std::vector<double>(n)};
                for (std::size_t k = 0; k < n; ++k) {
                    const double f = sample < 4    ? ((sample >> (k % 2)) & 1 ? 0.99 : 0.01)
                                     : sample == 4 ? 0.5
                                     : sample < 8  ? ((sample >> (k % 2)) & 1 ? 1.0 : 0.0)
                                                   : unit(rng);
                    q[k] = box.lo[k] + f * (box.hi[k] - box.lo[k]);
                }
                if (sample <= 4) {
                    EXPECT_EQ(truth.classify(q), Classification::Prohibited)
                        << formatConfiguration(scene, q);
                }
                EXPECT_EQ(map.classify(q.values), Classification::Prohibited)
                    << formatConfiguration(scene, q);
            }
        }
    }
}

TEST(PlanOnPreciseMap, ABarTurnsThroughTheSeamWhenZeroIsBlocked) {
    const Scene scene = planScene("bar_through_seam.json");
    const PreciseMap map = PreciseMap::build(scene);
    ASSERT_TRUE(wraps(map.dofs()[1]));
    const PlanResult r = planOnPreciseMap(map, {0, 1.5}, {0, -1.5});
    expectPathSafe(scene, map, map.dofs(), r);
    EXPECT_TRUE(crossesSeam(r, 1));
    EXPECT_GT(r.length, 2 * kPi - 3 - 1e-9);
    EXPECT_LT(r.length, 2 * kPi - 3 + 0.5);
    // The same query with the angle an interval: the block walls the two ends apart, a proof.
    nlohmann::json j = nlohmann::json::parse(std::ifstream(dataPath("bar_through_seam.json")));
    j["nomads"][0]["dofs"][1]["range"] = {-3.14159, 3.14159};
    const Scene plain = parseScene(j.dump(), "bar, angle an interval");
    ASSERT_FALSE(wraps(plain.dofs[1]));
    const PlanResult none = planOnPreciseMap(PreciseMap::build(plain), {0, 1.5}, {0, -1.5});
    EXPECT_EQ(none.status, PlanStatus::NoPath) << none.why;
}

TEST(PlanOnPreciseMap, TheSameSeedGivesTheSamePath) {
    const Scene scene = planScene("square_room_wide_doors.json");
    const PreciseMap map = PreciseMap::build(scene);
    PlanOptions o;
    o.seed = 5;
    const PlanResult a = planOnPreciseMap(map, {0.3, -1}, {-6, 5}, o);
    const PlanResult b = planOnPreciseMap(map, {0.3, -1}, {-6, 5}, o);
    EXPECT_EQ(a.path, b.path);
    expectPathSafe(scene, map, scene.dofs, a);
}

TEST(PlanOnPreciseMap, StartOrGoalNotSafeIsRefusedWithAReason) {
    const Scene scene = planScene("square_room_wide_doors.json");
    const PreciseMap map = PreciseMap::build(scene);
    auto message = [&](std::vector<double> from, std::vector<double> to) -> std::string {
        try {
            planOnPreciseMap(map, from, to);
        } catch (const PlanInputError& e) {
            return std::string(e.end == PlanInputError::End::Start ? "start: " : "goal: ") +
                   e.what();
        }
        return "accepted";
    };
    EXPECT_EQ(message({0, 3.5}, {0, 0}), "start: start is prohibited by the map");
    // Touching the north wall's inner face (y = 3 − 0.5): on the obstacle's surface.
    EXPECT_EQ(message({0, 0}, {0.1, 2.5}).rfind("goal: goal is in contact", 0), 0u);
    EXPECT_EQ(message({0, 0}, {9, 0}), "goal: goal is outside the map's range of puck.x");
    EXPECT_THROW(planOnPreciseMap(map, {0, 0, 0}, {0, 0}), std::invalid_argument);
    // Safe, 1e-7 from the wall: no cell of the deepest division around it is proven safe.
    PlanOptions o;
    o.maxDepth = 8;
    const PlanResult near = planOnPreciseMap(map, {0, 0}, {0.1, 2.5 - 1e-7}, o);
    EXPECT_EQ(near.status, PlanStatus::Undecided);
    EXPECT_NE(near.why.find("goal is so near the obstacle"), std::string::npos) << near.why;
}

TEST(PlanOnPreciseMap, TimeLimitAndCancellation) {
    const Scene scene = planScene("square_room_narrow_doors.json");
    const PreciseMap map = PreciseMap::build(scene);
    PlanOptions o;
    o.timeLimit = 1e-12;
    const PlanResult r = planOnPreciseMap(map, {0, 0}, {6, 0}, o);
    EXPECT_EQ(r.status, PlanStatus::Undecided);
    EXPECT_NE(r.why.find("time limit of 1e-12 s reached"), std::string::npos) << r.why;
    std::atomic<bool> cancel{true};
    o = {};
    o.cancel = &cancel;
    EXPECT_THROW(planOnPreciseMap(map, {0, 0}, {6, 0}, o), orienteer::kernel::Cancelled);
}

// --- OMPL's planners over a map (planWithOmpl): classify as validity, exact trace as motions ---

#ifdef ORIENTEER_HAVE_OMPL
TEST(PlanWithOmpl, PlannersOnAnAnalyticMapGivePathsFclAccepts) {
    const Scene scene = planScene("square_room_wide_doors.json");
    const PreciseMap map = PreciseMap::build(scene);
    for (const std::string planner : {"rrtconnect", "kpiece", "prm"}) {
        PlanOptions o;
        o.timeLimit = 5;
        const PlanResult r = planWithOmpl(map, map.dofs(), {0, 0}, {0, 6}, planner, o);
        SCOPED_TRACE(planner);
        expectPathSafe(scene, map, map.dofs(), r);
        EXPECT_EQ(r.path.front(), (std::vector<double>{0, 0}));
        EXPECT_EQ(r.path.back(), (std::vector<double>{0, 6}));
    }
}

TEST(PlanWithOmpl, APeriodicAngleIsSo2AndTheBarTurnsThroughPi) {
    const Scene scene = planScene("bar_through_seam.json");
    const PreciseMap map = PreciseMap::build(scene);
    PlanOptions o;
    o.timeLimit = 5;
    const PlanResult r = planWithOmpl(map, map.dofs(), {0, 1.5}, {0, -1.5}, "rrtconnect", o);
    expectPathSafe(scene, map, map.dofs(), r);
    EXPECT_TRUE(crossesSeam(r, 1)); // the block stops it turning through 0
}

TEST(PlanWithOmpl, OnACellTreeMapToo) {
    const Scene scene = loadScene(dataPath("room_wide_doors.json"));
    const auto map = mapOf(scene, 7);
    PlanOptions o;
    o.timeLimit = 5;
    expectPathSafe(scene, *map, scene.dofs,
                   planWithOmpl(*map, scene.dofs, {0, 0}, {0, 6}, "kpiece", o));
}

TEST(PlanWithOmpl, AnInfeasibleQueryIsUndecidedAtTheTimeLimitAndBadInputIsRefused) {
    const Scene scene = planScene("square_room_narrow_doors.json");
    const PreciseMap map = PreciseMap::build(scene);
    PlanOptions o;
    o.timeLimit = 0.2;
    const PlanResult r = planWithOmpl(map, map.dofs(), {0, 0}, {6, 0}, "rrtconnect", o);
    EXPECT_EQ(r.status, PlanStatus::Undecided);
    EXPECT_NE(r.why.find("a sampling planner proves nothing"), std::string::npos) << r.why;
    EXPECT_THROW(planWithOmpl(map, map.dofs(), {0, 0}, {6, 0}, "nonsense", o),
                 std::invalid_argument);
    EXPECT_THROW(planWithOmpl(map, map.dofs(), {0, 3.5}, {6, 0}, "rrtconnect", o), PlanInputError);
    std::atomic<bool> cancel{true};
    o.cancel = &cancel;
    EXPECT_THROW(planWithOmpl(map, map.dofs(), {0, 0}, {6, 0}, "rrtconnect", o),
                 orienteer::kernel::Cancelled);
    const std::vector<std::string> names = omplPlannerNames();
    EXPECT_NE(std::find(names.begin(), names.end(), "rrtconnect"), names.end());
}
#else
TEST(PlanWithOmpl, ABuildWithoutOmplRefusesEveryPlanner) {
    EXPECT_TRUE(omplPlannerNames().empty());
    const Scene scene = planScene("square_room_wide_doors.json");
    const PreciseMap map = PreciseMap::build(scene);
    EXPECT_THROW(planWithOmpl(map, map.dofs(), {0, 0}, {0, 6}, "rrtconnect"),
                 std::invalid_argument);
}
#endif
