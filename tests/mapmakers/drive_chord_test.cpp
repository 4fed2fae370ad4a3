// A drive's chords (motion/drive.cpp, thesis §9.6.1) are traced by kernel::LineTracer on the map
// tape pruned to the chord's box. Here, on real precise maps, random chords (prohibited and
// free, short and long, moving some DOFs or all) are traced both so and by kernel::firstHit on a
// Set: the same pruned tape rewritten clause by clause over the chord parameter, as the drive
// did before the line tracer. The two must find the same first hit within the tolerance, and a
// confirmed hit must be where the map's own point potential says the obstacle is.
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/motion/drive_contacts.hpp"
#include "orienteer/mapmakers/precise/contact_constraint.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/first_hit.hpp"
#include "orienteer/kernel/line_hit.hpp"
#include "orienteer/kernel/prune.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;
namespace kernel = orienteer::kernel;

namespace {

/// The pruned tape over the chord parameter u as a Set (each Var / Flat the line a + b·u).
kernel::Set overChord(const kernel::Tape& tape, const std::vector<int>& rowDof,
                      const std::vector<double>& q, const std::vector<double>& q1,
                      kernel::Dimension u) {
    auto line = [&](double a, double b) {
        return b == 0 ? kernel::Set::constant(a)
                      : kernel::Set::constant(a) + kernel::Set::constant(b) * kernel::Set::var(u);
    };
    const auto clauses = tape.clauses();
    const auto terms = tape.terms();
    std::vector<kernel::Set> sets(clauses.size());
    for (std::size_t i = 0; i < clauses.size(); ++i) {
        const auto& c = clauses[i];
        switch (c.op) {
        case kernel::Op::Constant:
            sets[i] = kernel::Set::constant(c.imm);
            break;
        case kernel::Op::Var: {
            const int k = rowDof[c.a];
            sets[i] = k < 0 ? kernel::Set::constant(0) : line(q[k], q1[k] - q[k]);
            break;
        }
        case kernel::Op::Flat: {
            double a = c.imm, b = 0;
            for (std::uint32_t j = c.a; j < c.a + c.b; ++j)
                if (const int k = rowDof[terms[j].row]; k >= 0) {
                    a += terms[j].coefficient * q[k];
                    b += terms[j].coefficient * (q1[k] - q[k]);
                }
            sets[i] = line(a, b);
            break;
        }
        case kernel::Op::Min:
        case kernel::Op::Max: {
            const kernel::Set pair[] = {sets[c.a], sets[c.b]};
            sets[i] = c.op == kernel::Op::Min ? exactUnion(pair) : exactIntersection(pair);
            break;
        }
        default: {
            const bool binary = c.op >= kernel::Op::Add;
            sets[i] = kernel::applyOp(c.op, sets[c.a], binary ? sets[c.b] : kernel::Set(),
                                      c.op == kernel::Op::Pow ? c.b : 0);
        }
        }
    }
    return sets.back();
}

struct Tally {
    int prohibited = 0, free = 0, unconfirmed = 0;
};

void randomChords(const std::string& file, unsigned seed, int chords, Tally& tally) {
    const Scene scene = loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file);
    const PreciseMap map = PreciseMap::build(scene);
    const auto& dofs = map.dofs();
    const std::size_t n = dofs.size();
    const double tol = map.tolerance();
    std::vector<kernel::Dimension> dims;
    for (const Dof& d : dofs)
        dims.push_back(kernel::Dimension::named(d.fullName));
    const kernel::Dimension u = kernel::Dimension::named("drive.chord");
    std::mt19937 rng(seed);
    auto uniform = [&](double lo, double hi) {
        return std::uniform_real_distribution<>(lo, hi)(rng);
    };
    kernel::IntervalEvaluator pruner;
    kernel::LineTracer tracer;
    for (int i = 0; i < chords; ++i) {
        // A chord as a drive makes one: some DOFs moving (the rest fixed), a short stretch along
        // a contact or a long one across free space, lowered by 2 tolerances or a curve's.
        const double scale = i % 2 ? std::pow(10.0, uniform(-3, -0.5)) : uniform(0.3, 1.0);
        std::vector<double> q(n), q1(n);
        bool moves = false;
        for (std::size_t k = 0; k < n; ++k) {
            q[k] = uniform(dofs[k].lo, dofs[k].hi);
            const bool moving = uniform(0, 1) < 0.6 || (k + 1 == n && !moves);
            if (moving && q[k] == dofs[k].lo) q[k] = 0.5 * (dofs[k].lo + dofs[k].hi);
            moves = moves || moving;
            q1[k] = std::clamp(
                q[k] + (moving ? uniform(-1, 1) * scale * (dofs[k].hi - dofs[k].lo) : 0.0),
                dofs[k].lo, dofs[k].hi);
        }
        const double raise = i % 3 == 0 ? 1000 * tol : 2 * tol;
        kernel::Box box;
        for (std::size_t k = 0; k < n; ++k)
            box.set(dims[k], kernel::Interval(std::min(q[k], q1[k]), std::max(q[k], q1[k])));
        const auto [range, tape] = pruner.evalAndPrune(map.tape(), box, kernel::PruneMode::Exact);
        const auto inputs = tape.inputs();
        std::vector<int> rowDof(inputs.size(), -1);
        std::vector<double> origin(inputs.size(), 0.0), direction(inputs.size(), 0.0);
        for (std::size_t r = 0; r < inputs.size(); ++r)
            for (std::size_t k = 0; k < n; ++k)
                if (inputs[r] == dims[k]) {
                    rowDof[r] = static_cast<int>(k);
                    origin[r] = q[k], direction[r] = q1[k] - q[k];
                }
        double length2 = 0;
        for (std::size_t k = 0; k < n; ++k)
            length2 += (q1[k] - q[k]) * (q1[k] - q[k]);
        kernel::FirstHitOptions o;
        o.tolerance = std::max(tol / std::sqrt(length2), 1e-15);
        o.surfaceTolerance = tol;
        const auto got = tracer.firstHit(tape, origin, direction, o, raise);
        kernel::Point a, b;
        a.set(u, 0);
        b.set(u, 1);
        const auto want = kernel::firstHit(
            overChord(tape, rowDof, q, q1, u) + kernel::Set::constant(raise), a, b, o);
        SCOPED_TRACE(file + " chord " + std::to_string(i));
        if (!got || !want) {
            if (got) {
                EXPECT_FALSE(got->confirmed) << "a confirmed hit the Set's first hit proved free";
            }
            if (want) {
                EXPECT_FALSE(want->confirmed) << "missed a confirmed hit at " << want->t;
            }
            if (got || want)
                ++tally.unconfirmed;
            else
                ++tally.free;
            continue;
        }
        ++tally.prohibited;
        if (!got->confirmed || !want->confirmed) {
            ++tally.unconfirmed;
            continue;
        }
        EXPECT_NEAR(got->t, want->t, 258 * o.tolerance);
        // The hit is on the lowered obstacle by the map's own evaluation of its potential.
        std::vector<double> p(n);
        for (std::size_t k = 0; k < n; ++k)
            p[k] = q[k] + got->t * (q1[k] - q[k]);
        EXPECT_LE(map.potential(p) + raise, tol * (1 + 1e-9));
    }
}

} // namespace

TEST(DriveChord, LineTracerAgreesWithFirstHitOnTheChordSetOnTheIndexingMap) {
    Tally tally;
    randomChords("indexing_cycles_2d.json", 15, 300, tally);
    EXPECT_GT(tally.prohibited, 30);
    EXPECT_GT(tally.free, 30);
    EXPECT_LE(tally.unconfirmed, 6);
}

TEST(DriveChord, LineTracerAgreesWithFirstHitOnTheChordSetOnTheSixDofHousing) {
    Tally tally;
    randomChords("housing_catch_3d_6dof.json", 16, 150, tally);
    EXPECT_GT(tally.prohibited, 15);
    EXPECT_GT(tally.free, 15);
    EXPECT_LE(tally.unconfirmed, 4);
}

namespace {
// The bar's stroke up on resources/scenes/indexing_cycles_2d.json (DriveCycles), from the wheel
// a quarter turn before the angle kRelease where the arm's end slides off the bar's corner.
struct StrokeUp {
    Scene scene =
        loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/indexing_cycles_2d.json");
    PreciseMap map = PreciseMap::build(scene);
    InterferenceChecker truth{scene, 1e-6};
    double release = std::atan2(std::sqrt(5.09), 2) + std::atan2(0.3, 3);
    DriveResult drive() const {
        constexpr auto D = DriveRole::Driven, F = DriveRole::Free, X = DriveRole::Fixed;
        return orienteer::mapmakers::drive(
            map, {{release - std::numbers::pi / 2, 0, -3}, {F, X, D}, {0, 0, 4}});
    }
};
} // namespace

TEST(DriveChord, TheStrokeAlongTheWheelsCurvedArmIsOneContactNotAnEventPerChord) {
    // resources/scenes/indexing_cycles_2d.json, the bar's stroke up (DriveCycles): the bar
    // pushes one arm round until the arm's end slides off the bar's corner at kRelease. The
    // contact curves away from the free side, so each chord's tangent lifts the wheel off the
    // bar; the free DOF is put back onto it, and the stroke is one contact, met once, however
    // many chords follow it. Every state of the trajectory is non-penetrating by FCL.
    const StrokeUp stroke;
    const InterferenceChecker& truth = stroke.truth;
    const double release = stroke.release;
    const DriveResult r = stroke.drive();
    ASSERT_FALSE(r.jammed);
    EXPECT_NEAR(r.end[0], release, 1e-6);
    // The bar (y = −3 + 7t) first touches the arm at y = −2, t = 1/7; its
    // corner then meets the arm's face (a second constraint, on all three DOFs).
    ASSERT_FALSE(r.events.empty());
    EXPECT_NEAR(r.events.front().t, 1.0 / 7, 1e-6);
    EXPECT_FALSE(r.events.front().continuing);
    EXPECT_LE(r.events.size(), 3u) << "a chord event per chord along the arm";
    EXPECT_GT(r.trajectory.size(), 20u); // the arm is followed chord by chord
    for (const auto& q : r.trajectory)
        EXPECT_NE(truth.classify(Configuration{q}), Classification::Prohibited);
}

TEST(DriveChord, TheStrokeFollowsTheCurvedArmInLongStretchesOnTheContactCurve) {
    // The same stroke, checked against the contact's closed form. Where nothing but the one
    // curved contact is near (proven over boxes round each curved piece), a stretch along it is
    // not held to the chord rule (a dip of curveTolerance, some 800 chords along the arm): a
    // few dozen stretches follow it. Ground truth for every state of the slide: the arm's end
    // (3, −0.3) on the bar's top face, y = 3 sin θ − 0.3 cos θ, while θ < 0; then the bar's
    // corner (2, y) on the arm's lower face, −2 sin θ + y cos θ = −0.3, until the end slides
    // off the corner at kRelease (y = √5.09). The hand-off at θ = 0 (y = −0.3, t = 2.7/7) is
    // a new constraint, met where it is: a box holding it is not proven.
    const StrokeUp stroke;
    const InterferenceChecker& truth = stroke.truth;
    const double release = stroke.release;
    const DriveResult r = stroke.drive();
    ASSERT_FALSE(r.jammed);
    EXPECT_NEAR(r.end[0], release, 1e-6);
    EXPECT_LE(r.steps, 100u) << "the stretches along the arm held to the chord rule";
    bool handOff = false;
    for (const DriveEvent& e : r.events)
        handOff = handOff || std::abs(e.t - 2.7 / 7) < 1e-6;
    EXPECT_TRUE(handOff) << "the bar's corner meeting the arm's face at θ = 0";
    int onCurve = 0;
    for (const auto& q : r.trajectory) {
        EXPECT_NE(truth.classify(Configuration{q}), Classification::Prohibited);
        const double a = q[0], y = q[2];
        if (!(y > -2 + 1e-9 && y < std::sqrt(5.09) - 1e-6)) continue; // the slide only
        const double contact =
            a < 0 ? 3 * std::sin(a) - 0.3 * std::cos(a) : (2 * std::sin(a) - 0.3) / std::cos(a);
        EXPECT_NEAR(y, contact, 1e-6) << "θ = " << a;
        ++onCurve;
    }
    EXPECT_GT(onCurve, 10);
}

TEST(DriveChord, AStretchAlongACurvedContactEndsClearOfTheNextContactSoItsPairIsNew) {
    // resources/scenes/hammers_pivots_2d.json: the right hammer driven down turns the left one
    // up (a curved contact, followed in long stretches where it is alone) until the left one
    // meets the stop above it and jams. The FCL route names an event by the pairs touching at
    // it and not where its stretch began (contact within 1e-6 of the scene's size): a long
    // stretch ending nearer the stop than that would hide the stop's contact. Each event's
    // pair must be the one that begins to touch there.
    const std::string file =
        std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + "hammers_pivots_2d.json";
    const Scene scene = loadScene(file);
    const PreciseMap map = PreciseMap::build(scene);
    const InterferenceChecker truth(scene, 1e-6 * scene.size());
    constexpr auto D = DriveRole::Driven, F = DriveRole::Free;
    const DriveResult r = drive(map, {{0.3, 0.3}, {F, D}, {0, -1.2}});
    EXPECT_TRUE(r.jammed);
    const std::vector<DriveContact> contacts = driveContacts(r.events, scene, &truth);
    ASSERT_EQ(contacts.size(), 2u);
    auto pair = [](const DriveContact& c) { return std::set<std::string>{c.a, c.b}; };
    EXPECT_EQ(pair(contacts[0]), (std::set<std::string>{"left", "right"}));
    EXPECT_EQ(pair(contacts[1]), (std::set<std::string>{"left", "stop"}));
    EXPECT_EQ(truth.classify(Configuration{r.end}), Classification::Contact);
}
