// First hit along a line on a tape (line_hit.hpp) against kernel::firstHit on the same set
// (first_hit.hpp), and against point evaluation: both searches bound the first non-AIR parameter
// t* from below (tLower, everything before proven AIR) and above (a confirmed t), so two
// confirmed answers are within their bounds' width of each other.
#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/first_hit.hpp"
#include "orienteer/kernel/line_hit.hpp"
#include "orienteer/kernel/prune.hpp"
#include "orienteer/kernel/sweep.hpp"
#include "util/random_csg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace orienteer::kernel;
using orienteer::testing::RandomSetOptions;
using orienteer::testing::RandomSets;

namespace {

struct Tally {
    int hits = 0, misses = 0, unconfirmed = 0;
};

/// Random segments through s: the line tracer on s's tape (plus `offset`) against firstHit on
/// s + offset.
void compare(const Set& s, const std::vector<Dimension>& dims, RandomSets& random, int segments,
             double surface, double offset, Tally& tally) {
    const double tolerance = 1e-7;
    const FirstHitOptions options{tolerance, surface};
    const Tape tape = Tape::compile(s);
    const Set shifted = offset == 0 ? s : s + Set::constant(offset);
    SegmentTracer reference(shifted, options);
    LineTracer line;
    for (int k = 0; k < segments; ++k) {
        const Point a = random.point(dims, -1.5, 1.5), b = random.point(dims, -1.5, 1.5);
        std::vector<double> origin, direction;
        for (Dimension d : tape.inputs()) {
            origin.push_back(a[d]);
            direction.push_back(b[d] - a[d]);
        }
        const auto got = line.firstHit(tape, origin, direction, options, offset);
        const auto want = reference.firstHit(a, b);
        auto at = [&](double t) {
            Point p;
            for (Dimension d : dims)
                p.set(d, a[d] + t * (b[d] - a[d]));
            return evaluate(shifted, p);
        };
        if (!got || !want) {
            // One proves the whole segment AIR: the other may at most report an unconfirmed graze.
            if (got) {
                EXPECT_FALSE(got->confirmed) << "a confirmed hit firstHit proved AIR";
            }
            if (want) {
                EXPECT_FALSE(want->confirmed) << "missed a confirmed hit at " << want->t;
            }
            tally.misses += !got && !want;
            tally.unconfirmed += (got && !got->confirmed) || (want && !want->confirmed);
            continue;
        }
        ++tally.hits;
        EXPECT_LE(got->tLower, got->t);
        for (int i = 0; i < 100 && got->tLower > 0; ++i)
            EXPECT_GT(at(got->tLower * i / 100.0), surface) << "before tLower must be AIR";
        if (!got->confirmed || !want->confirmed) {
            ++tally.unconfirmed;
            continue;
        }
        EXPECT_LE(at(got->t), surface * (1 + 1e-12) + 1e-12);
        EXPECT_NEAR(got->t, want->t, 258 * tolerance);
        EXPECT_LE(got->tLower, want->t + 1e-12);
        EXPECT_LE(want->tLower, got->t + 1e-12);
        EXPECT_EQ(got->membership, at(got->t) < -surface ? Membership::Solid : Membership::Surface);
    }
}

} // namespace

TEST(LineHit, RandomCsgAgreesWithFirstHitOnTheSet) {
    RandomSets random(401);
    Tally tally;
    for (int trial = 0; trial < 30; ++trial) {
        const auto dims = orienteer::testing::dimensions("line_d", random.integer(2, 6));
        RandomSetOptions options;
        options.flats = random.integer(2, 30);
        options.arithmetic = trial % 3 == 2;
        const Set s = random.set(dims, options);
        compare(s, dims, random, 20, trial % 2 ? 1e-3 : 0.0, trial % 4 == 1 ? 0.05 : 0.0, tally);
    }
    EXPECT_GT(tally.hits, 150); // most random segments do meet the set
    EXPECT_GT(tally.misses, 5); // and some do not
    EXPECT_LE(tally.unconfirmed, 6);
}

TEST(LineHit, SweptBodyInConfigurationSpaceAgreesWithFirstHit) {
    // sin/cos of a turning DOF along the line: interval arithmetic over u, not only affine leaves.
    const Dimension x = Dimension::named("x"), y = Dimension::named("y"),
                    th = Dimension::named("theta"), q = Dimension::named("qx");
    RandomSets random(409);
    Tally tally;
    for (int trial = 0; trial < 10; ++trial) {
        RandomSetOptions options;
        options.flats = random.integer(3, 12);
        const Set body = random.set({x, y}, options);
        const Set omni = sweepTranslate(sweepRotatePlane(body, x, y, th), x, q);
        compare(omni, {x, y, th, q}, random, 20, 1e-4, 0.0, tally);
    }
    EXPECT_GT(tally.hits, 50);
    EXPECT_LE(tally.unconfirmed, 3);
}

TEST(LineHit, ALineSlidingAlongAFaceIsNotAHit) {
    // The face x + y = 1 as a difference of two flats: along the line x + y stays 1 + ε, so the
    // sum is a constant over u once its parts are summed, and the line is AIR all along.
    const Dimension x = Dimension::named("x"), y = Dimension::named("y");
    const Set s = (Set::var(x) + Set::var(y)) - Set::constant(1.0);
    const Tape tape = Tape::compile(s);
    LineTracer line;
    std::vector<double> origin, direction;
    for (Dimension d : tape.inputs()) {
        origin.push_back(d == x ? 1e-6 : 1.0);
        direction.push_back(d == x ? 1.0 : -1.0);
    }
    EXPECT_FALSE(line.firstHit(tape, origin, direction, {1e-9, 0.0}));
    // Tilted by 1e-6 per unit of u, it meets the face exactly where point evaluation says.
    for (std::size_t r = 0; r < direction.size(); ++r)
        if (tape.inputs()[r] == y) direction[r] = -1.0 - 2e-6;
    const auto hit = line.firstHit(tape, origin, direction, {1e-9, 0.0});
    ASSERT_TRUE(hit);
    EXPECT_TRUE(hit->confirmed);
    EXPECT_NEAR(hit->t, 0.5, 1e-6);
}

TEST(LineHit, PiecesGiveTheWholeLinesHit) {
    // firstHit over pieces (a drive's chord through cells, mapmakers/src/motion/drive.cpp): the
    // line's dyadic pieces whose box range is above the surface left out, each other one read off
    // the tape pruned to its box. The search must be the whole line's: the same hit, bit for bit.
    RandomSets random(433);
    const double tolerance = 1e-7, surface = 1e-4;
    const FirstHitOptions options{tolerance, surface};
    LineTracer whole, pieced;
    IntervalEvaluator evaluator;
    int leftOut = 0, pruned = 0, hits = 0, misses = 0;
    for (int trial = 0; trial < 30; ++trial) {
        const auto dims = orienteer::testing::dimensions("piece_d", random.integer(2, 4));
        RandomSetOptions setOptions;
        setOptions.flats = random.integer(4, 30);
        setOptions.arithmetic = trial % 3 == 2;
        const Tape tape = Tape::compile(random.set(dims, setOptions));
        for (int k = 0; k < 20; ++k) {
            const Point a = random.point(dims, -1.5, 1.5), b = random.point(dims, -1.5, 1.5);
            auto line = [&](const Tape& t, std::vector<double>& origin,
                            std::vector<double>& direction) {
                origin.clear(), direction.clear();
                for (Dimension d : t.inputs()) {
                    origin.push_back(a[d]);
                    direction.push_back(b[d] - a[d]);
                }
            };
            std::vector<double> origin, direction;
            line(tape, origin, direction);
            const auto want = whole.firstHit(tape, origin, direction, options);
            // Eight pieces, or the first half's four and the second half as one.
            std::vector<std::pair<unsigned, std::uint64_t>> parts;
            for (std::uint64_t i = 0; i < (k % 2 ? 4u : 8u); ++i)
                parts.push_back({3, i});
            if (k % 2) parts.push_back({1, 1});
            std::vector<LinePiece> pieces;
            for (const auto& [depth, index] : parts) {
                const double width = std::ldexp(1.0, -static_cast<int>(depth));
                const double u0 = double(index) * width, u1 = u0 + width;
                Box box;
                for (Dimension d : dims) {
                    const double p = a[d] + u0 * (b[d] - a[d]), q = a[d] + u1 * (b[d] - a[d]);
                    box.set(d, Interval(std::min(p, q) - 1e-12, std::max(p, q) + 1e-12));
                }
                auto [range, cut] = evaluator.evalAndPrune(tape, box, PruneMode::Exact);
                if (range.lo() > surface + 1e-9) {
                    ++leftOut;
                    continue;
                }
                pruned += cut.size() < tape.size();
                LinePiece piece{depth, index, cut, {}, {}};
                line(cut, piece.origin, piece.direction);
                pieces.push_back(std::move(piece));
            }
            const auto got = pieced.firstHit(pieces, options);
            ASSERT_EQ(got.has_value(), want.has_value()) << "trial " << trial << " line " << k;
            if (!want) {
                ++misses;
                continue;
            }
            ++hits;
            EXPECT_EQ(got->t, want->t);
            EXPECT_EQ(got->tLower, want->tLower);
            EXPECT_EQ(got->confirmed, want->confirmed);
            EXPECT_EQ(got->membership, want->membership);
            // `point` names the hit piece's tape inputs (a pruned tape may read fewer).
            for (Dimension d : got->point.dimensions())
                EXPECT_EQ(got->point[d], want->point[d]);
        }
    }
    EXPECT_GT(hits, 150);
    EXPECT_GT(misses, 5);
    EXPECT_GT(leftOut, 300); // pieces proven clear were left out
    EXPECT_GT(pruned, 300);  // and the others read off shorter tapes
}

TEST(LineHit, RejectsSizesThatDoNotMatchTheTape) {
    const Dimension x = Dimension::named("x");
    const Tape tape = Tape::compile(Set::var(x));
    LineTracer line;
    const std::vector<double> one{0.0}, two{0.0, 1.0};
    EXPECT_THROW(line.firstHit(tape, two, two, {}), std::invalid_argument);
    EXPECT_THROW(line.firstHit(tape, one, one, {0.0, 0.0}), std::invalid_argument);
}
