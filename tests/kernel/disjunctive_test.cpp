// Disjunctive form (thesis §6.7): union of products of primitives, equal to the original.
#include "orienteer/kernel/disjunctive.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "util/random_csg.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace orienteer::kernel;
using orienteer::testing::RandomSetOptions;
using orienteer::testing::RandomSets;

namespace {

int sign(double v) {
    return (v > 0) - (v < 0);
}

bool isBoolean(Op op) {
    return op == Op::Min || op == Op::Max;
}

} // namespace

TEST(Disjunctive, RandomCsgEqualsOriginalAtRandomPoints) {
    RandomSets random(101);
    for (int trial = 0; trial < 60; ++trial) {
        const auto dims = orienteer::testing::dimensions("dnf_d", random.integer(2, 6));
        RandomSetOptions options;
        options.flats = random.integer(1, 9);
        options.arithmetic = trial % 3 == 0;
        const Set s = random.set(dims, options);
        const DisjunctiveForm form = disjunctiveForm(s);
        for (const auto& product : form)
            for (const Set& primitive : product) {
                EXPECT_FALSE(isBoolean(primitive.op()));
                // Complements reach the primitives: no negated boolean survives.
                if (primitive.op() == Op::Neg) {
                    EXPECT_FALSE(isBoolean(primitive.node()->a()->op()));
                }
            }
        const Set rebuilt = fromDisjunctive(form);
        for (int k = 0; k < 300; ++k) {
            const Point p = random.point(dims);
            const double original = evaluate(s, p);
            // Min/max distribute exactly; only absorbed constants could change the value.
            if (std::abs(original) > 1e-12) {
                EXPECT_EQ(sign(evaluate(rebuilt, p)), sign(original));
            }
            // Membership by the products themselves: inside iff inside one product.
            bool inside = false;
            for (const auto& product : form) {
                bool all = true;
                for (const Set& primitive : product)
                    all = all && evaluate(primitive, p) < 0;
                inside = inside || all;
            }
            if (std::abs(original) > 1e-12) {
                EXPECT_EQ(inside, original < 0);
            }
        }
    }
}

TEST(Disjunctive, PolygonWithNotchIsTwoConvexProducts) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y");
    // [0,2]² minus the corner square [1,2]²: an L-shaped polygon.
    const Set square =
        Set::intersect(std::vector<Set>{Set::flat({{x, -1}}, 0), Set::flat({{x, 1}}, -2),
                                        Set::flat({{y, -1}}, 0), Set::flat({{y, 1}}, -2)});
    const Set corner = Set::flat({{x, -1}}, 1) & Set::flat({{y, -1}}, 1);
    const DisjunctiveForm form = disjunctiveForm(difference(square, corner));
    ASSERT_EQ(form.size(), 2u); // square ∩ x < 1, square ∩ y < 1
    for (const auto& product : form) {
        EXPECT_EQ(product.size(), 5u);
        for (const Set& primitive : product)
            EXPECT_EQ(primitive.op(), Op::Flat);
    }
    EXPECT_EQ(classify(fromDisjunctive(form), Point{{x, 0.5}, {y, 1.5}}), Membership::Solid);
    EXPECT_EQ(classify(fromDisjunctive(form), Point{{x, 1.5}, {y, 1.5}}), Membership::Air);
}

TEST(Disjunctive, IntersectionOfUnionsMultipliesOutAndLimitStopsIt) {
    const auto dims = orienteer::testing::dimensions("dnf_k", 3);
    RandomSets random(103);
    std::vector<Set> unions;
    const int k = 10;
    for (int i = 0; i < k; ++i)
        unions.push_back(random.flat(dims, {}) | random.flat(dims, {}));
    const Set s = Set::intersect(unions);
    const DisjunctiveForm form = disjunctiveForm(s);
    EXPECT_EQ(form.size(), 1u << k); // 2^K products of K primitives each (Rossignac)
    for (const auto& product : form)
        EXPECT_EQ(product.size(), std::size_t(k));
    try {
        (void)disjunctiveForm(s, 100);
        FAIL() << "the limit must stop the blow-up";
    } catch (const std::length_error& e) {
        EXPECT_NE(std::string(e.what()).find("more than 100 products"), std::string::npos)
            << e.what();
    }
}

TEST(Disjunctive, ConstantsAreAbsorbedAndDuplicatesRemoved) {
    const Dimension x = Dimension::named("x");
    const Set f = Set::flat({{x, 1}}, -0.5);
    const Set g = Set::flat({{x, -1}}, -0.5);
    EXPECT_TRUE(disjunctiveForm(Set::none()).empty());
    ASSERT_EQ(disjunctiveForm(Set::all()).size(), 1u);
    EXPECT_TRUE(disjunctiveForm(Set::all())[0].empty());
    // (f ∪ g) ∩ (f ∪ g ∪ h): f∩f = f, and f∩g = g∩f appears once: 5 products, not 6.
    const Set h = Set::flat({{x, 1}}, 0.2);
    const DisjunctiveForm form = disjunctiveForm((f | g) & ((f | g) | h));
    EXPECT_EQ(form.size(), 5u);
    EXPECT_NE(std::find(form.begin(), form.end(), std::vector<Set>{f}), form.end());
    // De Morgan: !(f ∪ g) is the product {!f, !g}.
    const DisjunctiveForm complement = disjunctiveForm(!(f | g));
    ASSERT_EQ(complement.size(), 1u);
    ASSERT_EQ(complement[0].size(), 2u);
    EXPECT_EQ(complement[0][0].op(), Op::Flat);
    EXPECT_NEAR(evaluate(complement[0][0], Point{{x, 0.0}}) +
                    evaluate(complement[0][1], Point{{x, 0.0}}),
                1.0, 1e-15);
}
