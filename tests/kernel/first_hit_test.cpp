// First hit of a segment (thesis §9.6.1) against dense point sampling refined by bisection.
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/first_hit.hpp"
#include "orienteer/kernel/sweep.hpp"
#include "util/random_csg.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace orienteer::kernel;
using orienteer::testing::RandomSetOptions;
using orienteer::testing::RandomSets;

namespace {

Point along(const Point& a, const Point& b, const std::vector<Dimension>& dims, double t) {
    Point p;
    for (Dimension d : dims)
        p.set(d, a[d] + t * (b[d] - a[d]));
    return p;
}

/// A non-AIR parameter found by sampling `steps` + 1 points, refined by point bisection
/// between the last AIR sample and the first non-AIR one; nothing if every sample is AIR.
std::optional<double> denseHit(const Set& s, const Point& a, const Point& b,
                               const std::vector<Dimension>& dims, int steps) {
    double previous = 0;
    for (int i = 0; i <= steps; ++i) {
        const double t = double(i) / steps;
        if (evaluate(s, along(a, b, dims, t)) <= 0) {
            if (i == 0) return 0.0;
            double lo = previous, hi = t; // lo AIR, hi not
            for (int k = 0; k < 60; ++k) {
                const double mid = 0.5 * (lo + hi);
                (evaluate(s, along(a, b, dims, mid)) <= 0 ? hi : lo) = mid;
            }
            return hi;
        }
        previous = t;
    }
    return std::nullopt;
}

/// Returns the number of hits found.
int checkAgainstDense(const Set& s, const std::vector<Dimension>& dims, RandomSets& random,
                      int segments, int& earlier, int& unconfirmed) {
    int found = 0;
    const double tolerance = 1e-9;
    SegmentTracer tracer(s, {tolerance, 0.0});
    for (int k = 0; k < segments; ++k) {
        const Point a = random.point(dims, -1.5, 1.5), b = random.point(dims, -1.5, 1.5);
        const auto hit = tracer.firstHit(a, b);
        const auto reference = denseHit(s, a, b, dims, 400);
        if (!hit) {
            EXPECT_FALSE(reference) << "missed a hit at t = " << *reference;
            continue;
        }
        ++found;
        EXPECT_LE(hit->tLower, hit->t);
        if (hit->confirmed) {
            EXPECT_LE(hit->t - hit->tLower, 257 * tolerance);
        }
        // Everything before tLower is proven AIR: no sample there may be non-AIR.
        for (int i = 0; i < 200 && hit->tLower > 0; ++i) {
            const double t = hit->tLower * i / 200.0;
            EXPECT_GT(evaluate(s, along(a, b, dims, t)), 0.0) << "t = " << t;
        }
        if (hit->confirmed) {
            EXPECT_LE(evaluate(s, hit->point), 0.0);
            EXPECT_EQ(hit->membership,
                      evaluate(s, hit->point) < 0 ? Membership::Solid : Membership::Surface);
        } else {
            ++unconfirmed;
        }
        if (reference) {
            EXPECT_LE(hit->tLower, *reference + 1e-12);
            if (hit->t < *reference - 1e-6) {
                ++earlier; // a sliver the sampling jumped: it must be real
                EXPECT_TRUE(hit->confirmed);
            }
        } else {
            // Sampling saw nothing; a hit is then a sliver between samples, confirmed or a graze.
            ++earlier;
        }
    }
    return found;
}

} // namespace

TEST(FirstHit, RandomCsgAgreesWithDenseSampling) {
    RandomSets random(201);
    int earlier = 0, unconfirmed = 0, found = 0;
    for (int trial = 0; trial < 30; ++trial) {
        const auto dims = orienteer::testing::dimensions("hit_d", random.integer(2, 6));
        RandomSetOptions options;
        options.flats = random.integer(2, 30);
        options.arithmetic = trial % 3 == 2;
        const Set s = random.set(dims, options);
        found += checkAgainstDense(s, dims, random, 20, earlier, unconfirmed);
    }
    EXPECT_GT(found, 150); // most random segments do meet the set
    EXPECT_LE(unconfirmed, 3) << "interval bisection should resolve almost every hit";
    EXPECT_LE(earlier, 30);
}

TEST(FirstHit, SweptBodyInConfigurationSpace) {
    // A polygon turning and sliding: sin/cos intervals along a segment in (x, y, θ, q).
    const Dimension x = Dimension::named("x"), y = Dimension::named("y"),
                    th = Dimension::named("theta"), q = Dimension::named("qx");
    RandomSets random(211);
    int earlier = 0, unconfirmed = 0, found = 0;
    for (int trial = 0; trial < 10; ++trial) {
        RandomSetOptions options;
        options.flats = random.integer(3, 12);
        const Set body = random.set({x, y}, options);
        const Set omni = sweepTranslate(sweepRotatePlane(body, x, y, th), x, q);
        found += checkAgainstDense(omni, {x, y, th, q}, random, 20, earlier, unconfirmed);
    }
    EXPECT_GT(found, 50);
    EXPECT_LE(unconfirmed, 3);
}

TEST(FirstHit, FindsAThinSlabThatSteppingJumps) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y"), z = Dimension::named("z");
    const double width = 1e-6, s3 = std::sqrt(3.0);
    // 0.2 ≤ n·p ≤ 0.2 + 1e-6 with n = (1,1,1)/√3, plus an unrelated box far from the segment.
    const Set slab = Set::flat({{x, -1}, {y, -1}, {z, -1}}, 0.2 * s3) &
                     Set::flat({{x, 1}, {y, 1}, {z, 1}}, -(0.2 + width) * s3);
    const Set far = Set::flat({{x, 1}}, -5) & Set::flat({{y, 1}}, 3);
    const Set s = slab | far;
    const Point a{{x, -1}, {y, -1}, {z, -1}}, b{{x, 1}, {y, 1}, {z, 1}};
    // n·p(t) = −√3 + 2√3 t, so the slab starts at t* = (0.2 + √3) / (2√3).
    const double tStar = (0.2 + s3) / (2 * s3);

    int sampledNonAir = 0;
    for (int i = 0; i <= 1000; ++i)
        sampledNonAir += evaluate(s, along(a, b, {x, y, z}, i / 1000.0)) <= 0;
    EXPECT_EQ(sampledNonAir, 0) << "1000 steps should jump the slab (that is the point)";

    const auto hit = firstHit(s, a, b, 1e-12);
    ASSERT_TRUE(hit);
    EXPECT_TRUE(hit->confirmed);
    EXPECT_NEAR(hit->t, tStar, 1e-11);
    EXPECT_LE(hit->tLower, tStar);
    EXPECT_EQ(hit->membership, Membership::Solid);
}

TEST(FirstHit, StartInsideMissAndSurfaceTolerance) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y");
    const Set square = Set::intersect(
        std::vector<Set>{Set::flat({{x, -1}}, -1), Set::flat({{x, 1}}, -1),
                         Set::flat({{y, -1}}, -1), Set::flat({{y, 1}}, -1)}); // [-1, 1]²

    const auto inside = firstHit(square, Point{{x, 0}, {y, 0}}, Point{{x, 3}, {y, 0}});
    ASSERT_TRUE(inside);
    EXPECT_EQ(inside->t, 0.0);
    EXPECT_EQ(inside->membership, Membership::Solid);

    const auto entering = firstHit(square, Point{{x, -3}, {y, 0.5}}, Point{{x, 3}, {y, 0.5}});
    ASSERT_TRUE(entering);
    EXPECT_NEAR(entering->t, 2.0 / 6.0, 1e-9);

    // Passing 0.01 above the top face: AIR at zero tolerance, a hit at tolerance 0.02.
    const Point a{{x, -3}, {y, 1.01}}, b{{x, 3}, {y, 1.01}};
    EXPECT_FALSE(firstHit(square, a, b));
    FirstHitOptions loose;
    loose.surfaceTolerance = 0.02;
    const auto graze = firstHit(square, a, b, loose);
    ASSERT_TRUE(graze);
    EXPECT_EQ(graze->membership, Membership::Surface);
    EXPECT_NEAR(graze->t, 1.98 / 6.0, 1e-9); // where the potential falls to 0.02 (x = −1.02)

    EXPECT_THROW((void)firstHit(square, a, b, 0.0), std::invalid_argument);
    EXPECT_THROW((void)firstHit(square, a, Point{{x, NAN}, {y, 0}}), std::invalid_argument);
    // A zero-length segment is a point test.
    EXPECT_FALSE(firstHit(square, a, a));
    ASSERT_TRUE(firstHit(square, Point{{x, 0.5}}, Point{{x, 0.5}}));
    FirstHitOptions bad;
    bad.surfaceTolerance = -1;
    EXPECT_THROW((void)firstHit(square, a, b, bad), std::invalid_argument);
}

TEST(FirstHit, ExitIsTheFirstHitOfTheComplement) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y");
    const Set disc = pow(Set::var(x), 2) + pow(Set::var(y), 2) - Set::constant(1.0);
    const Point a{{x, -2}, {y, 0.6}}, b{{x, 2}, {y, 0.6}};
    const auto entry = firstHit(disc, a, b, 1e-12);
    ASSERT_TRUE(entry);
    EXPECT_NEAR(entry->t, (2 - 0.8) / 4, 1e-11); // x = −0.8
    const auto exit = firstHit(!disc, entry->point, b, 1e-12);
    ASSERT_TRUE(exit);
    EXPECT_NEAR(exit->point[x], 0.8, 1e-10);
}

TEST(FirstHit, ATracerOverACompiledTapeWithOptionsPerQueryAnswersAsFirstHitDoes) {
    // The planner's use: one tracer over a tape compiled once, each query with its own
    // tolerances; every answer must be firstHit's own on the set.
    RandomSets random(223);
    int hits = 0;
    for (int trial = 0; trial < 10; ++trial) {
        const auto dims = orienteer::testing::dimensions("tape_d", random.integer(2, 4));
        RandomSetOptions options;
        options.flats = random.integer(3, 20);
        const Set s = random.set(dims, options);
        SegmentTracer tracer(Tape::compile(s));
        for (int k = 0; k < 20; ++k) {
            const Point a = random.point(dims, -1.5, 1.5), b = random.point(dims, -1.5, 1.5);
            const FirstHitOptions o{k % 2 ? 1e-6 : 1e-9, k % 3 ? 0.0 : 1e-3};
            const auto mine = tracer.firstHit(a, b, o), theirs = firstHit(s, a, b, o);
            ASSERT_EQ(mine.has_value(), theirs.has_value());
            if (!mine) continue;
            ++hits;
            EXPECT_EQ(mine->t, theirs->t);
            EXPECT_EQ(mine->tLower, theirs->tLower);
            EXPECT_EQ(mine->membership, theirs->membership);
        }
    }
    EXPECT_GT(hits, 50); // most random segments meet the set
    SegmentTracer tracer(Tape::compile(Set::constant(1)));
    EXPECT_THROW(tracer.firstHit(Point{}, Point{}, {0.0, 0.0}), std::invalid_argument);
}
