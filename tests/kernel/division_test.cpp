// The kernel's one divide-and-prune recursion (kernel/division.hpp), driven by a test policy
// that halves the longest side of undecided boxes (svLis's default, thesis §3.2.10): leaves
// partition the box, decided leaves are right at every point, pruned tapes agree with the full
// set inside their box, short tapes are not pruned, Skip evaluates nothing, cancellation throws
// kernel::Cancelled, and subtrees may descend on other threads.
#include "kernel/random_sets.hpp"

#include "orienteer/kernel/division.hpp"
#include "orienteer/kernel/eval_point.hpp"
#include "orienteer/kernel/evaluate.hpp"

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

double volume(const Box& b) {
    double v = 1;
    for (Dimension d : b.dimensions())
        v *= b[d].width();
    return v;
}

struct Leaf {
    Box box;
    Membership membership;
    Tape tape;
    bool pruned;
    unsigned depth;
};

/// Halves the longest side of every undecided box down to maxDepth; records the leaves.
struct HalveLongest {
    struct Region {
        Box box;
        unsigned depth = 0;
    };
    using Result = void;

    unsigned maxDepth;
    std::vector<Leaf> leaves;
    std::mutex mutex; // leaves may arrive from two threads
    std::size_t examinations = 0;
    std::function<void()> onLeaf;

    const Box& box(const Region& r) const { return r.box; }
    Examine examine(Region& r) const {
        return r.depth < maxDepth ? Examine::Prune : Examine::Range;
    }
    void divide(const Division<HalveLongest>& d, Region& r, const Examination& e) {
        {
            std::lock_guard lock(mutex);
            ++examinations;
        }
        if (e.membership() != Membership::Surface || r.depth >= maxDepth) {
            std::lock_guard lock(mutex);
            leaves.push_back({r.box, e.membership(), e.tape(), e.pruned(), r.depth});
            if (onLeaf) onLeaf();
            return;
        }
        const Dimension dim = r.box.longestDimension();
        auto [lo, hi] = r.box.split(dim, r.box[dim].mid());
        Region a{lo, r.depth + 1}, b{hi, r.depth + 1};
        d.descend(e.tape(), a);
        d.descend(e.tape(), b);
    }
};

Box cube(const std::vector<Dimension>& dims, double lo, double hi) {
    Box b;
    for (Dimension d : dims)
        b.set(d, Interval(lo, hi));
    return b;
}
} // namespace

TEST(Division, DiscLeavesPartitionTheBoxAndAreRight) {
    const Set s = disc(0.7);
    const Box root{{X(), {-1, 1}}, {Y(), {-1, 1}}};
    HalveLongest policy{12, {}, {}, 0, {}};
    HalveLongest::Region r{root, 0};
    Division<HalveLongest>(policy).descend(Tape::compile(s), r);

    double covered = 0, solid = 0, surface = 0;
    RandomSets gen(11, {X(), Y()});
    for (const Leaf& l : policy.leaves) {
        covered += volume(l.box);
        if (l.membership == Membership::Solid) solid += volume(l.box);
        if (l.membership == Membership::Surface) {
            surface += volume(l.box);
            EXPECT_EQ(l.depth, 12u); // only undecided boxes reach the depth limit
        }
        for (int k = 0; k < 10; ++k) {
            const Point p = gen.pointIn(l.box);
            const double v = evaluate(s, p);
            if (l.membership == Membership::Solid) {
                EXPECT_LT(v, 0);
            } else if (l.membership == Membership::Air) {
                EXPECT_GT(v, 0);
            }
            EXPECT_EQ(PointEvaluator(l.tape).eval(p), v); // Exact pruning keeps every value
        }
    }
    EXPECT_NEAR(covered, 4.0, 1e-12);
    const double exact = std::numbers::pi * 0.49;
    EXPECT_LT(solid, exact);
    EXPECT_GT(solid + surface, exact);
    EXPECT_LT(surface, 0.25);               // a band of a few 1/64-wide cells about the circle
    EXPECT_LT(policy.leaves.size(), 4096u); // decided boxes stop early
}

TEST(Division, PrunedTapesAreShorterAndAgreeInsideTheirBox) {
    RandomSets gen(8, testDimensions(3));
    const Set s = gen.obstacles(60, 2, 0.1);
    const Tape full = Tape::compile(s);
    HalveLongest policy{10, {}, {}, 0, {}};
    HalveLongest::Region r{cube(gen.dims(), -1.2, 1.2), 0};
    Division<HalveLongest>(policy).descend(full, r);
    std::size_t longest = 0, total = 0;
    for (const Leaf& l : policy.leaves) {
        total += l.tape.size();
        if (l.membership == Membership::Surface) longest = std::max(longest, l.tape.size());
        for (int k = 0; k < 3; ++k) {
            const Point p = gen.pointIn(l.box);
            EXPECT_EQ(PointEvaluator(l.tape).eval(p), evaluate(s, p));
        }
    }
    std::printf("full %zu, mean leaf %zu, longest surface leaf %zu, leaves %zu\n", full.size(),
                total / policy.leaves.size(), longest, policy.leaves.size());
    EXPECT_LT(longest * 3, full.size());
    EXPECT_LT(total / policy.leaves.size() * 5, full.size());
}

TEST(Division, MembershipModeKeepsEverySignAndPrunesFurther) {
    RandomSets gen(9, testDimensions(3));
    const Set s = gen.obstacles(60, 2, 0.1);
    const Tape full = Tape::compile(s);
    std::size_t total[2] = {0, 0};
    std::vector<Membership> decisions[2];
    for (PruneMode mode : {PruneMode::Exact, PruneMode::Membership}) {
        const int m = mode == PruneMode::Exact ? 0 : 1;
        HalveLongest policy{9, {}, {}, 0, {}};
        HalveLongest::Region r{cube(gen.dims(), -1.2, 1.2), 0};
        DivisionSettings settings;
        settings.mode = mode;
        Division<HalveLongest>(policy, settings).descend(full, r);
        for (const Leaf& l : policy.leaves) {
            total[m] += l.tape.size();
            decisions[m].push_back(l.membership);
            const Point p = gen.pointIn(l.box);
            const double v = evaluate(s, p), w = PointEvaluator(l.tape).eval(p);
            EXPECT_EQ(v < 0, w < 0);
            EXPECT_EQ(v > 0, w > 0);
        }
    }
    EXPECT_EQ(decisions[0], decisions[1]); // the same decisions, so the same tree
    EXPECT_LT(total[1], total[0]);
}

TEST(Division, ShortTapesAreEvaluatedUnpruned) {
    const Tape tape = Tape::compile(disc(0.7));
    HalveLongest policy{6, {}, {}, 0, {}};
    HalveLongest::Region r{Box{{X(), {-1, 1}}, {Y(), {-1, 1}}}, 0};
    DivisionSettings settings;
    settings.pruneMinClauses = tape.size() + 1;
    Division<HalveLongest>(policy, settings).descend(tape, r);
    ASSERT_FALSE(policy.leaves.empty());
    for (const Leaf& l : policy.leaves) {
        EXPECT_FALSE(l.pruned);
        EXPECT_EQ(l.tape.size(), tape.size());
    }
    // The same division with pruning allowed decides the same leaves.
    HalveLongest pruning{6, {}, {}, 0, {}};
    HalveLongest::Region r2{Box{{X(), {-1, 1}}, {Y(), {-1, 1}}}, 0};
    Division<HalveLongest>(pruning).descend(tape, r2);
    EXPECT_EQ(pruning.leaves.size(), policy.leaves.size());
}

namespace {
/// Skips every region: the policy's answer needs no evaluation.
struct SkipAll {
    struct Region {};
    using Result = bool;
    Box scratch;
    const Box& box(const Region&) const { return scratch; }
    Examine examine(Region&) const { return Examine::Skip; }
    bool divide(const Division<SkipAll>&, Region&, const Examination& e) {
        return !e.examined() && e.membership() == Membership::Surface && !e.pruned() &&
               e.range() == Interval::entire();
    }
};
} // namespace

TEST(Division, SkipEvaluatesNothingAndHandsOnTheParentTape) {
    SkipAll policy;
    SkipAll::Region r;
    const Tape tape = Tape::compile(disc(0.5));
    EXPECT_TRUE(Division<SkipAll>(policy).descend(tape, r));
}

TEST(Division, CancellationThrowsCancelled) {
    const Tape tape = Tape::compile(disc(0.7));
    std::atomic<bool> cancel{false};
    HalveLongest policy{30, {}, {}, 0, {}};
    policy.onLeaf = [&] {
        if (policy.leaves.size() == 10) cancel = true;
    };
    HalveLongest::Region r{Box{{X(), {-1, 1}}, {Y(), {-1, 1}}}, 0};
    DivisionSettings settings;
    settings.cancel = &cancel;
    EXPECT_THROW(Division<HalveLongest>(policy, settings).descend(tape, r), Cancelled);
    EXPECT_EQ(policy.leaves.size(), 10u); // stopped at the next examination
}

TEST(Division, SubtreesDescendOnOtherThreads) {
    RandomSets gen(10, testDimensions(3));
    const Set s = gen.obstacles(40, 2, 0.15);
    const Tape tape = Tape::compile(s);
    const Box root = cube(gen.dims(), -1.2, 1.2);

    HalveLongest sequential{9, {}, {}, 0, {}};
    HalveLongest::Region r{root, 0};
    Division<HalveLongest>(sequential).descend(tape, r);

    // The root split halveLongest makes first, each half on its own thread.
    HalveLongest parallel{9, {}, {}, 0, {}};
    const Division<HalveLongest> division(parallel);
    const Dimension d = root.longestDimension();
    auto [lo, hi] = root.split(d, root[d].mid());
    HalveLongest::Region a{lo, 1}, b{hi, 1};
    std::thread ta([&] { division.descend(tape, a); });
    std::thread tb([&] { division.descend(tape, b); });
    ta.join();
    tb.join();
    EXPECT_EQ(parallel.leaves.size(), sequential.leaves.size());
    EXPECT_EQ(parallel.examinations + 1, sequential.examinations);
}
