// Sweeps (thesis §5.3, Figure 5.2, Appendix A) against the pose of docs/scene-format.md p_world = t
// + R p_body, with R built independently by Eigen.
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/slice.hpp"
#include "orienteer/kernel/sweep.hpp"
#include "util/random_csg.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <unordered_set>

using namespace orienteer::kernel;
using orienteer::testing::RandomSetOptions;
using orienteer::testing::RandomSets;

namespace {

int sign(double v) {
    return (v > 0) - (v < 0);
}

void expectSameSign(double reference, double value, double margin = 1e-9) {
    if (std::abs(reference) <= margin) return;
    EXPECT_EQ(sign(reference), sign(value)) << "reference " << reference << " got " << value;
}

const Dimension X = Dimension::named("x"), Y = Dimension::named("y"), Z = Dimension::named("z");

Eigen::Vector3d axisVector(Axis a) {
    return a == Axis::X   ? Eigen::Vector3d::UnitX()
           : a == Axis::Y ? Eigen::Vector3d::UnitY()
                          : Eigen::Vector3d::UnitZ();
}

/// docs/scene-format.md "Nomads and their DOFs": R = R_1(q_1) R_2(q_2) ... R_k(q_k), each
/// right-handed about its axis.
Eigen::Matrix3d rotation(const std::vector<std::pair<Axis, double>>& sequence) {
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (auto [axis, angle] : sequence)
        r = r * Eigen::AngleAxisd(angle, axisVector(axis)).matrix();
    return r;
}

Point spatial(const Eigen::Vector3d& p) {
    return Point{{X, p.x()}, {Y, p.y()}, {Z, p.z()}};
}

Eigen::Vector3d randomVector(RandomSets& random, double lo = -1, double hi = 1) {
    return {random.uniform(lo, hi), random.uniform(lo, hi), random.uniform(lo, hi)};
}

std::size_t countOps(const Set& s, Op op) {
    std::unordered_set<const Node*> seen;
    std::vector<const Node*> stack{s.node().get()};
    std::size_t count = 0;
    while (!stack.empty()) {
        const Node* n = stack.back();
        stack.pop_back();
        if (!seen.insert(n).second) continue;
        count += n->op() == op;
        if (n->a()) stack.push_back(n->a().get());
        if (n->b()) stack.push_back(n->b().get());
    }
    return count;
}

} // namespace

TEST(SweepTranslate, RandomCsgMatchesBodyAtPoseInvertedPoint) {
    const Dimension q = Dimension::named("qx");
    RandomSets random(31);
    for (int trial = 0; trial < 40; ++trial) {
        RandomSetOptions options;
        options.flats = random.integer(1, 30);
        options.arithmetic = trial % 2 == 1;
        const Set body = random.set({X, Y, Z}, options);
        const Set swept = sweepTranslate(body, X, q);
        EXPECT_EQ(swept.flatCount(), body.flatCount()); // each flat stays one flat
        for (int k = 0; k < 100; ++k) {
            const Point p = random.point({X, Y, Z});
            const double qv = random.uniform(-1, 1);
            Point atQ = p;
            atQ.set(q, qv);
            Point inverted = p;
            inverted.set(X, p[X] - qv);
            expectSameSign(evaluate(body, inverted), evaluate(swept, atQ));
        }
    }
}

TEST(SweepTranslate, FlatBecomesFlatOverOneMoreDimension) {
    const Dimension q = Dimension::named("qx");
    const Set f = Set::flat({{X, 0.6}, {Y, 0.8}}, -0.5);
    const Set swept = sweepTranslate(f, X, q);
    ASSERT_EQ(swept.op(), Op::Flat);
    EXPECT_EQ(swept.dimensions(), (std::vector<Dimension>{X, Y, q}));
    // A(x − x') + By + D: the x' coefficient is −A before normalisation.
    const auto terms = swept.node()->terms();
    const double norm = std::sqrt(0.36 + 0.64 + 0.36);
    for (const FlatTerm& t : terms) {
        if (t.dim == q) {
            EXPECT_NEAR(t.coefficient, -0.6 / norm, 1e-15);
        } else if (t.dim == X) {
            EXPECT_NEAR(t.coefficient, 0.6 / norm, 1e-15);
        }
    }
}

TEST(SweepRotatePlane, RandomCsgMatchesBodyAtPoseInvertedPoint) {
    const Dimension theta = Dimension::named("theta");
    RandomSets random(41);
    for (int trial = 0; trial < 40; ++trial) {
        RandomSetOptions options;
        options.flats = random.integer(1, 30);
        options.arithmetic = trial % 2 == 1;
        const Set body = random.set({X, Y, Z}, options); // 3-D body turning about z
        const Set swept = sweepRotatePlane(body, X, Y, theta);
        for (int k = 0; k < 100; ++k) {
            const Eigen::Vector3d p = randomVector(random);
            const double a = random.uniform(-4, 4);
            const Eigen::Vector3d inverted = rotation({{Axis::Z, a}}).transpose() * p;
            Point atQ = spatial(p);
            atQ.set(theta, a);
            expectSameSign(evaluate(body, spatial(inverted)), evaluate(swept, atQ));
        }
    }
}

TEST(SweepRotatePlane, PotentialOfRotatedFlatIsUnchangedDistance) {
    // Rotation keeps the normal's length, so the swept flat's potential equals the body's.
    const Dimension theta = Dimension::named("theta");
    RandomSets random(43);
    for (int k = 0; k < 50; ++k) {
        const Set f = random.flat({X, Y}, {});
        const Set swept = sweepRotatePlane(f, X, Y, theta);
        const double a = random.uniform(-4, 4);
        const Eigen::Vector3d p(random.uniform(-1, 1), random.uniform(-1, 1), 0);
        const Eigen::Vector3d inverted = rotation({{Axis::Z, a}}).transpose() * p;
        EXPECT_NEAR(evaluate(swept, Point{{X, p.x()}, {Y, p.y()}, {theta, a}}),
                    evaluate(f, spatial(inverted)), 1e-14);
    }
}

// Thesis Figure 5.2: a flat through the origin swept by rotation is a helicoid in (x, y, θ):
// at every θ its surface is the line through the origin turned by θ.
TEST(SweepRotatePlane, ThesisFigure52Helicoid) {
    const Dimension theta = Dimension::named("theta"), qx = Dimension::named("qx");
    const Set f = Set::flat({{Y, 1}}, 0); // y ≤ 0: the surface is the x axis
    const Set helicoid = sweepRotatePlane(f, X, Y, theta);
    for (double a = -3; a <= 3; a += 0.25)
        for (double r = -1; r <= 1; r += 0.5)
            EXPECT_NEAR(
                evaluate(helicoid, Point{{X, r * std::cos(a)}, {Y, r * std::sin(a)}, {theta, a}}),
                0.0, 1e-15);
    // Turned counter-clockwise by π/2 the half-plane y ≤ 0 becomes x ≥ 0.
    const double h = std::numbers::pi / 2;
    EXPECT_EQ(classify(helicoid, Point{{X, 1}, {Y, 0}, {theta, h}}), Membership::Solid);
    EXPECT_EQ(classify(helicoid, Point{{X, -1}, {Y, 0}, {theta, h}}), Membership::Air);
    // (A cos θ − B sin θ) x + (A sin θ + B cos θ) y + D with A = 0, B = 1, D = 0.
    EXPECT_NEAR(evaluate(helicoid, Point{{X, 0.3}, {Y, 0.7}, {theta, 0.4}}),
                -std::sin(0.4) * 0.3 + std::cos(0.4) * 0.7, 1e-15);
    // One sin and one cos shared, no flats left: the leaves are vars and constants.
    EXPECT_EQ(helicoid.flatCount(), 0u);

    // Rotation then translation: the body point (0, −1) (depth 1) posed at θ = π/2, q = 0.5 is
    // R p + t = (1, 0) + (0.5, 0).
    const Set moved = sweepTranslate(helicoid, X, qx);
    EXPECT_NEAR(evaluate(moved, Point{{X, 1.5}, {Y, 0}, {theta, h}, {qx, 0.5}}), -1.0, 1e-15);
}

TEST(SweepRotateAxes, EulerZyzAndXyzMatchEigenRotation) {
    const Dimension phi = Dimension::named("phi"), th = Dimension::named("theta"),
                    psi = Dimension::named("psi");
    const std::vector<std::vector<Axis>> sequences{
        {Axis::Z, Axis::Y, Axis::Z}, {Axis::X, Axis::Y, Axis::Z}, {Axis::Y}, {Axis::X, Axis::Z}};
    const std::vector<Dimension> angles{phi, th, psi};
    RandomSets random(51);
    for (const auto& axes : sequences) {
        std::vector<AxisRotation<Dimension>> rotations;
        for (std::size_t i = 0; i < axes.size(); ++i)
            rotations.push_back({axes[i], angles[i]});
        for (int trial = 0; trial < 20; ++trial) {
            RandomSetOptions options;
            options.flats = random.integer(1, 25);
            options.arithmetic = trial % 2 == 1;
            const Set body = random.set({X, Y, Z}, options);
            const Set swept = sweepRotateAxes(body, {X, Y, Z}, rotations);
            for (int k = 0; k < 60; ++k) {
                std::vector<std::pair<Axis, double>> sequence;
                Point atQ;
                for (std::size_t i = 0; i < axes.size(); ++i) {
                    const double a = random.uniform(-4, 4);
                    sequence.emplace_back(axes[i], a);
                    atQ.set(angles[i], a);
                }
                const Eigen::Vector3d p = randomVector(random);
                for (int d = 0; d < 3; ++d)
                    atQ.set(std::array{X, Y, Z}[d], p[d]);
                const Eigen::Vector3d inverted = rotation(sequence).transpose() * p;
                expectSameSign(evaluate(body, spatial(inverted)), evaluate(swept, atQ));
            }
        }
    }
}

TEST(SweepRotateAxes, PosedBodyPointsAreSolidInTheOmnimodel) {
    // The whole pose of docs/scene-format.md: rotate (z, y, z), then translate x, y, z. A point
    // inside the body, placed at t + R p_body, must be SOLID in the omnimodel at that
    // configuration.
    const Dimension phi = Dimension::named("phi"), th = Dimension::named("theta"),
                    psi = Dimension::named("psi"), tx = Dimension::named("tx"),
                    ty = Dimension::named("ty"), tz = Dimension::named("tz");
    // A unit cube [0,1]^3 minus a corner slab, so orientation matters.
    Set body = Set::intersect(std::vector<Set>{Set::flat({{X, -1}}, 0), Set::flat({{X, 1}}, -1),
                                               Set::flat({{Y, -1}}, 0), Set::flat({{Y, 1}}, -1),
                                               Set::flat({{Z, -1}}, 0), Set::flat({{Z, 1}}, -1),
                                               !Set::flat({{X, 1}, {Y, 1}, {Z, 1}}, -2.5)});
    Set omni = sweepRotateAxes(body, {X, Y, Z}, {{Axis::Z, phi}, {Axis::Y, th}, {Axis::Z, psi}});
    omni = sweepTranslate(sweepTranslate(sweepTranslate(omni, X, tx), Y, ty), Z, tz);
    const Set pose = sweepPose(body, {X, Y, Z}, {{Axis::X, tx}, {Axis::Y, ty}, {Axis::Z, tz}},
                               {{Axis::Z, phi}, {Axis::Y, th}, {Axis::Z, psi}});
    RandomSets random(61);
    int checked = 0;
    for (int k = 0; k < 400; ++k) {
        const Eigen::Vector3d pBody = randomVector(random, 0, 1);
        const Eigen::Vector3d t = randomVector(random);
        const double a = random.uniform(-3, 3), b = random.uniform(0, 3), c = random.uniform(-3, 3);
        const Eigen::Vector3d pWorld =
            t + rotation({{Axis::Z, a}, {Axis::Y, b}, {Axis::Z, c}}) * pBody;
        Point q = spatial(pWorld);
        q.set(phi, a);
        q.set(th, b);
        q.set(psi, c);
        q.set(tx, t.x());
        q.set(ty, t.y());
        q.set(tz, t.z());
        const double bodyValue = evaluate(body, spatial(pBody));
        if (std::abs(bodyValue) < 1e-9) continue;
        ++checked;
        EXPECT_EQ(sign(evaluate(omni, q)), sign(bodyValue));
        EXPECT_EQ(sign(evaluate(pose, q)), sign(bodyValue));
    }
    EXPECT_GT(checked, 300);
}

TEST(SweepRotateAxes, ZAxisSequenceEqualsPlaneRotation) {
    const Dimension theta = Dimension::named("theta");
    RandomSets random(71);
    const Set body = random.set({X, Y, Z}, {});
    const Set a = sweepRotateAxes(body, {X, Y, Z}, {{Axis::Z, theta}});
    const Set b = sweepRotatePlane(body, X, Y, theta);
    EXPECT_EQ(a, b); // one canonical DAG
}

TEST(Sweep, SharedSubTreeStaysOneNode) {
    const Dimension theta = Dimension::named("theta");
    RandomSets random(81);
    RandomSetOptions options;
    options.flats = 30;
    const Set t = random.set({X, Y}, options);
    const Set f3 = random.flat({X, Y}, options), f4 = random.flat({X, Y}, options);
    const Set s = (t | f3) & (t | f4);
    const Set swept = sweepRotatePlane(s, X, Y, theta);
    const Set sweptT = sweepRotatePlane(t, X, Y, theta);
    const Set swept3 = sweepRotatePlane(f3, X, Y, theta);
    const Set swept4 = sweepRotatePlane(f4, X, Y, theta);
    // sweep(t) appears once: the total is at most its nodes, the two flats' and 3 booleans.
    EXPECT_LE(swept.nodeCount(), sweptT.nodeCount() + swept3.nodeCount() + swept4.nodeCount() + 3);
    EXPECT_GT(2 * sweptT.nodeCount(), swept.nodeCount());
}

TEST(Sweep, SinAndCosAreBuiltOncePerSweep) {
    const Dimension phi = Dimension::named("phi"), th = Dimension::named("theta"),
                    psi = Dimension::named("psi");
    RandomSets random(91);
    RandomSetOptions options;
    options.flats = 100;
    const Set swept = sweepRotateAxes(random.set({X, Y, Z}, options), {X, Y, Z},
                                      {{Axis::Z, phi}, {Axis::Y, th}, {Axis::Z, psi}});
    // Rewriting the leaves leaves no flat in x, y, z; one sin and one cos per angle.
    EXPECT_EQ(swept.flatCount(), 0u);
    EXPECT_EQ(countOps(swept, Op::Sin), 3u);
    EXPECT_EQ(countOps(swept, Op::Cos), 3u);
    // At zero angles the sweep is the identity: the slice agrees with the body.
    const Set body = random.set({X, Y, Z}, options);
    const Set atZero =
        slice(sweepRotateAxes(body, {X, Y, Z}, {{Axis::Z, phi}, {Axis::Y, th}, {Axis::Z, psi}}),
              Point{{phi, 0.0}, {th, 0.0}, {psi, 0.0}});
    for (int k = 0; k < 200; ++k) {
        const Point p = random.point({X, Y, Z});
        expectSameSign(evaluate(body, p), evaluate(atZero, p));
    }
}

TEST(Sweep, RejectsCoincidentDimensions) {
    EXPECT_THROW((void)sweepTranslate(Set::flat({{X, 1}}, 0), X, X), std::invalid_argument);
    EXPECT_THROW((void)sweepRotatePlane(Set::flat({{X, 1}}, 0), X, Y, X), std::invalid_argument);
    EXPECT_THROW((void)sweepRotateAxes(Set::flat({{X, 1}}, 0), {X, Y, Z}, {{Axis::Z, Y}}),
                 std::invalid_argument);
}

TEST(SweepTranslate, SeveralAtOnceEqualsOneAfterAnother) {
    const Dimension tx = Dimension::named("tx"), ty = Dimension::named("ty"),
                    tx2 = Dimension::named("tx2");
    RandomSets random(97);
    RandomSetOptions options;
    options.flats = 20;
    options.arithmetic = true;
    const Set body = random.set({X, Y, Z}, options);
    const Set once = sweepTranslate(body, {{X, tx}, {Y, ty}, {X, tx2}});
    for (int k = 0; k < 300; ++k) {
        const Point p = random.point({X, Y, Z, tx, ty, tx2});
        Point inverted = p;
        inverted.set(X, p[X] - p[tx] - p[tx2]);
        inverted.set(Y, p[Y] - p[ty]);
        expectSameSign(evaluate(body, inverted), evaluate(once, p));
    }
    EXPECT_THROW((void)sweepTranslate(body, {{X, Y}, {Y, tx}}), std::invalid_argument);
}
