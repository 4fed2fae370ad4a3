#include "kernel/random_sets.hpp"

#include "orienteer/kernel/eval_batch.hpp"
#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/eval_point.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/prune.hpp"
#include "orienteer/kernel/tape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

using namespace orienteer::kernel;
using orienteer::test::RandomSets;
using orienteer::test::testDimensions;

namespace {

bool sameValue(double a, double b) {
    return a == b || (std::isnan(a) && std::isnan(b));
}

int signOf(double v) {
    return v < 0 ? -1 : v > 0 ? 1 : 0;
}

// Random sets over 2..8 dimensions, each with its generator (seeded by index).
template <class F> void forRandomSets(int count, int depth, F f) {
    for (int i = 0; i < count; ++i) {
        RandomSets gen(1000 + i, testDimensions(2 + i % 7));
        Set s = gen.csg(depth);
        SCOPED_TRACE("random set " + std::to_string(i));
        f(gen, s);
    }
}

} // namespace

TEST(Tape, CompiledTapeEqualsDirectEvaluation) {
    forRandomSets(300, 6, [](RandomSets& gen, const Set& s) {
        Tape t = Tape::compile(s);
        EXPECT_LE(t.size(), s.nodeCount());
        PointEvaluator pe(t);
        for (int k = 0; k < 30; ++k) {
            Point p = gen.point();
            double direct = evaluate(s, p), tape = pe.eval(p);
            EXPECT_TRUE(sameValue(direct, tape)) << direct << " vs " << tape;
        }
    });
}

TEST(Tape, SharedNodesAreOneClause) {
    Dimension x = Dimension::named("x"), y = Dimension::named("y");
    Set a = Set::flat({{x, 1.0}}, -1.0) & Set::flat({{y, 1.0}}, -1.0);
    Set s = (a * a) + (a | Set::var(y));
    Tape t = Tape::compile(s);
    EXPECT_EQ(t.size(), s.nodeCount()); // a computed once although used three times
    EXPECT_LT(t.slotCount(), t.size());
}

TEST(Tape, ToSetRoundTripsToTheSameNode) {
    forRandomSets(200, 6,
                  [](RandomSets&, const Set& s) { EXPECT_EQ(Tape::compile(s).toSet(), s); });
    EXPECT_EQ(Tape::compile(Set::constant(2.5)).toSet(), Set::constant(2.5));
    EXPECT_TRUE(Tape::compile(Set::constant(2.5)).isConstant());
}

TEST(Tape, BatchEqualsPoint) {
    forRandomSets(150, 6, [](RandomSets& gen, const Set& s) {
        Tape t = Tape::compile(s);
        // 600 points: more than two blocks plus a partial block.
        std::vector<Point> points;
        for (int k = 0; k < 600; ++k)
            points.push_back(gen.point());
        BatchEvaluator be;
        std::vector<double> batch = be.eval(t, points);
        PointEvaluator pe;
        for (std::size_t k = 0; k < points.size(); ++k)
            ASSERT_TRUE(sameValue(batch[k], pe.eval(t, points[k])))
                << "point " << k << ": " << batch[k] << " vs " << pe.eval(t, points[k]);
    });
}

TEST(Tape, BatchReadsMissingDimensionsAsZero) {
    Dimension x = Dimension::named("x"), y = Dimension::named("y");
    Tape t = Tape::compile(Set::flat({{x, 1.0}, {y, 1.0}}, 0.0));
    std::vector<double> xs{1, 2, 3};
    std::vector<const double*> coords(x.index() + 1, nullptr);
    coords[x.index()] = xs.data(); // y absent: reads 0
    std::vector<double> out(3);
    BatchEvaluator().eval(t, coords, 3, out.data());
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(out[i], xs[i] / std::sqrt(2.0), 1e-15);
}

TEST(Tape, IntervalContainsEverySampledValue) {
    forRandomSets(300, 6, [](RandomSets& gen, const Set& s) {
        Tape t = Tape::compile(s);
        IntervalEvaluator ie;
        PointEvaluator pe;
        for (int b = 0; b < 10; ++b) {
            Box box = gen.box(b < 5 ? 0.05 : 1.0);
            Interval range = ie.eval(t, box);
            Interval direct = evaluate(s, box);
            EXPECT_TRUE(range == direct || (range.isEmpty() && direct.isEmpty()))
                << range << " vs direct " << direct;
            for (int k = 0; k < 40; ++k) {
                double v = pe.eval(t, gen.pointIn(box));
                if (std::isnan(v)) continue; // e.g. 0/0: no value to contain
                EXPECT_TRUE(range.contains(v)) << v << " not in " << range;
            }
        }
    });
}

TEST(Tape, ExactPruningKeepsValuesInsideTheBox) {
    forRandomSets(300, 7, [](RandomSets& gen, const Set& s) {
        Tape t = Tape::compile(s);
        IntervalEvaluator ie;
        PointEvaluator full, pruned;
        for (int b = 0; b < 10; ++b) {
            Box box = gen.box(b < 5 ? 0.05 : 0.5);
            auto [range, p] = ie.evalAndPrune(t, box);
            EXPECT_LE(p.size(), t.size());
            EXPECT_EQ(range, ie.eval(t, box));
            for (int k = 0; k < 30; ++k) {
                Point pt = gen.pointIn(box);
                double a = full.eval(t, pt), c = pruned.eval(p, pt);
                if (std::isnan(a)) continue;
                EXPECT_EQ(a, c);
            }
        }
    });
}

TEST(Tape, MembershipPruningKeepsSignsInsideTheBox) {
    forRandomSets(300, 7, [](RandomSets& gen, const Set& s) {
        Tape t = Tape::compile(s);
        IntervalEvaluator ie;
        PointEvaluator full, pruned;
        for (int b = 0; b < 10; ++b) {
            Box box = gen.box(b < 5 ? 0.05 : 0.5);
            Tape p = prune(t, box, PruneMode::Membership);
            EXPECT_LE(p.size(), prune(t, box, PruneMode::Exact).size());
            for (int k = 0; k < 30; ++k) {
                Point pt = gen.pointIn(box);
                double a = full.eval(t, pt), c = pruned.eval(p, pt);
                if (std::isnan(a)) continue;
                EXPECT_EQ(signOf(a), signOf(c)) << a << " vs " << c;
            }
        }
    });
}

TEST(Tape, PruningShortensObstacleSetsOnSmallBoxes) {
    RandomSets gen(42, testDimensions(4));
    Set s = gen.obstacles(200, 4, 0.08);
    Tape t = Tape::compile(s);
    IntervalEvaluator ie;
    PointEvaluator full, pruned;
    double total = 0;
    for (int b = 0; b < 50; ++b) {
        Box box = gen.box(1.0 / 32, 1.0); // 1/64 of the [-1,1] side
        Tape p = ie.evalAndPrune(t, box).second;
        total += double(p.size()) / double(t.size());
        for (int k = 0; k < 20; ++k) {
            Point pt = gen.pointIn(box);
            EXPECT_EQ(full.eval(t, pt), pruned.eval(p, pt));
        }
    }
    EXPECT_LT(total / 50, 0.1) << "mean pruned/full length";
}

TEST(Tape, FigureThreePointFourPrunesToH1AndH3) {
    // Thesis Figure 3.4. The figure's drawing is not in the text; this tree is reconstructed
    // from its captions: H1 and H3 cross the box, H2 is all SOLID and H4 all AIR in it, and
    // H4 sits under an intersection that a complement turns into SOLID.
    Dimension x = Dimension::named("x"), y = Dimension::named("y");
    Set h1 = Set::flat({{x, 1.0}}, -1.0);           // x <= 1
    Set h2 = Set::flat({{y, 1.0}}, -5.0);           // y <= 5
    Set h3 = Set::flat({{x, 1.0}, {y, 1.0}}, -2.0); // x + y <= 2
    Set h4 = Set::flat({{x, -1.0}}, 3.0);           // x >= 3
    Set s = (h1 & h2) & (h3 & !(h2 & h4));
    Box box{{x, {0, 2}}, {y, {0, 2}}};
    Tape t = Tape::compile(s);
    Tape p = prune(t, box, PruneMode::Membership);
    EXPECT_EQ(p.toSet(), h1 & h3);
    EXPECT_EQ(p.size(), 3u);
    RandomSets gen(3, {x, y});
    PointEvaluator pe;
    for (int k = 0; k < 500; ++k) {
        Point pt = gen.pointIn(box);
        EXPECT_EQ(signOf(evaluate(s, pt)), signOf(pe.eval(p, pt)));
    }
    // Outside the box the pruned set may be wrong: H2 (y <= 5) was dropped.
    EXPECT_EQ(classify(s, Point{{x, -5.0}, {y, 6.0}}), Membership::Air);
    EXPECT_EQ(classify(p.toSet(), Point{{x, -5.0}, {y, 6.0}}), Membership::Solid);
    // Exact pruning keeps every potential value, so it keeps more of the tree.
    Tape e = prune(t, box, PruneMode::Exact);
    EXPECT_LT(e.size(), t.size());
    EXPECT_GT(e.size(), p.size());
}

TEST(Tape, PrunesToConstantWhenTheBoxIsDecided) {
    Dimension x = Dimension::named("x");
    Set s = Set::flat({{x, 1.0}}, -1.0) | Set::flat({{x, -1.0}}, 3.0); // x<=1 or x>=3
    Tape t = Tape::compile(s);
    Tape p = prune(t, Box{{x, {-2, 0}}}, PruneMode::Membership);
    ASSERT_TRUE(p.isConstant());
    EXPECT_LT(PointEvaluator(p).eval(Point{}), 0.0);
    EXPECT_GT(PointEvaluator(prune(t, Box{{x, {1.5, 2.5}}}, PruneMode::Membership)).eval(Point{}),
              0.0);
}

TEST(Tape, EvaluatorsPerThreadShareOneTape) {
    RandomSets gen(5, testDimensions(3));
    Set s = gen.obstacles(100, 2, 0.1);
    Tape t = Tape::compile(s);
    std::vector<Point> pts;
    for (int i = 0; i < 200; ++i)
        pts.push_back(gen.point());
    std::vector<double> expected;
    for (const Point& p : pts)
        expected.push_back(evaluate(s, p));
    std::vector<std::thread> threads;
    std::vector<int> mismatches(4, 0);
    for (int th = 0; th < 4; ++th)
        threads.emplace_back([&, th] {
            PointEvaluator pe;
            IntervalEvaluator ie;
            for (int rep = 0; rep < 5; ++rep)
                for (std::size_t i = 0; i < pts.size(); ++i) {
                    Box b;
                    for (Dimension d : gen.dims())
                        b.set(d, Interval(pts[i][d]));
                    Tape p = ie.evalAndPrune(t, b).second;
                    mismatches[th] += pe.eval(t, pts[i]) != expected[i];
                    mismatches[th] += pe.eval(p, pts[i]) != expected[i];
                }
        });
    for (auto& th : threads)
        th.join();
    for (int m : mismatches)
        EXPECT_EQ(m, 0);
}

TEST(Tape, RepeatedPruningInNestedBoxesKeepsSigns) {
    forRandomSets(200, 7, [](RandomSets& gen, const Set& s) {
        Tape t = Tape::compile(s);
        for (PruneMode mode : {PruneMode::Exact, PruneMode::Membership}) {
            Box box = gen.box(0.8);
            Tape p = t;
            PointEvaluator pe;
            IntervalEvaluator ie;
            for (int level = 0; level < 8; ++level) {
                auto [range, next] = ie.evalAndPrune(p, box, mode);
                p = next;
                for (int k = 0; k < 20; ++k) {
                    Point pt = gen.pointIn(box);
                    double a = evaluate(s, pt), c = pe.eval(p, pt);
                    if (std::isnan(a)) continue;
                    ASSERT_EQ(signOf(a), signOf(c))
                        << "level " << level << ": " << a << " vs " << c;
                    if (range.hi() < 0) {
                        ASSERT_LT(a, 0);
                    }
                    if (range.lo() > 0) {
                        ASSERT_GT(a, 0);
                    }
                }
                // shrink the box around a random point inside it
                Point c = gen.pointIn(box);
                Box inner;
                for (Dimension d : gen.dims()) {
                    Interval v = box[d];
                    double h = v.width() / 4;
                    inner.set(d, Interval(std::max(v.lo(), c[d] - h), std::min(v.hi(), c[d] + h)));
                }
                box = inner;
            }
        }
    });
}

TEST(Tape, OneHundredThirtyDimensionsThroughEveryEvaluator) {
    RandomSets gen(130, testDimensions(130));
    Set s = gen.obstacles(30, 3, 0.4);
    EXPECT_EQ(s.dimensions().size(), 130u);
    Tape t = Tape::compile(s);
    EXPECT_EQ(t.inputs().size(), 130u);
    std::vector<Point> pts;
    for (int i = 0; i < 300; ++i)
        pts.push_back(gen.point(1.0));
    std::vector<double> batch = BatchEvaluator().eval(t, pts);
    PointEvaluator pe(t);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        EXPECT_EQ(batch[i], evaluate(s, pts[i]));
        EXPECT_EQ(pe.eval(pts[i]), batch[i]);
    }
    Box box = gen.box(0.1);
    auto [range, pruned] = IntervalEvaluator().evalAndPrune(t, box);
    EXPECT_LT(pruned.size(), t.size());
    for (int k = 0; k < 50; ++k) {
        Point p = gen.pointIn(box);
        double v = pe.eval(p);
        EXPECT_TRUE(range.contains(v));
        EXPECT_EQ(PointEvaluator(pruned).eval(p), v);
    }
}
