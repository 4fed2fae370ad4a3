// CellTree: lookup, exact tracing across cells, merging, payload round trip and corrupt input.
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace orienteer::mapmakers;
using Kind = CellTree::Kind;
using Node = CellTree::Node;

namespace {

/// [0, 4] × [0, 4]: x < 2 → (y < 2 ? safe : prohibited); x ≥ 2 → (y < 1 ? contact : safe).
CellTree sample() {
    std::vector<Node> n = {
        {Kind::Split, 0, 4, 2.0},    // 0: x at 2
        {Kind::Split, 1, 3, 2.0},    // 1: y at 2
        {Kind::Safe, 0, 0, 0},       // 2
        {Kind::Prohibited, 0, 0, 0}, // 3
        {Kind::Split, 1, 6, 1.0},    // 4: y at 1
        {Kind::Contact, 0, 0, 0},    // 5
        {Kind::Safe, 0, 0, 0},       // 6
    };
    return CellTree("collDetBSD", true, {{"a.x", 0, 4}, {"a.y", 0, 4}}, n);
}

Classification truth(double x, double y) {
    if (x < 2) return y < 2 ? Classification::Safe : Classification::Prohibited;
    return y < 1 ? Classification::Contact : Classification::Safe;
}

} // namespace

TEST(CellTree, ClassifiesByLookup) {
    const CellTree t = sample();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 4);
    for (int i = 0; i < 1000; ++i) {
        const double q[2] = {u(rng), u(rng)};
        EXPECT_EQ(t.classify(q), truth(q[0], q[1]));
    }
    EXPECT_EQ(t.leafCount(), 4u);
    EXPECT_DOUBLE_EQ(t.volumeFraction(Kind::Contact), 2.0 / 16.0);
    EXPECT_DOUBLE_EQ(t.volumeFraction(Kind::Safe), 10.0 / 16.0);
    const double wrongSize[1] = {1};
    EXPECT_THROW(t.classify(wrongSize), std::invalid_argument);
}

TEST(CellTree, TraceReturnsTheEntryOfTheFirstNonSafeCell) {
    const CellTree t = sample();
    {
        // From (1, 0.5) up: safe until y = 2 where the prohibited cell starts.
        const double a[2] = {1, 0.5}, b[2] = {1, 3.5};
        const TraceResult r = t.trace(a, b);
        EXPECT_EQ(r.classification, Classification::Prohibited);
        EXPECT_NEAR(r.t, 0.5, 1e-12);
    }
    {
        // Diagonal from (0, 0) to (4, 4): enters x ≥ 2 at t = 0.5 with y = 2 (safe cell),
        // never meets the contact cell (y < 1, x ≥ 2) nor the prohibited one except at the
        // corner point (2, 2), which the closed prohibited cell contains.
        const double a[2] = {0, 0}, b[2] = {4, 4};
        const TraceResult r = t.trace(a, b);
        EXPECT_EQ(r.classification, Classification::Prohibited);
        EXPECT_NEAR(r.t, 0.5, 1e-12);
    }
    {
        // From (3, 3) down: safe to y = 1, then contact.
        const double a[2] = {3, 3}, b[2] = {3, 0};
        const TraceResult r = t.trace(a, b);
        EXPECT_EQ(r.classification, Classification::Contact);
        EXPECT_NEAR(r.t, 2.0 / 3.0, 1e-12);
    }
    {
        const double a[2] = {0.5, 0.5}, b[2] = {1.5, 1.5};
        const TraceResult r = t.trace(a, b);
        EXPECT_EQ(r.classification, Classification::Safe);
        EXPECT_EQ(r.t, 1.0);
    }
    {
        // Starting inside a prohibited cell.
        const double a[2] = {1, 3}, b[2] = {3, 3};
        EXPECT_EQ(t.trace(a, b).t, 0.0);
    }
}

TEST(CellTree, TraceAgreesWithDenseLookupOnRandomSegments) {
    const CellTree t = sample();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 4);
    for (int i = 0; i < 300; ++i) {
        const double a[2] = {u(rng), u(rng)}, b[2] = {u(rng), u(rng)};
        const TraceResult r = t.trace(a, b);
        // Every point before r.t is safe; the point just after is not (unless the end).
        for (int s = 0; s < 200; ++s) {
            const double tt = r.t * s / 200.0;
            const double q[2] = {a[0] + tt * (b[0] - a[0]), a[1] + tt * (b[1] - a[1])};
            if (tt < r.t - 1e-9) {
                ASSERT_EQ(truth(q[0], q[1]), Classification::Safe) << i;
            }
        }
        if (r.classification != Classification::Safe) {
            const double tt = std::min(1.0, r.t + 1e-7);
            const double q[2] = {a[0] + tt * (b[0] - a[0]), a[1] + tt * (b[1] - a[1])};
            EXPECT_EQ(truth(q[0], q[1]), r.classification) << i;
        }
    }
}

TEST(CellTree, MergingJoinsSiblingsOfOneKind) {
    std::vector<Node> n = {{Kind::Split, 0, 4, 2.0},
                           {Kind::Split, 1, 3, 2.0},
                           {Kind::Safe, 0, 0, 0},
                           {Kind::Safe, 0, 0, 0},
                           {Kind::Safe, 0, 0, 0}};
    const CellTree t("collDetBox", true, {{"a.x", 0, 4}, {"a.y", 0, 4}}, n);
    const CellTree m = t.merged();
    EXPECT_EQ(m.nodes().size(), 1u);
    EXPECT_EQ(m.nodes()[0].kind, Kind::Safe);
    EXPECT_TRUE(sample().merged().sameCells(sample()));
}

TEST(CellTree, PayloadRoundTripsAndCorruptionIsRefused) {
    const CellTree t = sample();
    const std::string p = t.serialize();
    const CellTree back = CellTree::deserialize(p, "collDetBSD", true);
    EXPECT_TRUE(back.sameCells(t));
    for (std::size_t cut :
         {std::size_t(0), std::size_t(3), std::size_t(10), p.size() / 2, p.size() - 1})
        EXPECT_THROW(CellTree::deserialize(p.substr(0, cut), "collDetBSD", true),
                     std::runtime_error)
            << cut;
    std::string bad = p;
    bad[0] = 'X';
    EXPECT_THROW(CellTree::deserialize(bad, "collDetBSD", true), std::runtime_error);
    // A split whose upper child points backwards.
    std::vector<Node> n = {{Kind::Split, 0, 0, 2.0}, {Kind::Safe, 0, 0, 0}};
    EXPECT_THROW(CellTree("x", true, {{"a", 0, 4}}, n), std::invalid_argument);
    std::vector<Node> outside = {
        {Kind::Split, 0, 2, 9.0}, {Kind::Safe, 0, 0, 0}, {Kind::Safe, 0, 0, 0}};
    EXPECT_THROW(CellTree("x", true, {{"a", 0, 4}}, outside), std::invalid_argument);
}
