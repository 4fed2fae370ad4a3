#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/set.hpp"
#include "orienteer/kernel/set_composition.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <thread>

using namespace orienteer::kernel;

namespace {
Dimension X() {
    return Dimension::named("x");
}
Dimension Y() {
    return Dimension::named("y");
}
} // namespace

TEST(Dimension, SameNameSameDimensionAndFreshIsUnique) {
    EXPECT_EQ(Dimension::named("x"), Dimension::named("x"));
    EXPECT_NE(Dimension::named("x"), Dimension::named("y"));
    Dimension f1 = Dimension::fresh("t"), f2 = Dimension::fresh("t");
    EXPECT_NE(f1, f2);
    EXPECT_EQ(f1.name().rfind("t", 0), 0u);
    EXPECT_EQ(Dimension::named(f1.name()), f1);
    EXPECT_EQ(Dimension::fromIndex(f1.index()), f1);
    EXPECT_THROW(Dimension::fromIndex(Dimension::count() + 10), std::out_of_range);
}

TEST(Dimension, ConcurrentCreationGivesOneIndexPerName) {
    std::vector<std::thread> threads;
    std::vector<std::vector<std::uint32_t>> seen(4);
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (int i = 0; i < 200; ++i)
                seen[t].push_back(Dimension::named("concurrent" + std::to_string(i)).index());
        });
    for (auto& th : threads)
        th.join();
    for (int t = 1; t < 4; ++t)
        EXPECT_EQ(seen[t], seen[0]);
}

TEST(Set, FlatIsNormalisedToSignedDistance) {
    // 3x + 4y - 10 <= 0: distance from origin is 2 (inside, SOLID).
    Set h = Set::flat({{X(), 3.0}, {Y(), 4.0}}, -10.0);
    ASSERT_EQ(h.op(), Op::Flat);
    EXPECT_NEAR(h.node()->terms()[0].coefficient, 0.6, 1e-15);
    EXPECT_NEAR(h.node()->terms()[1].coefficient, 0.8, 1e-15);
    EXPECT_NEAR(h.node()->value(), -2.0, 1e-15);
    EXPECT_NEAR(evaluate(h, Point{}), -2.0, 1e-15);
    EXPECT_NEAR(evaluate(h, Point{{X(), 6.0}, {Y(), 8.0}}), 8.0, 1e-12);
    EXPECT_EQ(classify(h, Point{}), Membership::Solid);
}

TEST(Set, FlatDropsZeroTermsSortsAndMerges) {
    Set a = Set::flat({{Y(), 2.0}, {X(), 0.0}, {Y(), 2.0}}, 4.0);
    Set b = Set::flat({{Y(), 1.0}}, 1.0);
    EXPECT_EQ(a, b);
    ASSERT_EQ(a.node()->terms().size(), 1u);
    EXPECT_EQ(a.node()->terms()[0].dim, Y());
    EXPECT_THROW(Set::flat({{X(), 0.0}}, 1.0), std::invalid_argument);
    EXPECT_THROW(Set::flat({}, 1.0), std::invalid_argument);
}

TEST(Set, StructurallyEqualSetsArePointerEqual) {
    auto build = [] {
        Set a = Set::flat({{X(), 1.0}}, -1.0), b = Set::flat({{Y(), 1.0}}, -2.0);
        return (a & b) | (sin(Set::var(X())) * Set::constant(2.0) - b);
    };
    Set s1 = build(), s2 = build();
    EXPECT_EQ(s1, s2);
    EXPECT_EQ(s1.node().get(), s2.node().get());
    Set a = Set::flat({{X(), 1.0}}, 0.0), b = Set::flat({{Y(), 1.0}}, 0.0);
    EXPECT_EQ(a | b, b | a);
    EXPECT_EQ(a & b, b & a);
    EXPECT_EQ(a + b, b + a);
    EXPECT_NE(a - b, b - a);
}

TEST(Set, CheapSimplifications) {
    Set a = Set::flat({{X(), 1.0}}, 0.0);
    Set t = sin(Set::var(Y()));
    EXPECT_EQ(a | a, a);
    EXPECT_EQ(a & a, a);
    EXPECT_EQ(!!t, t);
    EXPECT_EQ(!!a, a);
    // §3.2.10: anything ∩ AIR is AIR, ∪ SOLID is SOLID, ∪ AIR and ∩ SOLID are itself.
    EXPECT_EQ(t & Set::none(), Set::none());
    EXPECT_EQ(t | Set::all(), Set::all());
    EXPECT_EQ(t | Set::none(), t);
    EXPECT_EQ(t & Set::all(), t);
    EXPECT_EQ(Set::constant(2) * Set::constant(3), Set::constant(6));
    EXPECT_EQ(sin(Set::constant(0.5)), Set::constant(std::sin(0.5)));
    // complement of a flat is a flat; adding a constant moves the offset (§3.2.4)
    EXPECT_EQ((!a).op(), Op::Flat);
    EXPECT_EQ(a + Set::constant(1.0), Set::flat({{X(), 1.0}}, 1.0));
    EXPECT_EQ(Set::unite({}), Set::none());
    EXPECT_EQ(Set::intersect({}), Set::all());
}

TEST(Set, CountsShareNodes) {
    Set a = Set::flat({{X(), 1.0}}, 0.0), b = Set::flat({{Y(), 1.0}}, 0.0);
    Set ab = a & b;
    Set s = (ab | Set::flat({{X(), 1.0}, {Y(), 1.0}}, 3.0)) & (ab * ab);
    // nodes: a, b, ab, flat3, (ab|flat3), ab*ab, root
    EXPECT_EQ(s.nodeCount(), 7u);
    EXPECT_EQ(s.flatCount(), 3u);
    EXPECT_EQ(s.dimensions(), (std::vector<Dimension>{X(), Y()}));
}

// Thesis §6.9: flats, primitives and max primitive contents of the expanded tree; a shared part
// counts once for every place it is used, unlike flatCount.
TEST(Set, CompositionCountsTheExpandedTreeAsTheThesisTables) {
    const Set p = Set::var(X()) * Set::var(X()) + Set::flat({{Y(), 1.0}}, 0.0); // 3 flats
    const Set q = Set::flat({{X(), 1.0}, {Y(), 1.0}}, 3.0);
    const Set s = (p & q) | p;
    EXPECT_EQ(s.flatCount(), 2u); // stored: the two Flat nodes (the var is shared)
    const SetComposition c = composition(s);
    EXPECT_EQ(c.flats, 7);      // p twice (3 each) and q
    EXPECT_EQ(c.primitives, 3); // p, q, p
    EXPECT_EQ(c.maxPrimitiveFlats, 3);
    const SetComposition one = composition(p);
    EXPECT_EQ(one.flats, 3);
    EXPECT_EQ(one.primitives, 1);
    // A complement of a boolean is a boolean: its children stay the primitives.
    const SetComposition neg = composition(-((p & q) | q));
    EXPECT_EQ(neg.primitives, 3);
    EXPECT_EQ(neg.flats, 5);
}

TEST(Set, OneHundredTwentyEightDimensions) {
    std::vector<Set> flats;
    Point p;
    for (int i = 0; i < 130; ++i) {
        Dimension d = Dimension::named("hd" + std::to_string(i));
        flats.push_back(Set::flat({{d, 1.0}}, -1.0)); // d <= 1
        p.set(d, i == 129 ? 3.0 : 0.0);
    }
    Set box = Set::intersect(flats);
    EXPECT_EQ(box.dimensions().size(), 130u);
    EXPECT_DOUBLE_EQ(evaluate(box, p), 2.0); // hd129 = 3 is 2 beyond its face
    p.set(Dimension::named("hd129"), 0.5);
    EXPECT_DOUBLE_EQ(evaluate(box, p), -0.5);
}

TEST(Set, DeepChainDoesNotOverflowTheStack) {
    Set s = Set::var(X());
    for (int i = 0; i < 200000; ++i)
        s = s + Set::var(Y());
    EXPECT_EQ(s.nodeCount(), 200002u);
    EXPECT_DOUBLE_EQ(evaluate(s, Point{{X(), 1.0}, {Y(), 1.0}}), 200001.0);
    s = Set(); // releasing the chain must not recurse per level
}

TEST(Set, HashConsingIsThreadSafe) {
    std::vector<std::thread> threads;
    std::vector<Set> results(4);
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            Set s = Set::none();
            for (int i = 0; i < 300; ++i)
                s = s | (Set::flat({{X(), 1.0}}, -i) & Set::flat({{Y(), 1.0}}, i * 0.5));
            results[t] = s;
        });
    for (auto& th : threads)
        th.join();
    for (int t = 1; t < 4; ++t)
        EXPECT_EQ(results[t], results[0]);
}

TEST(Evaluate, DerivativeOfArithmetic) {
    Set x = Set::var(X()), y = Set::var(Y());
    Set f = pow(x, 3) * sin(y) + x / y;
    Point p{{X(), 1.5}, {Y(), 0.7}};
    double dfdx = 3 * 1.5 * 1.5 * std::sin(0.7) + 1 / 0.7;
    double dfdy = std::pow(1.5, 3) * std::cos(0.7) - 1.5 / (0.7 * 0.7);
    EXPECT_NEAR(evaluate(derivative(f, X()), p), dfdx, 1e-12);
    EXPECT_NEAR(evaluate(derivative(f, Y()), p), dfdy, 1e-12);
    Set h = Set::flat({{X(), 3.0}, {Y(), 4.0}}, 1.0);
    EXPECT_EQ(derivative(h, Y()), Set::constant(0.8));
    try {
        derivative(h & x, X());
        FAIL() << "expected domain_error";
    } catch (const std::domain_error& e) {
        EXPECT_NE(std::string(e.what()).find("'max'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(derivative(abs(x), X()), std::domain_error);
}

TEST(Evaluate, ClassifyPointAndBox) {
    Set disc = pow(Set::var(X()), 2) + pow(Set::var(Y()), 2) - Set::constant(1.0);
    EXPECT_EQ(classify(disc, Point{}), Membership::Solid);
    EXPECT_EQ(classify(disc, Point{{X(), 2.0}}), Membership::Air);
    EXPECT_EQ(classify(disc, Point{{X(), 1.0}}, 1e-12), Membership::Surface);
    EXPECT_EQ(classify(disc, Box{{X(), {-0.5, 0.5}}, {Y(), {-0.5, 0.5}}}), Membership::Solid);
    EXPECT_EQ(classify(disc, Box{{X(), {2, 3}}, {Y(), {-0.5, 0.5}}}), Membership::Air);
    EXPECT_EQ(classify(disc, Box{{X(), {0, 3}}}), Membership::Surface);
}

TEST(PointBox, AbsentDimensionsReadZero) {
    Point p{{X(), 2.0}};
    EXPECT_EQ(p[Y()], 0.0);
    EXPECT_EQ(p.dimensions(), std::vector<Dimension>{X()});
    Box b{{Y(), {1, 3}}};
    EXPECT_EQ(b[X()], Interval(0.0));
    EXPECT_EQ(b.longestDimension(), Y());
    auto [lo, hi] = b.split(Y(), 2.5);
    EXPECT_EQ(lo[Y()], Interval(1, 2.5));
    EXPECT_EQ(hi[Y()], Interval(2.5, 3));
    EXPECT_TRUE(b.contains(Point{{Y(), 2.0}, {X(), 7.0}})); // only named dims are tested
    EXPECT_FALSE(b.contains(Point{{Y(), 4.0}}));
    EXPECT_EQ(b.centre()[Y()], 2.0);
    EXPECT_THROW(b.split(Y(), 5.0), std::invalid_argument);
}
