#include "kernel/random_sets.hpp"

#include "orienteer/kernel/eval_point.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <thread>

using namespace orienteer::kernel;
using orienteer::test::RandomSets;
using orienteer::test::testDimensions;

namespace {
Dimension X() {
    return Dimension::named("x");
}
Dimension Y() {
    return Dimension::named("y");
}

Set disc(double r) {
    return pow(Set::var(X()), 2) + pow(Set::var(Y()), 2) - Set::constant(r * r);
}

double area(const Box& b) {
    return b[X()].width() * b[Y()].width();
}
} // namespace

TEST(Model, DiscDivisionClassifiesLeavesCorrectly) {
    Set s = disc(0.7);
    Box root{{X(), {-1, 1}}, {Y(), {-1, 1}}};
    Model m(root, s);
    double solidArea = 0, surfaceArea = 0, fraction = 0;
    std::size_t leaves = 0;
    RandomSets gen(11, {X(), Y()});
    DivisionOptions opt;
    opt.leaf = [&](const Model& leaf) {
        ++leaves;
        fraction += leaf.volumeFraction();
        EXPECT_NEAR(leaf.volumeFraction(), area(leaf.box()) / 4, 1e-12);
        Membership mem = leaf.membership(0);
        if (mem == Membership::Solid) solidArea += area(leaf.box());
        if (mem == Membership::Surface) {
            surfaceArea += area(leaf.box());
            EXPECT_EQ(leaf.depth(), 12u); // only undecided boxes reach the depth limit
        }
        for (int k = 0; k < 10; ++k) {
            Point p = gen.pointIn(leaf.box());
            double v = evaluate(s, p);
            if (mem == Membership::Solid) {
                EXPECT_LT(v, 0);
            } else if (mem == Membership::Air) {
                EXPECT_GT(v, 0);
            }
            // the leaf's pruned tape agrees with the full set inside the leaf
            EXPECT_EQ(PointEvaluator(leaf.tapes()[0]).eval(p), v);
        }
    };
    EXPECT_EQ(divide(m, halveLongest(12), opt), DivisionStatus::Completed);
    EXPECT_NEAR(fraction, 1.0, 1e-12);
    EXPECT_FALSE(m.hasChildren());
    double exact = std::numbers::pi * 0.49;
    EXPECT_LT(solidArea, exact);
    EXPECT_GT(solidArea + surfaceArea, exact);
    EXPECT_LT(surfaceArea, 0.25); // a band about the circle of a few 1/64-wide cells
    EXPECT_LT(leaves, 4096u);     // decided boxes stop early
}

TEST(Model, PrunedLeavesAreShorterForObstacleSets) {
    RandomSets gen(8, testDimensions(3));
    Set s = gen.obstacles(60, 2, 0.1);
    Box root;
    for (Dimension d : gen.dims())
        root.set(d, Interval(-1.2, 1.2));
    Model m(root, std::span<const Set>(&s, 1));
    std::size_t full = Tape::compile(s).size(), longest = 0, count = 0, total = 0;
    DivisionOptions opt;
    opt.keepTree = true;
    opt.leaf = [&](const Model& leaf) {
        ++count;
        total += leaf.tapes()[0].size();
        if (leaf.membership(0) == Membership::Surface)
            longest = std::max(longest, leaf.tapes()[0].size());
        for (int k = 0; k < 3; ++k) {
            Point p = gen.pointIn(leaf.box());
            EXPECT_EQ(PointEvaluator(leaf.tapes()[0]).eval(p), evaluate(s, p));
        }
    };
    divide(m, halveLongest(10), opt);
    EXPECT_EQ(m.leafCount(), count);
    std::printf("full %zu, mean leaf %zu, longest surface leaf %zu, leaves %zu\n", full,
                total / count, longest, count);
    EXPECT_LT(longest * 3, full);
    EXPECT_LT(total / count * 5, full);
    // kept children partition their parent
    ASSERT_TRUE(m.hasChildren());
    Dimension d = gen.dims()[0];
    EXPECT_EQ(m.lower().box()[d].hi(), m.upper().box()[d].lo());
    EXPECT_EQ(m.lower().box()[d].lo(), -1.2);
    EXPECT_EQ(m.lower().depth(), 1u);
}

TEST(Model, MembershipModePrunesFurtherAndKeepsClassification) {
    RandomSets gen(9, testDimensions(3));
    Set s = gen.obstacles(60, 2, 0.1);
    Box root;
    for (Dimension d : gen.dims())
        root.set(d, Interval(-1.2, 1.2));
    std::size_t exactTotal = 0, membershipTotal = 0;
    std::vector<Membership> exactLeaves, membershipLeaves;
    for (PruneMode mode : {PruneMode::Exact, PruneMode::Membership}) {
        Model m(root, std::span<const Set>(&s, 1), mode);
        DivisionOptions opt;
        opt.leaf = [&](const Model& leaf) {
            (mode == PruneMode::Exact ? exactTotal : membershipTotal) += leaf.tapes()[0].size();
            (mode == PruneMode::Exact ? exactLeaves : membershipLeaves)
                .push_back(leaf.membership(0));
            Point p = gen.pointIn(leaf.box());
            double v = evaluate(s, p), w = PointEvaluator(leaf.tapes()[0]).eval(p);
            EXPECT_EQ(v < 0, w < 0);
            EXPECT_EQ(v > 0, w > 0);
        };
        divide(m, halveLongest(9), opt);
    }
    EXPECT_EQ(exactLeaves, membershipLeaves); // same decisions, so the same tree
    EXPECT_LT(membershipTotal, exactTotal);
}

TEST(Model, CustomDecisionAndInvalidSplit) {
    Set s = disc(0.5);
    Model m(Box{{X(), {0, 4}}, {Y(), {0, 1}}}, std::span<const Set>(&s, 1));
    auto [lo, hi] = m.split(X(), 1.0);
    EXPECT_EQ(lo.box()[X()], Interval(0, 1));
    EXPECT_DOUBLE_EQ(lo.volumeFraction(), 0.25);
    EXPECT_DOUBLE_EQ(hi.volumeFraction(), 0.75);
    EXPECT_THROW(m.split(X(), 4.0), std::invalid_argument);
    EXPECT_THROW(m.split(X(), 7.0), std::invalid_argument);
    // A policy splitting x at thirds, twice.
    std::vector<Box> leaves;
    DivisionOptions opt;
    opt.leaf = [&](const Model& l) { leaves.push_back(l.box()); };
    divide(
        m,
        [](const Model& mm) {
            if (mm.depth() >= 2) return Decision::leaf();
            Interval v = mm.box()[X()];
            return Decision::split(X(), v.lo() + v.width() / 3);
        },
        opt);
    ASSERT_EQ(leaves.size(), 4u);
    EXPECT_NEAR(leaves[0][X()].hi(), 4.0 / 9, 1e-15);
}

TEST(Model, CancellationStopsPromptly) {
    Set s = disc(0.7);
    Model m(Box{{X(), {-1, 1}}, {Y(), {-1, 1}}}, std::span<const Set>(&s, 1));
    std::stop_source source;
    DivisionOptions opt;
    opt.stop = source.get_token();
    std::size_t leaves = 0;
    opt.leaf = [&](const Model&) {
        if (++leaves == 10) source.request_stop();
    };
    EXPECT_EQ(divide(m, halveLongest(30), opt), DivisionStatus::Cancelled);
    EXPECT_EQ(leaves, 10u);
}

TEST(Model, ProgressIsMonotoneAndReachesOne) {
    Set s = disc(0.7);
    Model m(Box{{X(), {-1, 1}}, {Y(), {-1, 1}}}, std::span<const Set>(&s, 1));
    std::vector<double> reports;
    DivisionOptions opt;
    opt.progress = [&](double f) { reports.push_back(f); };
    divide(m, halveLongest(8), opt);
    ASSERT_FALSE(reports.empty());
    for (std::size_t i = 1; i < reports.size(); ++i)
        EXPECT_GE(reports[i], reports[i - 1]);
    EXPECT_NEAR(reports.back(), 1.0, 1e-12);
}

TEST(Model, SubtreesDivideOnOtherThreads) {
    RandomSets gen(10, testDimensions(3));
    Set s = gen.obstacles(40, 2, 0.15);
    Box root;
    for (Dimension d : gen.dims())
        root.set(d, Interval(-1.2, 1.2));
    auto policy = halveLongest(9);

    std::size_t sequential = 0;
    {
        Model m(root, std::span<const Set>(&s, 1));
        DivisionOptions opt;
        opt.leaf = [&](const Model&) { ++sequential; };
        divide(m, policy, opt);
    }
    Model m(root, std::span<const Set>(&s, 1));
    auto [lo, hi] = m.split(gen.dims()[0], 0.0);
    std::mutex mutex;
    std::size_t parallel = 0;
    double last = 0;
    DivisionOptions opt;
    opt.leaf = [&](const Model&) {
        std::lock_guard lock(mutex);
        ++parallel;
    };
    opt.progress = [&](double f) {
        std::lock_guard lock(mutex);
        last = std::max(last, f);
    };
    std::thread a([&, &lo = lo] { divide(lo, policy, opt); });
    std::thread b([&, &hi = hi] { divide(hi, policy, opt); });
    a.join();
    b.join();
    EXPECT_EQ(parallel, sequential); // the root split at 0 is what halveLongest does first
    EXPECT_NEAR(last, 1.0, 1e-12);
}
