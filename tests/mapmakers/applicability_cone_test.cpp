// Thesis §6.5: C-space obstacles of unbounded convex obstacle pieces (a floor, a wedge, an
// unbounded polygon / corner) built with applicability conditions, against ground truth that
// knows nothing of them: the same piece clipped to a box far beyond the nomad's reach, judged by
// the numeric separating-axis oracle of tests/util/polytope_oracle.hpp on posed geometry.
#include "orienteer/mapmakers/precise/applicability_cone.hpp"

#include "orienteer/kernel/eval_point.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/tape.hpp"

#include "util/polytope_oracle.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>

namespace orienteer::mapmakers {
namespace {

const double kPi = 3.141592653589793;

Halfspace halfspace(Eigen::Vector3d n, double offset) {
    const double len = n.norm();
    return Halfspace{n / len, offset / len};
}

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

// Pose of docs/scene-format.md "Nomads and their DOFs", computed numerically: t = Σ translations, R
// = product of axis rotations.
Eigen::Matrix3d rotationOf(const std::vector<Dof>& dofs, const std::vector<double>& q) {
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (std::size_t i = 0; i < dofs.size(); ++i)
        if (dofs[i].type == DofType::Rotate) {
            const Eigen::Vector3d axis = dofs[i].axis == Axis::X   ? Eigen::Vector3d::UnitX()
                                         : dofs[i].axis == Axis::Y ? Eigen::Vector3d::UnitY()
                                                                   : Eigen::Vector3d::UnitZ();
            r = r * Eigen::AngleAxisd(q[i], axis).toRotationMatrix();
        }
    return r;
}

struct Outcome {
    std::size_t samples = 0, prohibited = 0, disagreements = 0, far = 0;
};

// Sign of the applicability-cone obstacle vs the oracle on the clipped piece, at random
// configurations; a disagreement is "far" when the oracle puts it more than 1e-6 from contact.
Outcome compare(const UnboundedPiece& piece, const ConvexPiece& nomad, const std::vector<Dof>& dofs,
                std::size_t n, unsigned seed, ApplicabilityCounts* counts = nullptr) {
    const NomadMotion motion(piece.dims, dofs);
    const kernel::Set set = applicabilityObstacle(piece, nomad, motion, counts);
    const kernel::Tape tape = kernel::Tape::compile(set);
    kernel::PointEvaluator eval;
    ConvexPiece clipped;
    clipped.halfspaces = piece.halfspaces;
    for (int k = 0; k < piece.dims; ++k)
        for (double s : {1.0, -1.0}) {
            Eigen::Vector3d nrm = Eigen::Vector3d::Zero();
            nrm[k] = s;
            clipped.halfspaces.push_back(Halfspace{nrm, -60.0}); // |x_k| ≤ 60 ≫ reach (≤ 6)
        }
    EXPECT_TRUE(finishPolytope(clipped, piece.dims));
    std::mt19937 rng(seed);
    Outcome o;
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<double> q;
        kernel::Point p;
        Eigen::Vector3d t = Eigen::Vector3d::Zero();
        for (std::size_t k = 0; k < dofs.size(); ++k) {
            q.push_back(std::uniform_real_distribution<double>(dofs[k].lo, dofs[k].hi)(rng));
            p.set(motion.dimension(k), q.back());
            if (dofs[k].type == DofType::Translate) t[static_cast<int>(dofs[k].axis)] += q.back();
        }
        const double truth = test::posedSeparation(clipped, nomad, t, rotationOf(dofs, q));
        const double value = eval.eval(tape, p);
        ++o.samples;
        o.prohibited += truth < 0;
        if ((truth < 0) == (value < 0)) continue;
        ++o.disagreements;
        if (std::abs(truth) > 1e-6) {
            if (o.far++ < 5)
                ADD_FAILURE() << "far disagreement: map " << value << ", oracle " << truth;
        }
    }
    return o;
}

void expectAgreement(const UnboundedPiece& piece, const ConvexPiece& nomad,
                     const std::vector<Dof>& dofs, unsigned seed) {
    ApplicabilityCounts c;
    const Outcome o = compare(piece, nomad, dofs, 20000, seed, &c);
    EXPECT_GT(o.prohibited, o.samples / 50) << "too few prohibited samples";
    EXPECT_LT(o.prohibited, o.samples - o.samples / 50) << "too few safe samples";
    EXPECT_EQ(o.far, 0u);
    EXPECT_LE(o.disagreements, o.samples / 1000);
}

ConvexPiece rectangle() {
    return test::boxPiece({-1, -0.5, 0}, {1, 0.5, 0}, 2);
}
ConvexPiece cuboid() {
    return test::boxPiece({-1, -0.5, -0.3}, {1, 0.5, 0.3}, 3);
}
std::vector<Dof> xyTheta() {
    return {dof("x", DofType::Translate, Axis::X, -4, 4),
            dof("y", DofType::Translate, Axis::Y, -4, 4),
            dof("theta", DofType::Rotate, Axis::Z, -kPi, kPi)};
}
std::vector<Dof> xyzEuler() {
    return {dof("x", DofType::Translate, Axis::X, -3, 3),
            dof("y", DofType::Translate, Axis::Y, -3, 3),
            dof("z", DofType::Translate, Axis::Z, -3, 3),
            dof("phi", DofType::Rotate, Axis::Z, -kPi, kPi),
            dof("theta", DofType::Rotate, Axis::Y, -kPi, kPi),
            dof("psi", DofType::Rotate, Axis::Z, -kPi, kPi)};
}

TEST(ApplicabilityCone, Floor2d) {
    const UnboundedPiece floor{{halfspace({0, 1, 0}, 1)}, 2}; // y ≤ −1
    expectAgreement(floor, rectangle(), xyTheta(), 1);
}

TEST(ApplicabilityCone, Wedge2d) {
    // below y = −|x|/2 − 1: one vertex, two unbounded edges
    const UnboundedPiece wedge{{halfspace({0.5, 1, 0}, 1), halfspace({-0.5, 1, 0}, 1)}, 2};
    expectAgreement(wedge, rectangle(), xyTheta(), 2);
}

TEST(ApplicabilityCone, UnboundedPolygonWithTwoVertices) {
    const UnboundedPiece p{
        {halfspace({0, 1, 0}, 1), halfspace({1, 0, 0}, -2), halfspace({1, -1, 0}, -4)}, 2};
    ApplicabilityCounts c;
    compare(p, rectangle(), xyTheta(), 1, 1, &c);
    EXPECT_EQ(c.minimalFaces, 2u);
    EXPECT_EQ(c.recessionRays, 2u);
    expectAgreement(p, rectangle(), xyTheta(), 3);
}

TEST(ApplicabilityCone, TranslationOnlyKeepsOnlyApplicableTerms) {
    const UnboundedPiece wedge{{halfspace({0.5, 1, 0}, 1), halfspace({-0.5, 1, 0}, 1)}, 2};
    std::vector<Dof> xy = {dof("x", DofType::Translate, Axis::X, -4, 4),
                           dof("y", DofType::Translate, Axis::Y, -4, 4)};
    expectAgreement(wedge, rectangle(), xy, 4);
}

TEST(ApplicabilityCone, Floor3dWithEulerAngles) {
    const UnboundedPiece floor{{halfspace({0, 0, 1}, 1)}, 3}; // z ≤ −1
    ApplicabilityCounts c;
    compare(floor, cuboid(), xyzEuler(), 1, 1, &c);
    EXPECT_EQ(c.linealityDims, 2u);
    expectAgreement(floor, cuboid(), xyzEuler(), 5);
}

TEST(ApplicabilityCone, Wedge3dAlongALine) {
    // z ≤ −0.7|x| − 0.5 for every y: no vertex, lineality along y
    const UnboundedPiece wedge{{halfspace({0.7, 0, 1}, 0.5), halfspace({-0.7, 0, 1}, 0.5)}, 3};
    ApplicabilityCounts c;
    compare(wedge, cuboid(), xyzEuler(), 1, 1, &c);
    EXPECT_EQ(c.linealityDims, 1u);
    EXPECT_GT(c.typeC, 0u);
    expectAgreement(wedge, cuboid(), xyzEuler(), 6);
}

TEST(ApplicabilityCone, Corner3d) {
    // x ≤ 1, y ≤ 1, z ≤ 1: one vertex, three unbounded edges
    const UnboundedPiece corner{
        {halfspace({1, 0, 0}, -1), halfspace({0, 1, 0}, -1), halfspace({0, 0, 1}, -1)}, 3};
    expectAgreement(corner, cuboid(), xyzEuler(), 7);
}

TEST(ApplicabilityCone, EmptyIntersectionIsRefused) {
    const UnboundedPiece empty{{halfspace({0, 1, 0}, 1), halfspace({0, -1, 0}, 1)}, 2};
    EXPECT_THROW(applicabilityObstacle(empty, rectangle(), NomadMotion(2, xyTheta())),
                 UnboundedPieceError);
}

} // namespace
} // namespace orienteer::mapmakers
