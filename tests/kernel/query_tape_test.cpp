// QueryTape and ShortCircuit (the C-space map query evaluators) against the kernel's point
// evaluator: a precise map's answer is the PointEvaluator value, so the query tape must give the
// same double bit for bit, on whole tapes and on tapes pruned to boxes, and the short-circuit
// classification must be the class of that value.
#include "kernel/random_sets.hpp"

#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/eval_point.hpp"
#include "orienteer/kernel/query_tape.hpp"
#include "orienteer/kernel/short_circuit.hpp"
#include "orienteer/kernel/tape.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

using namespace orienteer::kernel;
using orienteer::test::RandomSets;
using orienteer::test::testDimensions;

namespace {

std::uint64_t bits(double v) {
    return std::bit_cast<std::uint64_t>(v);
}

// The configuration array of p over dofs, and p restricted to them (other dimensions read 0).
std::vector<double> configuration(const Point& p, const std::vector<Dimension>& dofs) {
    std::vector<double> q;
    for (Dimension d : dofs)
        q.push_back(p[d]);
    return q;
}

int classOf(double v, double tolerance) {
    return std::abs(v) <= tolerance ? 1 : v < 0 ? 0 : 2;
}

} // namespace

TEST(QueryTape, BitIdenticalToPointEvaluatorOnRandomSets) {
    // csg() draws every operator (sin, cos, pow, ssqrt, sqrt, abs, division, arithmetic above
    // booleans) and constants on either side of binary operators (the immediate forms).
    std::size_t compared = 0;
    for (int i = 0; i < 200; ++i) {
        RandomSets gen(5000 + i, testDimensions(2 + i % 6));
        const Set s = i % 4 == 3 ? gen.obstacles(4, 2, 0.4) : gen.csg(7);
        SCOPED_TRACE("random set " + std::to_string(i));
        const Tape t = Tape::compile(s);
        const QueryTape qt(t, gen.dims());
        ASSERT_FALSE(qt.generic());
        PointEvaluator pe;
        std::vector<double> slots;
        for (int k = 0; k < 40; ++k) {
            const Point p = gen.point();
            const std::vector<double> q = configuration(p, gen.dims());
            const double expected = pe.eval(t, p), got = qt.eval(q.data(), slots);
            EXPECT_EQ(bits(got), bits(expected)) << got << " vs " << expected;
            ++compared;
        }
    }
    EXPECT_EQ(compared, 200u * 40u);
}

TEST(QueryTape, BitIdenticalWithConstantsOnEitherSide) {
    // Every binary operator with a constant left, right and on both sides (folded into the
    // query tape's immediate forms), over random sub-expressions.
    RandomSets gen(91, testDimensions(3));
    PointEvaluator pe;
    std::vector<double> slots;
    for (int i = 0; i < 60; ++i) {
        const Set x = gen.csg(4), c = Set::constant(gen.uniform(-2, 2));
        const std::vector<Set> forms{c + x, x + c, c - x, x - c, c * x, x * c,        c / x,
                                     x / c, c | x, x | c, c & x, x & c, pow(x, 3) - c};
        for (const Set& s : forms) {
            const Tape t = Tape::compile(s);
            const QueryTape qt(t, gen.dims());
            for (int k = 0; k < 10; ++k) {
                const Point p = gen.point();
                const std::vector<double> q = configuration(p, gen.dims());
                EXPECT_EQ(bits(qt.eval(q.data(), slots)), bits(pe.eval(t, p)));
            }
        }
    }
}

TEST(QueryTape, BitIdenticalOnTapesPrunedToBoxes) {
    // A precise map queries tapes pruned to boxes around recent configurations.
    for (int i = 0; i < 100; ++i) {
        RandomSets gen(6000 + i, testDimensions(3 + i % 4));
        const Set s = i % 2 ? gen.obstacles(8, 3, 0.3) : gen.csg(7);
        SCOPED_TRACE("random set " + std::to_string(i));
        const Tape full = Tape::compile(s);
        IntervalEvaluator ie;
        PointEvaluator pe;
        std::vector<double> slots;
        for (int b = 0; b < 5; ++b) {
            const Box box = gen.box(0.2);
            const Tape pruned = ie.evalAndPrune(full, box, PruneMode::Exact).second;
            const QueryTape qt(pruned, gen.dims());
            for (int k = 0; k < 10; ++k) {
                const Point p = gen.pointIn(box);
                const std::vector<double> q = configuration(p, gen.dims());
                EXPECT_EQ(bits(qt.eval(q.data(), slots)), bits(pe.eval(pruned, p)));
            }
        }
    }
}

TEST(QueryTape, DimensionsThatAreNotDofsReadZero) {
    RandomSets gen(77, testDimensions(4));
    const std::vector<Dimension> dofs(gen.dims().begin(), gen.dims().begin() + 2);
    for (int i = 0; i < 30; ++i) {
        const Tape t = Tape::compile(gen.csg(6));
        const QueryTape qt(t, dofs);
        PointEvaluator pe;
        std::vector<double> slots;
        for (int k = 0; k < 20; ++k) {
            Point p;
            for (Dimension d : dofs)
                p.set(d, gen.uniform(-1.5, 1.5)); // the other two dimensions unset: 0
            const std::vector<double> q = configuration(p, dofs);
            EXPECT_EQ(bits(qt.eval(q.data(), slots)), bits(pe.eval(t, p)));
        }
    }
}

TEST(QueryTape, ACoordinateOfMinusZeroStaysMinusZero) {
    const Dimension x = Dimension::named("qt_x");
    const Tape t = Tape::compile(Set::var(x));
    const std::vector<Dimension> dofs{x};
    const QueryTape qt(t, dofs);
    std::vector<double> slots;
    const double q = -0.0;
    EXPECT_EQ(bits(qt.eval(&q, slots)), bits(PointEvaluator(t).eval(Point{{x, -0.0}})));
    EXPECT_TRUE(std::signbit(qt.eval(&q, slots)));
}

TEST(ShortCircuit, ClassIsThatOfThePointEvaluatorValue) {
    const double tolerance = 1e-3;
    std::size_t decided = 0, total = 0; // of usable short circuits
    for (int i = 0; i < 120; ++i) {
        RandomSets gen(7000 + i, testDimensions(2 + i % 5));
        // Obstacle-like unions of intersections (the precise maps' shape) and general CSG.
        const Set s = i % 3 ? gen.obstacles(6, 2, 0.4) : gen.csg(7);
        SCOPED_TRACE("random set " + std::to_string(i));
        const Tape t = Tape::compile(s);
        const ShortCircuit sc(t, gen.dims(), tolerance);
        PointEvaluator pe;
        std::vector<double> slots;
        for (int k = 0; k < 40; ++k) {
            const Point p = gen.point(1.2);
            const std::vector<double> q = configuration(p, gen.dims());
            std::size_t executed = 0;
            const int c = sc.classify(q.data(), slots, &executed);
            if (!sc.usable()) {
                EXPECT_EQ(c, -1);
                continue;
            }
            ++total;
            EXPECT_LE(executed, sc.size());
            if (c < 0) continue; // undecided: the caller evaluates the whole tape
            ++decided;
            EXPECT_EQ(c, classOf(pe.eval(t, p), tolerance));
        }
    }
    // Most queries of min/max-rooted sets are decided by the skeleton.
    EXPECT_GT(decided, total / 2) << decided << " of " << total;
}

TEST(Dispatch, AnOpcodeThatIsNoOperatorThrowsNamingIt) {
    const Set x = Set::var(Dimension::named("qt_x"));
    try {
        (void)applyOp(Op::Flat, x, x, 0);
        FAIL() << "a leaf applied as an operator";
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find("flat"), std::string::npos) << e.what();
    }
    try {
        (void)applyOp(static_cast<Op>(200), x, x, 0);
        FAIL() << "an opcode outside the enum applied";
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find("200"), std::string::npos) << e.what();
    }
}
