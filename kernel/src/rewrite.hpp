#pragma once
// Shared machinery of the set operations (slice, substitute, sweeps): a memoised rewrite of a
// DAG in which every distinct node is rebuilt once, so sub-trees shared in the input stay shared
// in the output (thesis §5.3.2: "repeats of sub-trees are each replaced by a pointer").
//
// Sign context. Membership depends only on the sign of the root's potential. Below the root, a
// node's sign alone decides its parent's sign when the parent is a boolean (min, max), a
// negation, abs, a product, a quotient, sqrt, ssqrt or a power, and only the parent's sign
// matters. Such a node is "sign-only": the rewrite may replace it by any expression of the same
// sign everywhere (a flat renormalised over fewer or more dimensions, a positive multiple, a
// union with AIR dropped). Every other node ("value" context: below +, −, sin, cos, or shared with
// such a path) keeps its potential exactly.
#include "orienteer/kernel/set.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace orienteer::kernel::detail {

class SignContext {
  public:
    explicit SignContext(const Set& root);
    /// Every node reachable from the root once, children before parents, root last.
    const std::vector<NodePtr>& order() const { return order_; }
    /// Whether only the sign of order()[i] matters.
    bool signOnly(std::size_t i) const { return signOnly_[i] != 0; }
    /// Position in order() of the first (0) or second (1) child of order()[i].
    std::uint32_t child(std::size_t i, int which) const { return children_[i][which]; }

  private:
    std::vector<NodePtr> order_;
    std::vector<std::array<std::uint32_t, 2>> children_;
    std::vector<std::uint8_t> signOnly_;
};

// Builders that fold constants and identities (x+0, 1·x, −(−x), ...) exactly; with
// signOnly also the sign-preserving ones (c·x → x for c > 0, min(AIR, x) → x, ...).
Set add(const Set& a, const Set& b);
Set sub(const Set& a, const Set& b);
Set mul(const Set& a, const Set& b);
Set neg(const Set& a);
Set scaled(double factor, const Set& a); ///< factor·a, folded
/// The node `original` with its children replaced by a (and b), folded.
Set rebuild(const Node& original, const Set& a, const Set& b, bool signOnly);

/// The image of one coordinate under a substitution: p_d ↦ Σ coefficient_k · p_k + constant,
/// where coefficients and constant are expressions (often constants) in any dimensions.
struct AffineImage {
    std::vector<std::pair<Dimension, Set>> coefficients;
    Set constant = Set::constant(0.0);
};
using DimensionMap = std::unordered_map<Dimension, AffineImage>;

/// Simultaneous substitution of every mapped coordinate, memoised over the DAG. A flat stays a
/// flat when every coefficient it receives is a constant; otherwise it becomes
/// Σ coefficient_k · var(k) + (flat of the constant part) + Σ n_d · constant_d (thesis Figure
/// 5.2). Constants fold; booleans over constants simplify where only the sign matters.
Set substituteAffine(const Set& root, const DimensionMap& map);

/// An expression split into its affine part Σ terms·p + constant and a remainder (any other
/// sub-expression, summed), so that value(e) = affine(p) + remainder(p) exactly.
struct LinearDecomposition {
    std::vector<std::pair<Dimension, double>> terms;
    double constant = 0.0;
    std::optional<Set> remainder;
};
LinearDecomposition decompose(const Set& expression);
/// The image of a coordinate replaced by `expression`, with its affine part made explicit.
AffineImage imageOf(const Set& expression);

} // namespace orienteer::kernel::detail
