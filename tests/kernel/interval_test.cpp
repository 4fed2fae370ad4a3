#include "orienteer/kernel/interval.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace orienteer::kernel;

namespace {
constexpr double pi = std::numbers::pi;

// Sample f over [lo, hi] densely (and at the ends) and check every value is in r.
template <class F> void expectContainsSamples(const Interval& r, double lo, double hi, F f) {
    for (int i = 0; i <= 2000; ++i) {
        double x = lo + (hi - lo) * i / 2000.0;
        double v = f(x);
        EXPECT_TRUE(r.contains(v)) << "f(" << x << ") = " << v << " not in " << r;
    }
}
} // namespace

TEST(Interval, ArithmeticRoundsOutward) {
    Interval tenth(0.1);
    Interval s = tenth + tenth + tenth;
    EXPECT_TRUE(s.contains(0.30000000000000004));
    EXPECT_LT(s.lo(), 0.3 + 1e-16);
    EXPECT_GT(s.width(), 0.0); // 0.1 + 0.1 + 0.1 is not exact, so the bounds must differ
    Interval p = Interval(1.0 / 3) * Interval(3.0);
    EXPECT_TRUE(p.contains(1.0));
    Interval d = Interval(2, 3) - Interval(1, 5);
    EXPECT_LE(d.lo(), -3.0);
    EXPECT_GE(d.hi(), 2.0);
    EXPECT_GT(d.lo(), -3.0000001);
}

TEST(Interval, MultiplicationSigns) {
    Interval r = Interval(-2, 3) * Interval(-5, 4);
    EXPECT_LE(r.lo(), -15);
    EXPECT_GE(r.hi(), 12);
    EXPECT_GT(r.lo(), -15.0001);
    Interval z = Interval(0, 0) * Interval::entire();
    EXPECT_FALSE(z.isEmpty());
    EXPECT_TRUE(z.contains(0));
    EXPECT_LT(z.width(), 1e-300); // 0 times anything finite is 0
}

TEST(Interval, DivisionByIntervalContainingZeroIsEntire) {
    EXPECT_EQ(Interval(1, 2) / Interval(-1, 1), Interval::entire());
    EXPECT_EQ(Interval(1, 2) / Interval(0, 1), Interval::entire());
    EXPECT_EQ(Interval(1, 2) / Interval(0.0), Interval::entire());
    Interval q = Interval(1, 2) / Interval(4, 8);
    EXPECT_TRUE(q.contains(0.125));
    EXPECT_TRUE(q.contains(0.5));
    EXPECT_LT(q.hi(), 0.5000001);
}

TEST(Interval, EmptyPropagates) {
    Interval e = Interval::empty();
    EXPECT_TRUE(e.isEmpty());
    EXPECT_FALSE(e.contains(0));
    EXPECT_TRUE((e + Interval(1)).isEmpty());
    EXPECT_TRUE(sin(e).isEmpty());
    EXPECT_EQ(hull(e, Interval(1, 2)), Interval(1, 2));
    EXPECT_TRUE(sqrt(Interval(-3, -1)).isEmpty());
    EXPECT_THROW(Interval(2, 1), std::invalid_argument);
}

TEST(Interval, SinCosAcrossQuadrants) {
    // Contains a maximum of sin at pi/2 but no minimum.
    Interval r = sin(Interval(0.1, 2.0));
    EXPECT_EQ(r.hi(), 1.0);
    EXPECT_LT(r.lo(), std::sin(0.1));
    EXPECT_GT(r.lo(), std::sin(0.1) - 1e-15);
    expectContainsSamples(r, 0.1, 2.0, [](double x) { return std::sin(x); });
    // Across 3pi/2: minimum -1.
    EXPECT_EQ(sin(Interval(4.0, 5.0)).lo(), -1.0);
    // Inside a monotone piece: tight.
    Interval m = sin(Interval(-1.0, 1.0));
    EXPECT_NEAR(m.lo(), std::sin(-1.0), 1e-15);
    EXPECT_NEAR(m.hi(), std::sin(1.0), 1e-15);
    // Wide intervals.
    EXPECT_EQ(sin(Interval(0, 7)), Interval(-1, 1));
    EXPECT_EQ(cos(Interval(-100, 100)), Interval(-1, 1));
    EXPECT_EQ(cos(Interval::entire()), Interval(-1, 1));
    // cos maximum at 2kpi, minimum at pi.
    Interval c = cos(Interval(-0.5, 0.5));
    EXPECT_EQ(c.hi(), 1.0);
    EXPECT_NEAR(c.lo(), std::cos(0.5), 1e-15);
    EXPECT_EQ(cos(Interval(3, 3.2)).lo(), -1.0);
    // Large arguments far from zero, random narrow intervals.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> centre(-1000, 1000), width(0, 3);
    for (int i = 0; i < 300; ++i) {
        double lo = centre(rng), hi = lo + width(rng);
        expectContainsSamples(sin(Interval(lo, hi)), lo, hi, [](double x) { return std::sin(x); });
        expectContainsSamples(cos(Interval(lo, hi)), lo, hi, [](double x) { return std::cos(x); });
    }
    // Exactly at an extremum's neighbourhood.
    EXPECT_EQ(sin(Interval(pi / 2, pi / 2)).hi(), 1.0);
}

TEST(Interval, PowEvenAndOddWithNegativeIntervals) {
    Interval e = pow(Interval(-3, 2), 2);
    EXPECT_EQ(e.lo(), 0.0);
    EXPECT_GE(e.hi(), 9.0);
    EXPECT_LT(e.hi(), 9.000001);
    Interval en = pow(Interval(-3, -2), 4);
    EXPECT_LE(en.lo(), 16.0);
    EXPECT_GE(en.hi(), 81.0);
    EXPECT_GT(en.lo(), 15.9999);
    Interval o = pow(Interval(-3, 2), 3);
    EXPECT_LE(o.lo(), -27.0);
    EXPECT_GE(o.hi(), 8.0);
    EXPECT_GT(o.lo(), -27.0001);
    EXPECT_EQ(pow(Interval(-3, 2), 0), Interval(1.0));
    expectContainsSamples(pow(Interval(-1.3, 0.7), 7), -1.3, 0.7,
                          [](double x) { return std::pow(x, 7); });
}

TEST(Interval, SqrtAndSignedSqrt) {
    Interval s = sqrt(Interval(-4, 4));
    EXPECT_EQ(s.lo(), 0.0);
    EXPECT_GE(s.hi(), 2.0);
    Interval ss = ssqrt(Interval(-4, 9));
    EXPECT_LE(ss.lo(), -2.0);
    EXPECT_GE(ss.hi(), 3.0);
    EXPECT_GT(ss.lo(), -2.000001);
    expectContainsSamples(ssqrt(Interval(-2, 3)), -2, 3,
                          [](double x) { return x < 0 ? -std::sqrt(-x) : std::sqrt(x); });
}

TEST(Interval, AbsMinMaxHull) {
    EXPECT_EQ(abs(Interval(-3, 2)), Interval(0, 3));
    EXPECT_EQ(abs(Interval(-3, -2)), Interval(2, 3));
    EXPECT_EQ(min(Interval(0, 5), Interval(1, 2)), Interval(0, 2));
    EXPECT_EQ(max(Interval(0, 5), Interval(1, 2)), Interval(1, 5));
    EXPECT_EQ(hull(Interval(0, 1), Interval(3, 4)), Interval(0, 4));
    EXPECT_EQ(Interval(2, 4).mid(), 3.0);
    EXPECT_EQ(Interval::entire().mid(), 0.0);
}
