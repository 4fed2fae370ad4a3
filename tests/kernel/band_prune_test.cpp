// PruneMode::Band (kernel/prune.hpp): a tape pruned to a box with tolerance τ gives, at every
// point of the box, the original's class at ±τ (|v| ≤ τ contact, v < −τ prohibited, v > τ safe:
// a precise map's classify, docs/maps.md) and the original's very value wherever that is within
// [−τ, τ]; its interval range over the box decides classes soundly; it is never longer than the
// Exact pruning. Ground truth is the direct tree walk (evaluate.hpp) of the unpruned set.
#include "kernel/random_sets.hpp"

#include "orienteer/kernel/division.hpp"
#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/eval_point.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/prune.hpp"
#include "orienteer/kernel/tape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

using namespace orienteer::kernel;
using orienteer::test::RandomSets;
using orienteer::test::testDimensions;

namespace {

/// −1 prohibited (v < −τ), 0 contact (|v| ≤ τ), +1 safe (v > τ).
int classOf(double v, double tau) {
    return v < -tau ? -1 : v > tau ? 1 : 0;
}

/// Tolerances from 0 (the sign) to wide bands, as a function of the random set's index.
double toleranceFor(int i) {
    constexpr double kTolerances[] = {0.0, 1e-9, 1e-3, 0.05, 0.2, 0.7};
    return kTolerances[i % 6];
}

/// Random CSG (with arithmetic) and C-space-obstacle-like sets over 2..8 dimensions.
template <class F> void forRandomSets(int count, F f) {
    for (int i = 0; i < count; ++i) {
        RandomSets gen(7000 + i, testDimensions(2 + i % 7));
        const Set s = i % 3 == 2 ? gen.obstacles(20 + i % 40, 2, 0.15) : gen.csg(7);
        const double tau = toleranceFor(i / 3);
        SCOPED_TRACE("random set " + std::to_string(i) + ", tolerance " + std::to_string(tau));
        f(gen, s, tau);
    }
}

/// The checks on one point: class equal, value equal in the band, the range deciding soundly.
void expectBandEquivalent(const Set& s, const Tape& pruned, const Interval& range, double tau,
                          const Point& pt, PointEvaluator& pe) {
    const double a = evaluate(s, pt), c = pe.eval(pruned, pt);
    if (std::isnan(a)) return; // e.g. 0/0: no value to keep
    EXPECT_EQ(classOf(a, tau), classOf(c, tau)) << a << " vs " << c;
    if (std::abs(a) <= tau) {
        EXPECT_EQ(a, c) << "a value in the band changed";
    }
    if (range.lo() > tau) {
        EXPECT_GT(a, tau) << "range " << range << " claimed safe";
    }
    if (range.hi() < -tau) {
        EXPECT_LT(a, -tau) << "range " << range << " claimed prohibited";
    }
}

} // namespace

TEST(BandPrune, KeepsEveryClassAndEveryValueInTheBand) {
    forRandomSets(450, [](RandomSets& gen, const Set& s, double tau) {
        const Tape t = Tape::compile(s);
        IntervalEvaluator ie;
        PointEvaluator pe;
        for (int b = 0; b < 10; ++b) {
            const Box box = gen.box(b < 5 ? 0.05 : 0.5);
            const auto [range, p] = ie.evalAndPrune(t, box, PruneMode::Band, tau);
            EXPECT_LE(p.size(), prune(t, box, PruneMode::Exact).size());
            for (int k = 0; k < 30; ++k)
                expectBandEquivalent(s, p, range, tau, gen.pointIn(box), pe);
        }
    });
}

TEST(BandPrune, RepeatedPruningInNestedBoxesKeepsClasses) {
    // A division prunes the tape its parent pruned: the invariant must compose.
    forRandomSets(300, [](RandomSets& gen, const Set& s, double tau) {
        Tape p = Tape::compile(s);
        Box box = gen.box(0.8);
        IntervalEvaluator ie;
        PointEvaluator pe;
        for (int level = 0; level < 8; ++level) {
            const auto [range, next] = ie.evalAndPrune(p, box, PruneMode::Band, tau);
            EXPECT_LE(next.size(), p.size());
            p = next;
            for (int k = 0; k < 20; ++k)
                expectBandEquivalent(s, p, range, tau, gen.pointIn(box), pe);
            const Point c = gen.pointIn(box); // shrink the box around a point inside it
            Box inner;
            for (Dimension d : gen.dims()) {
                const Interval v = box[d];
                const double h = v.width() / 4;
                inner.set(d, Interval(std::max(v.lo(), c[d] - h), std::min(v.hi(), c[d] + h)));
            }
            box = inner;
        }
    });
}

TEST(BandPrune, DropsAMinOperandAboveTheBandAndAMaxOperandBelowIt) {
    // Over x ∈ [0, 1] with τ = 0.5: x + 0.6 ∈ [0.6, 1.6] is above the band, so min(x + 0.6,
    // 1 − x) is 1 − x wherever it is ≤ τ; Exact cannot drop either (their ranges overlap).
    const Dimension x = Dimension::named("x");
    const Box box{{x, {0, 1}}};
    const double tau = 0.5;
    const Set a = Set::flat({{x, 1.0}}, 0.6), b = Set::flat({{x, -1.0}}, 1.0);
    const Tape t = Tape::compile(a | b); // ∪ is min (negative is solid)
    EXPECT_EQ(prune(t, box, PruneMode::Exact).size(), t.size());
    EXPECT_EQ(prune(t, box, PruneMode::Band, tau).toSet(), b);
    // −x − 0.6 ∈ [−1.6, −0.6] is below the band: max(−x − 0.6, x − 0.5) → x − 0.5.
    const Set c = Set::flat({{x, -1.0}}, -0.6), d = Set::flat({{x, 1.0}}, -0.5);
    EXPECT_EQ(prune(Tape::compile(c & d), box, PruneMode::Band, tau).toSet(), d); // ∩ is max
}

TEST(BandPrune, KeepsOperandsThatReachTheBand) {
    // The one-sided-wrong rule (drop a min operand at lo > −τ rather than lo > τ) would drop
    // x − 0.2 ∈ [−0.2, 1.8] from min(x − 0.2, 1.4 − x) over x ∈ [0, 2] and turn x = 0 (value
    // −0.2, contact) into 1.4 (safe); likewise max(0.2 − x, x − 1.4) at hi < τ turns 0.2
    // (contact) into −1.4 (prohibited). Band must keep both operands of each. (Unit normals:
    // a sign-only flat is normalised when compiled.)
    const Dimension x = Dimension::named("x");
    const Box box{{x, {0, 2}}};
    const double tau = 0.5;
    const Set a = Set::flat({{x, 1.0}}, -0.2), b = Set::flat({{x, -1.0}}, 1.4);
    const Set c = Set::flat({{x, -1.0}}, 0.2), d = Set::flat({{x, 1.0}}, -1.4);
    PointEvaluator pe;
    for (const Set& s : {a | b, c & d}) { // min, max
        const Tape t = Tape::compile(s);
        const Tape p = prune(t, box, PruneMode::Band, tau);
        EXPECT_EQ(p.size(), t.size());
        for (double q : {0.0, 0.5, 1.0, 1.5, 2.0}) {
            const Point pt{{x, q}};
            EXPECT_EQ(classOf(evaluate(s, pt), tau), classOf(pe.eval(p, pt), tau)) << "x=" << q;
        }
    }
}

TEST(BandPrune, FoldsAClauseBeyondTheBandToItsBound) {
    // min(x + 2, 3.5 − x) over [0, 1] is wholly above τ = 0.5: the constant 2, its lower bound;
    // max(−x − 2, x − 3.5) wholly below −τ: the constant −2. Under arithmetic nothing folds
    // (only min/max/neg/abs carry a class), however far beyond the band.
    const Dimension x = Dimension::named("x");
    const Box box{{x, {0, 1}}};
    const Tape above =
        prune(Tape::compile(Set::flat({{x, 1.0}}, 2.0) | Set::flat({{x, -1.0}}, 3.5)), box,
              PruneMode::Band, 0.5);
    ASSERT_TRUE(above.isConstant());
    // The bound is outward-rounded: at most the least value 2, and within rounding of it.
    const double lowest = PointEvaluator(above).eval(Point{});
    EXPECT_LE(lowest, 2.0);
    EXPECT_NEAR(lowest, 2.0, 1e-12);
    const Tape below =
        prune(Tape::compile(Set::flat({{x, -1.0}}, -2.0) & Set::flat({{x, 1.0}}, -3.5)), box,
              PruneMode::Band, 0.5);
    ASSERT_TRUE(below.isConstant());
    const double highest = PointEvaluator(below).eval(Point{});
    EXPECT_GE(highest, -2.0);
    EXPECT_NEAR(highest, -2.0, 1e-12);
    const Set product = (Set::flat({{x, 1.0}}, 2.0) | Set::flat({{x, -1.0}}, 3.5)) * Set::var(x);
    const Tape kept = prune(Tape::compile(product), box, PruneMode::Band, 0.5);
    EXPECT_FALSE(kept.isConstant());
    PointEvaluator pe;
    for (double q : {0.0, 0.3, 1.0})
        EXPECT_EQ(pe.eval(kept, Point{{x, q}}), evaluate(product, Point{{x, q}}));
}

TEST(BandPrune, ExistingModesIgnoreTheTolerance) {
    // Exact and Membership stay what they were: the tolerance argument is Band's alone.
    forRandomSets(60, [](RandomSets& gen, const Set& s, double) {
        const Tape t = Tape::compile(s);
        for (int b = 0; b < 4; ++b) {
            const Box box = gen.box(0.3);
            for (PruneMode mode : {PruneMode::Exact, PruneMode::Membership})
                EXPECT_EQ(prune(t, box, mode, 0.3).toSet(), prune(t, box, mode).toSet());
        }
    });
}

TEST(BandPrune, RejectsANegativeOrNaNTolerance) {
    const Dimension x = Dimension::named("x");
    const Tape t = Tape::compile(Set::flat({{x, 1.0}}, 0.0) & Set::flat({{x, -1.0}}, 1.0));
    const Box box{{x, {0, 1}}};
    EXPECT_THROW(prune(t, box, PruneMode::Band, -1e-3), std::invalid_argument);
    EXPECT_THROW(prune(t, box, PruneMode::Band, std::nan("")), std::invalid_argument);
}

namespace {
/// A division of a 2-D box into quarters to a fixed depth that records its leaves' boxes,
/// ranges and pruned tapes.
struct BandLeaves {
    struct Region {
        Box box;
        int level = 0;
    };
    using Result = void;
    struct Leaf {
        Box box;
        Interval range;
        Tape tape;
    };
    Dimension x, y;
    int depth = 0;
    std::vector<Leaf> leaves;
    const Box& box(const Region& r) const { return r.box; }
    Examine examine(const Region&) const { return Examine::Prune; }
    void divide(const Division<BandLeaves>& d, Region& r, const Examination& e) {
        if (r.level >= depth) {
            leaves.push_back({r.box, e.range(), e.tape()});
            return;
        }
        const Interval u = r.box[x], v = r.box[y];
        for (int quarter = 0; quarter < 4; ++quarter) {
            Region child{{}, r.level + 1};
            child.box.set(x, quarter & 1 ? Interval(u.mid(), u.hi()) : Interval(u.lo(), u.mid()));
            child.box.set(y, quarter & 2 ? Interval(v.mid(), v.hi()) : Interval(v.lo(), v.mid()));
            d.descend(e.tape(), child);
        }
    }
};
} // namespace

TEST(BandPrune, DivisionSettingsCarryTheTolerance) {
    // A division in Band mode hands each region's tape, pruned with the settings' τ, to its
    // children: every leaf's range and tape keep the classes of the whole set.
    RandomSets gen(77, testDimensions(2));
    const Set s = gen.obstacles(60, 2, 0.12);
    const double tau = 0.02;
    BandLeaves policy{gen.dims()[0], gen.dims()[1], 5, {}};
    DivisionSettings settings;
    settings.mode = PruneMode::Band;
    settings.tolerance = tau;
    BandLeaves::Region root{Box{{gen.dims()[0], {-1, 1}}, {gen.dims()[1], {-1, 1}}}, 0};
    Division<BandLeaves>(policy, settings).descend(Tape::compile(s), root);
    ASSERT_EQ(policy.leaves.size(), 1024u);
    PointEvaluator pe;
    std::size_t shorter = 0;
    for (const auto& leaf : policy.leaves) {
        shorter += leaf.tape.size() < prune(Tape::compile(s), leaf.box).size();
        for (int k = 0; k < 10; ++k)
            expectBandEquivalent(s, leaf.tape, leaf.range, tau, gen.pointIn(leaf.box), pe);
    }
    EXPECT_GT(shorter, 0u) << "no leaf's tape was shorter than its Exact pruning";
}
