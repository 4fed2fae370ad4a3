// Contact constraints (thesis §6.2–6.6) of single convex pairs against a numeric
// separating-axis oracle (tests/util/polytope_oracle.hpp) on many random configurations.
#include "orienteer/mapmakers/precise/contact_constraint.hpp"

#include "orienteer/kernel/eval_point.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/tape.hpp"

#include "util/polytope_oracle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace orienteer::mapmakers {
namespace {

using test::boxPiece;
using test::polygonPiece;
using test::posedSeparation;

Dof dof(const std::string& name, DofType type, Axis axis, double lo, double hi) {
    Dof d;
    d.name = name;
    d.fullName = "nomad." + name;
    d.type = type;
    d.axis = axis;
    d.lo = lo;
    d.hi = hi;
    return d;
}

Eigen::Matrix3d poseRotation(const NomadMotion& m, const std::vector<double>& q) {
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (std::size_t i : m.rotations())
        r = r * axisRotation(m.dofs()[i].axis, q[i]);
    return r;
}

Eigen::Vector3d poseTranslation(const NomadMotion& m, const std::vector<double>& q) {
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < q.size(); ++i)
        if (m.dofs()[i].type == DofType::Translate) t += q[i] * axisVector(m.dofs()[i].axis);
    return t;
}

struct Agreement {
    int samples = 0, disagreements = 0, prohibited = 0;
    double worstOracleMagnitude = 0; ///< |oracle separation| at the worst disagreement
    double maxValueError = 0;        ///< |map potential − oracle| where the oracle is < 0
};

// The map potential and the oracle separation must agree in sign except within 1e-6 of contact;
// inside the obstacle the potential is minus the penetration depth, so values agree too.
Agreement compare(const ConvexPiece& obstacle, const ConvexPiece& nomad, const NomadMotion& m,
                  int samples, unsigned seed) {
    const kernel::Set set = convexPairObstacle(obstacle, nomad, m);
    kernel::PointEvaluator eval(kernel::Tape::compile(set));
    std::mt19937 rng(seed);
    Agreement a;
    for (int s = 0; s < samples; ++s) {
        std::vector<double> q;
        kernel::Point p;
        for (std::size_t i = 0; i < m.dofs().size(); ++i) {
            std::uniform_real_distribution<double> u(m.dofs()[i].lo, m.dofs()[i].hi);
            q.push_back(u(rng));
            p.set(m.dimension(i), q.back());
        }
        const double truth =
            posedSeparation(obstacle, nomad, poseTranslation(m, q), poseRotation(m, q));
        const double v = eval.eval(p);
        ++a.samples;
        if (truth < 0) ++a.prohibited;
        if ((truth < 0) != (v < 0)) {
            ++a.disagreements;
            a.worstOracleMagnitude = std::max(a.worstOracleMagnitude, std::abs(truth));
        }
        if (truth < 0 && v < 0) a.maxValueError = std::max(a.maxValueError, std::abs(v - truth));
    }
    return a;
}

void expectAgreement(const Agreement& a) {
    EXPECT_GT(a.prohibited, a.samples / 50) << "too few prohibited samples to test anything";
    EXPECT_LT(a.prohibited, a.samples - a.samples / 50) << "too few safe samples";
    EXPECT_LE(a.disagreements, a.samples / 1000);
    EXPECT_LE(a.worstOracleMagnitude, 1e-6);
    EXPECT_LT(a.maxValueError, 1e-6) << "inside, the potential is minus the penetration depth";
}

constexpr double kPi = std::numbers::pi;

TEST(ContactConstraint, RectanglesTranslationOnlyIsTheMinkowskiSum) {
    const auto obstacle = boxPiece({2, -1, 0}, {4, 1, 0}, 2);
    const auto nomad = boxPiece({-1, -0.5, 0}, {1, 0.5, 0}, 2);
    const NomadMotion m(2, {dof("x", DofType::Translate, Axis::X, -2, 8),
                            dof("y", DofType::Translate, Axis::Y, -4, 4)});
    const auto a = compare(obstacle, nomad, m, 10000, 1);
    expectAgreement(a);
    EXPECT_LT(a.maxValueError, 1e-9);
    // Minkowski sum of the box [2,4]x[-1,1] and the reflected nomad: [1,5]x[-1.5,1.5].
    const kernel::Set set = convexPairObstacle(obstacle, nomad, m);
    auto at = [&](double x, double y) {
        return kernel::evaluate(set, kernel::Point{{m.dimension(0), x}, {m.dimension(1), y}});
    };
    EXPECT_NEAR(at(3, 0), -1.5, 1e-12);
    EXPECT_NEAR(at(1, 0), 0, 1e-12);
    EXPECT_NEAR(at(0.5, 0), 0.5, 1e-12);
    EXPECT_NEAR(at(3, 1.5), 0, 1e-12);
}

TEST(ContactConstraint, RectanglesWithRotationMatchOracle) {
    const auto obstacle = boxPiece({2, -1, 0}, {4, 1, 0}, 2);
    const auto nomad = boxPiece({-1, -0.5, 0}, {1, 0.5, 0}, 2);
    const NomadMotion m(2, {dof("x", DofType::Translate, Axis::X, -1, 7),
                            dof("y", DofType::Translate, Axis::Y, -3, 3),
                            dof("theta", DofType::Rotate, Axis::Z, -kPi, kPi)});
    const auto a = compare(obstacle, nomad, m, 10000, 2);
    expectAgreement(a);
    EXPECT_LT(a.maxValueError, 1e-9);
}

TEST(ContactConstraint, RandomConvexPolygonsWithRotationMatchOracle) {
    std::mt19937 rng(7);
    for (int round = 0; round < 5; ++round) {
        auto randomPolygon = [&](Eigen::Vector2d centre, double radius, int n) {
            std::uniform_real_distribution<double> jitter(0.6, 1.0);
            std::vector<Eigen::Vector2d> v;
            for (int i = 0; i < n; ++i) {
                const double a = 2 * kPi * (i + 0.3 * jitter(rng)) / n;
                v.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
            }
            return polygonPiece(v); // points on a circle in angle order: convex, CCW
        };
        const auto obstacle = randomPolygon({3, 0.5}, 1.5, 3 + round);
        const auto nomad = randomPolygon({0.3, -0.2}, 1.0, 6 - round);
        const NomadMotion m(2, {dof("x", DofType::Translate, Axis::X, -1, 7),
                                dof("y", DofType::Translate, Axis::Y, -3, 4),
                                dof("theta", DofType::Rotate, Axis::Z, -kPi, kPi)});
        const auto a = compare(obstacle, nomad, m, 4000, 10 + round);
        expectAgreement(a);
        EXPECT_LT(a.maxValueError, 1e-9);
    }
}

// Flat counts against thesis Table 6.3 (2-D rows). The thesis keeps all 2mn halfspaces of the
// translational case and counts 6 flats a Type A and 2 a Type B term with rotation (8mn). This
// construction folds each union of parallel flats to its most solid member (n + m flats, the
// sides of the Minkowski sum) and writes a Type A term as cosθ·F1(t) + sinθ·F2(t) + b (two
// flats) and a Type B term as F(t) + α cosθ + β sinθ with F shared by all n terms of one obstacle
// face: 2mn + m flats. Generic (non-axis-aligned) polygons so no flats coincide.
TEST(ContactConstraint, FlatCountsOfTheTwoDimensionalCases) {
    const auto obstacle =
        polygonPiece({{0, 0}, {2, 0.3}, {2.5, 1.7}, {0.4, 2.2}, {-0.5, 1.1}}); // m=5
    const auto nomad = polygonPiece({{-1, -0.3}, {0.8, -0.6}, {1.1, 0.9}});    // n=3
    const NomadMotion trans(2, {dof("x", DofType::Translate, Axis::X, -5, 5),
                                dof("y", DofType::Translate, Axis::Y, -5, 5)});
    EXPECT_EQ(convexPairObstacle(obstacle, nomad, trans).flatCount(), 5u + 3u);
    const NomadMotion rot(2, {dof("x", DofType::Translate, Axis::X, -5, 5),
                              dof("y", DofType::Translate, Axis::Y, -5, 5),
                              dof("theta", DofType::Rotate, Axis::Z, -kPi, kPi)});
    ContactCounts counts;
    EXPECT_EQ(convexPairObstacle(obstacle, nomad, rot, {}, &counts).flatCount(), 2u * 5 * 3 + 5);
    EXPECT_EQ(counts.typeA, 15u);
    EXPECT_EQ(counts.typeB, 15u);
    EXPECT_EQ(counts.typeC, 0u);
}

NomadMotion motion3(std::vector<Dof> rotations, double range = 4) {
    std::vector<Dof> dofs{dof("x", DofType::Translate, Axis::X, -range + 3, range + 3),
                          dof("y", DofType::Translate, Axis::Y, -range, range),
                          dof("z", DofType::Translate, Axis::Z, -range, range)};
    for (auto& r : rotations)
        dofs.push_back(r);
    return NomadMotion(3, dofs);
}

Dof rot(const std::string& name, Axis axis) {
    return dof(name, DofType::Rotate, axis, -kPi, kPi);
}

TEST(ContactConstraint, CuboidsTranslationOnly) {
    const Eigen::Matrix3d tilt = axisRotation(Axis::X, 0.4) * axisRotation(Axis::Z, 0.3);
    const auto obstacle = boxPiece({2, -1, -1}, {4, 1, 1}, 3, tilt);
    const auto nomad = boxPiece({-1, -0.5, -0.3}, {1, 0.5, 0.3}, 3);
    const auto m = motion3({});
    ContactCounts counts;
    convexPairObstacle(obstacle, nomad, m, {}, &counts);
    EXPECT_EQ(counts.typeC, 9u); // 3 edge directions each, none parallel
    const auto a = compare(obstacle, nomad, m, 10000, 3);
    expectAgreement(a);
    EXPECT_LT(a.maxValueError, 1e-9);
}

// Axis-aligned cuboids translating: three of the nine edge-direction pairs are parallel for
// every configuration; kept, their zero cross products would make the obstacle empty.
TEST(ContactConstraint, ParallelEdgePairsAreDroppedNotZero) {
    const auto obstacle = boxPiece({2, -1, -1}, {4, 1, 1}, 3);
    const auto nomad = boxPiece({-1, -0.5, -0.3}, {1, 0.5, 0.3}, 3);
    const auto m = motion3({});
    ContactCounts counts;
    const kernel::Set set = convexPairObstacle(obstacle, nomad, m, {}, &counts);
    EXPECT_EQ(counts.parallelDropped, 3u);
    EXPECT_EQ(counts.typeC, 6u);
    const kernel::Point centre{{m.dimension(0), 3}, {m.dimension(1), 0}, {m.dimension(2), 0}};
    EXPECT_NEAR(kernel::evaluate(set, centre), -1.3, 1e-12); // penetration depth along z
    expectAgreement(compare(obstacle, nomad, m, 10000, 4));
}

TEST(ContactConstraint, CuboidsRotatingAboutZ) {
    const auto obstacle = boxPiece({2, -1, -1}, {4, 1, 1}, 3); // vertical edges ∥ nomad's for all θ
    const auto nomad = boxPiece({-1, -0.5, -0.3}, {1, 0.5, 0.3}, 3);
    const auto m = motion3({rot("theta", Axis::Z)});
    ContactCounts counts;
    const kernel::Set set = convexPairObstacle(obstacle, nomad, m, {}, &counts);
    EXPECT_EQ(counts.parallelDropped, 1u);
    // θ = 0 exactly: x and y edges are parallel at this orientation only; still prohibited.
    const kernel::Point centre{
        {m.dimension(0), 3}, {m.dimension(1), 0}, {m.dimension(2), 0}, {m.dimension(3), 0}};
    EXPECT_NEAR(kernel::evaluate(set, centre), -1.3, 1e-9);
    expectAgreement(compare(obstacle, nomad, m, 10000, 5));
    const auto tilted = boxPiece({2, -1, -1}, {4, 1, 1}, 3, axisRotation(Axis::Y, 0.5));
    expectAgreement(compare(tilted, nomad, m, 10000, 6));
}

TEST(ContactConstraint, CuboidsWithRollPitchRoll) {
    const auto obstacle = boxPiece({2, -1, -1}, {4, 1, 1}, 3);
    const auto nomad = boxPiece({-1, -0.5, -0.3}, {1, 0.5, 0.3}, 3);
    const auto m = motion3({rot("phi", Axis::Z), rot("theta", Axis::Y), rot("psi", Axis::Z)});
    const kernel::Set set = convexPairObstacle(obstacle, nomad, m);
    kernel::Point centre{{m.dimension(0), 3}};
    EXPECT_NEAR(kernel::evaluate(set, centre), -1.3, 1e-9) << "all angles 0: every edge parallel";
    const auto a = compare(obstacle, nomad, m, 10000, 7);
    expectAgreement(a);
    EXPECT_LT(a.maxValueError, 1e-6);
}

TEST(ContactConstraint, OtherAxisSequencesAndPartialDofs) {
    const auto obstacle = boxPiece({2, -1, -1}, {4, 1, 1}, 3, axisRotation(Axis::X, 0.2));
    const auto nomad = boxPiece({-1, -0.5, -0.3}, {1.5, 0.5, 0.3}, 3);
    expectAgreement(compare(obstacle, nomad,
                            motion3({rot("a", Axis::X), rot("b", Axis::Y), rot("c", Axis::Z)}),
                            10000, 8));
    // Only some DOFs: x and a pitch; y and z are absent (0), so the nomad slides along y = z = 0.
    const NomadMotion partial(3, {dof("x", DofType::Translate, Axis::X, 0, 6), rot("b", Axis::Y)});
    expectAgreement(compare(obstacle, nomad, partial, 10000, 9));
    // The DOFs listed in another order (rotation first) describe the same pose.
    const NomadMotion reordered(3, {rot("b", Axis::Y), dof("z", DofType::Translate, Axis::Z, -3, 3),
                                    dof("x", DofType::Translate, Axis::X, 0, 6)});
    expectAgreement(compare(obstacle, nomad, reordered, 10000, 10));
}

} // namespace
} // namespace orienteer::mapmakers
