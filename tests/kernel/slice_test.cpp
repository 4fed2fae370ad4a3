// Slicing and substitution (thesis §3.4.9, §7.3, §8.3) against direct evaluation of the original.
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/slice.hpp"
#include "orienteer/kernel/sweep.hpp"
#include "util/random_csg.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace orienteer::kernel;
using orienteer::testing::RandomSetOptions;
using orienteer::testing::RandomSets;

namespace {

int sign(double v) {
    return (v > 0) - (v < 0);
}

/// Compares membership by sign, skipping points where the reference is within `margin` of its
/// surface (the two sides then differ only by rounding).
void expectSameSign(double reference, double value, double margin = 1e-9) {
    if (std::abs(reference) <= margin) return;
    EXPECT_EQ(sign(reference), sign(value)) << "reference " << reference << " got " << value;
}

bool dependsOn(const Set& s, Dimension d) {
    for (Dimension x : s.dimensions())
        if (x == d) return true;
    return false;
}

} // namespace

TEST(Slice, RandomCsgAgreesWithOriginalAtFixedValues) {
    RandomSets random(11);
    for (int trial = 0; trial < 60; ++trial) {
        const int n = random.integer(2, 6);
        const auto dims = orienteer::testing::dimensions("slice_d", n);
        RandomSetOptions options;
        options.flats = random.integer(3, 25);
        options.arithmetic = trial % 2 == 1;
        const Set s = random.set(dims, options);
        std::vector<Dimension> fixed;
        Point values;
        for (Dimension d : dims)
            if (random.uniform(0, 1) < 0.5) {
                fixed.push_back(d);
                values.set(d, random.uniform(-1, 1));
            }
        const Set sliced = slice(s, values, fixed);
        for (Dimension d : fixed)
            EXPECT_FALSE(dependsOn(sliced, d)) << d.name();

        // Slicing is substituting constants (one canonical result, same node).
        std::vector<std::pair<Dimension, Set>> constants;
        for (Dimension d : fixed)
            constants.emplace_back(d, Set::constant(values[d]));
        EXPECT_EQ(substitute(s, constants), sliced);

        for (int k = 0; k < 200; ++k) {
            Point p = random.point(dims);
            Point q = p;
            for (Dimension d : fixed)
                q.set(d, values[d]);
            // The sliced set ignores the fixed coordinates of p.
            expectSameSign(evaluate(s, q), evaluate(sliced, p));
        }
    }
}

TEST(Slice, FlatOverFixedAndFreeDimensionsIsRenormalised) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y"), z = Dimension::named("z");
    const Set f = Set::flat({{x, 1}, {y, 1}, {z, 1}}, 0.5);
    const Set sliced = slice(f, Point{{z, 0.3}});
    ASSERT_EQ(sliced.op(), Op::Flat);
    ASSERT_EQ(sliced.node()->terms().size(), 2u);
    EXPECT_NEAR(sliced.node()->terms()[0].coefficient, 1 / std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(sliced.node()->terms()[1].coefficient, 1 / std::sqrt(2.0), 1e-15);
    // x + y + 0.8 ≤ 0 in the slice: its potential is the distance within the (x, y) plane.
    EXPECT_NEAR(sliced.node()->value(), 0.8 / std::sqrt(2.0), 1e-15);

    const Set onlyFixed = slice(Set::flat({{z, 2}}, -0.2), Point{{z, 0.3}});
    ASSERT_TRUE(onlyFixed.isConstant());
    EXPECT_NEAR(onlyFixed.node()->value(), 0.2, 1e-15); // z − 0.1 at z = 0.3
}

TEST(Slice, ConstantsFoldAndBooleansWithConstantsSimplify) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y");
    const Set fx = Set::flat({{x, 1}}, -0.5); // x ≤ 0.5
    const Set fy = Set::flat({{y, 1}}, 0.0);  // y ≤ 0
    // Fixing y at -1 makes fy SOLID everywhere: the union is SOLID, the intersection is fx.
    EXPECT_TRUE(slice(fx | fy, Point{{y, -1.0}}).isConstant());
    EXPECT_LT(slice(fx | fy, Point{{y, -1.0}}).node()->value(), 0);
    EXPECT_EQ(slice(fx & fy, Point{{y, -1.0}}), fx);
    EXPECT_EQ(slice(fx & fy, Point{{y, 1.0}}).isConstant(), true);
}

TEST(Slice, ArithmeticKeepsPotentialExactly) {
    // Under + and · a flat's value matters, not just its sign: the slice must keep it.
    const Dimension x = Dimension::named("x"), y = Dimension::named("y");
    const Set f = Set::flat({{x, 0.6}, {y, 0.8}}, -0.1);
    const Set g = Set::flat({{x, -0.8}, {y, 0.6}}, 0.3);
    const Set s = f * f + abs(g) - Set::constant(0.25) + sin(f);
    RandomSets random(5);
    for (int k = 0; k < 100; ++k) {
        const double yv = random.uniform(-1, 1), xv = random.uniform(-1, 1);
        const Set sliced = slice(s, Point{{y, yv}});
        EXPECT_NEAR(evaluate(sliced, Point{{x, xv}}), evaluate(s, Point{{x, xv}, {y, yv}}), 1e-12);
    }
}

TEST(Slice, SharedSubTreesStayShared) {
    const auto dims = orienteer::testing::dimensions("share_d", 4);
    RandomSets random(3);
    RandomSetOptions options;
    options.flats = 40;
    const Set t = random.set(dims, options);
    const Set s = (t | random.flat(dims, options)) & (t | random.flat(dims, options));
    const Set sliced = slice(s, Point{{dims[3], 0.25}});
    const Set slicedT = slice(t, Point{{dims[3], 0.25}});
    // The slice of t is one node inside the slice of s: at most 2 flats and 3 booleans more.
    EXPECT_LE(sliced.nodeCount(), slicedT.nodeCount() + 5);
}

// Thesis Figures 3.6 / 3.7: the 6-D translational omnimodel of a sphere centred on the origin
// (box [-1, 1] in x, y, z, x', y', z'), sliced at (x': 1.8, y': 0.3, z': -0.4), is that sphere
// moved to the slice point; it has left the world box, so the sliced model is empty there.
TEST(Slice, ThesisFigure37TranslatedSphere) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y"), z = Dimension::named("z"),
                    xp = Dimension::named("x'"), yp = Dimension::named("y'"),
                    zp = Dimension::named("z'");
    const double r = 0.5;
    const Set sphere =
        pow(Set::var(x), 2) + pow(Set::var(y), 2) + pow(Set::var(z), 2) - Set::constant(r * r);
    const Set omni = sweepTranslate(sweepTranslate(sweepTranslate(sphere, x, xp), y, yp), z, zp);
    EXPECT_EQ(omni.dimensions().size(), 6u);
    const Point slicePoint{{xp, 1.8}, {yp, 0.3}, {zp, -0.4}};
    const Set sliced = slice(omni, slicePoint);
    EXPECT_EQ(sliced.dimensions(), (std::vector<Dimension>{x, y, z}));

    EXPECT_EQ(classify(sliced, Point{{x, 1.8}, {y, 0.3}, {z, -0.4}}), Membership::Solid);
    EXPECT_EQ(classify(sliced, Point{{x, 1.8 + 0.49}, {y, 0.3}, {z, -0.4}}), Membership::Solid);
    EXPECT_EQ(classify(sliced, Point{{x, 1.8 + 0.51}, {y, 0.3}, {z, -0.4}}), Membership::Air);
    const Box world{{x, {-1, 1}}, {y, {-1, 1}}, {z, {-1, 1}}};
    EXPECT_EQ(classify(sliced, world), Membership::Air);
    // At the slice point (0, 0, 0) the sphere is back in the world box.
    EXPECT_EQ(classify(slice(omni, Point{{xp, 0.0}, {yp, 0.0}, {zp, 0.0}}), world),
              Membership::Surface);
}

TEST(Substitute, RelativeAngleMatchesOriginalAtTheSum) {
    // θ ↦ θ1 + θ0 (thesis §8.3 step 4) on random sets rotated by θ.
    const Dimension x = Dimension::named("x"), y = Dimension::named("y"),
                    theta = Dimension::named("theta"), t0 = Dimension::named("theta0"),
                    t1 = Dimension::named("theta1");
    RandomSets random(21);
    for (int trial = 0; trial < 30; ++trial) {
        RandomSetOptions options;
        options.flats = random.integer(2, 20);
        options.arithmetic = trial % 3 == 0;
        const Set s = sweepRotatePlane(random.set({x, y, theta}, options), x, y, theta);
        const Set sub = substitute(s, theta, Set::var(t1) + Set::var(t0));
        EXPECT_FALSE(dependsOn(sub, theta));
        for (int k = 0; k < 100; ++k) {
            const double a = random.uniform(-3, 3), b = random.uniform(-3, 3);
            const double px = random.uniform(-1, 1), py = random.uniform(-1, 1);
            const double original = evaluate(s, Point{{x, px}, {y, py}, {theta, a + b}});
            const double got = evaluate(sub, Point{{x, px}, {y, py}, {t1, a}, {t0, b}});
            expectSameSign(original, got);
        }
    }
}

TEST(Substitute, AffineExpressionKeepsFlatsFlat) {
    const Dimension x = Dimension::named("x"), theta = Dimension::named("theta"),
                    t0 = Dimension::named("theta0"), t1 = Dimension::named("theta1");
    const Set f = Set::flat({{x, 0.6}, {theta, 0.8}}, 0.1);
    const Set sub = substitute(f, theta, Set::var(t1) + Set::var(t0));
    ASSERT_EQ(sub.op(), Op::Flat);
    EXPECT_EQ(sub.flatCount(), 1u);
    EXPECT_EQ(sub.dimensions(), (std::vector<Dimension>{x, t0, t1}));
    // θ ↦ −θ: negating a coordinate keeps the normal's length, so the flat is exact.
    const Set mirrored = substitute(f, theta, -Set::var(theta));
    ASSERT_EQ(mirrored.op(), Op::Flat);
    EXPECT_NEAR(evaluate(mirrored, Point{{x, 0.3}, {theta, 0.7}}),
                evaluate(f, Point{{x, 0.3}, {theta, -0.7}}), 1e-15);
}

TEST(Substitute, NonlinearExpressionUnderArithmeticIsExact) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y"), u = Dimension::named("u");
    const Set f = Set::flat({{x, 0.6}, {y, 0.8}}, -0.2);
    const Set s = f * Set::var(y) + cos(Set::var(y)); // value context throughout
    const Set expression = sin(Set::var(u)) * Set::constant(0.5) + Set::var(x);
    const Set sub = substitute(s, y, expression);
    RandomSets random(8);
    for (int k = 0; k < 100; ++k) {
        const double xv = random.uniform(-1, 1), uv = random.uniform(-3, 3);
        const double yv = 0.5 * std::sin(uv) + xv;
        EXPECT_NEAR(evaluate(sub, Point{{x, xv}, {u, uv}}), evaluate(s, Point{{x, xv}, {y, yv}}),
                    1e-12);
    }
}

TEST(Substitute, SimultaneousSubstitutionAndErrors) {
    const Dimension a = Dimension::named("theta0"), b = Dimension::named("theta1"),
                    c = Dimension::named("theta2");
    const Set s = sin(Set::var(b)) * cos(Set::var(c));
    // θ2 ↦ θ2 + θ1 + θ0 and θ1 ↦ θ1 + θ0 at once (thesis §8.3.2 step 5).
    const Set sub = substitute(
        s, {{c, Set::var(c) + Set::var(b) + Set::var(a)}, {b, Set::var(b) + Set::var(a)}});
    const Point p{{a, 0.3}, {b, -0.4}, {c, 1.1}};
    EXPECT_NEAR(evaluate(sub, p), std::sin(-0.1) * std::cos(1.0), 1e-15);
    try {
        (void)substitute(s, {{c, Set::var(a)}, {c, Set::var(b)}});
        FAIL() << "a dimension listed twice must be rejected";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("theta2"), std::string::npos) << e.what();
    }
}
