#pragma once
// Symbolic rigid poses: a pose as a product of elementary transforms whose amounts are affine in
// the C-space dimensions. This is what lets one contact-constraint construction serve every pair
// of bodies docs/scene-format.md lists (thesis ch. 6–8):
//
//   nomad (docs/scene-format.md)          Trans(Σ q_i e_axis) · R_1(q_1) … R_k(q_k)
//   link i (docs/scene-format.md)         Trans(base) O_0 J_0(q_0) Trans(next_0) O_1 J_1(q_1) …
//   J_i(q_i)
//                                          O_k = Trans(t_k) R_1(a_1) … a fixed origin: constant
//                                          angles, so a constant rotation is a constant matrix
//   body a seen from body b  F_b⁻¹ F_a, with the common prefix of the two chains cancelled
//
// The last line is the thesis's "change of perspective" (§7.3, §8.3): one body is kept static
// and the other moves relative to it. For links of one manipulator the shared joints cancel, so
// link j relative to link i depends only on joints i+1 … j; for two nomads the absolute
// orientations become relative ones (R_z(θa − θb) in 2-D, R_bᵀ R_a as a product of axis
// rotations in 3-D). Adjacent rotations about the same axis merge into one with the summed angle
// (cumulative joint angles of §8.3), adjacent translations add.
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/set.hpp"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace orienteer::mapmakers {

/// c + Σ coef_d · p_d over C-space dimensions.
struct LinearExpr {
    std::map<kernel::Dimension, double> coef; ///< no zero entries
    double constant = 0;

    static LinearExpr of(kernel::Dimension d, double scale = 1.0);
    static LinearExpr value(double c);
    bool isZero() const { return coef.empty() && constant == 0; }
    bool isConstant() const { return coef.empty(); }
    LinearExpr operator+(const LinearExpr& o) const;
    LinearExpr operator-() const;
    LinearExpr scaled(double s) const;
    bool operator==(const LinearExpr& o) const = default;
    /// As a kernel expression (var for a bare dimension, so single-DOF angles stay `var`).
    kernel::Set toSet() const;
};

/// A rotation about a unit axis by an affine angle (a constant one for a fixed origin), or a
/// translation by an affine vector. An axis that is not a coordinate axis (a joint about a
/// vector) is turned by Rodrigues' formula I + sin φ K + (1 − cos φ) K², still linear in cos φ
/// and sin φ.
struct ChainElement {
    enum class Kind { Rotate, Translate } kind = Kind::Translate;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(); ///< Rotate: unit vector
    LinearExpr angle;                                ///< Rotate
    std::array<LinearExpr, 3> shift = {};            ///< Translate
    /// Rotate: the coordinate axis when `axis` is exactly e_x, e_y or e_z.
    std::optional<Axis> coordinateAxis() const;
    bool operator==(const ChainElement& o) const {
        return kind == o.kind && axis == o.axis && angle == o.angle && shift == o.shift;
    }
};

/// p ↦ E_1 E_2 … E_n p. Ranges of the dimensions it uses travel with it (for bounds).
class PoseChain {
  public:
    PoseChain() = default;

    /// The nomad pose of docs/scene-format.md "Nomads and their DOFs" over
    /// Dimension::named(dof.fullName).
    static PoseChain nomad(const std::vector<Dof>& dofs);
    /// The frame F_link (docs/scene-format.md "Manipulators") of one manipulator link.
    static PoseChain link(const Manipulator& arm, const std::vector<Dof>& armDofs,
                          std::size_t link);
    /// The pose of body `a` in the frame of body `b`: b⁻¹ a, common prefix cancelled.
    static PoseChain relative(const PoseChain& b, const PoseChain& a);

    void rotate(Axis axis, const LinearExpr& angle);
    void rotate(const Eigen::Vector3d& unitAxis, const LinearExpr& angle);
    void translate(const std::array<LinearExpr, 3>& shift);
    void translate(const Eigen::Vector3d& shift);
    PoseChain inverse() const;

    const std::vector<ChainElement>& elements() const { return elements_; }
    bool isIdentity() const { return elements_.empty(); }
    /// Range of a dimension the chain uses (from the DOFs it was made of).
    const std::map<kernel::Dimension, std::pair<double, double>>& ranges() const { return ranges_; }
    void setRange(kernel::Dimension d, double lo, double hi) { ranges_[d] = {lo, hi}; }

    /// Largest |translation| over the ranges (rotations keep lengths, so a sum of bounds).
    double maxTranslation() const;
    /// Box that the translation part lies in over the ranges (exact per element where no
    /// rotation precedes it, a ball bound otherwise).
    std::pair<Eigen::Vector3d, Eigen::Vector3d> translationBounds() const;
    /// Numeric pose at a point (for tests): p ↦ R p + t.
    std::pair<Eigen::Matrix3d, Eigen::Vector3d>
    evaluate(const std::map<kernel::Dimension, double>& values) const;

  private:
    void push(ChainElement e); ///< with merging of like neighbours and dropping identities
    double shiftBound(const ChainElement& translation) const;
    std::vector<ChainElement> elements_;
    std::map<kernel::Dimension, std::pair<double, double>> ranges_;
};

/// Range of values of `e` over the box `ranges`.
std::pair<double, double> bounds(const LinearExpr& e,
                                 const std::map<kernel::Dimension, std::pair<double, double>>& r);

} // namespace orienteer::mapmakers
