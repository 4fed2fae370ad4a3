#pragma once
// Sets and primitives of svLis-m (thesis §3.2.4–3.2.7, §3.4.4–3.4.8) as one hash-consed DAG.
//
// Sign convention (svLis, thesis eq. 3.1): a set's potential is negative in SOLID, positive in
// AIR and zero on the SURFACE. A flat (linear halfspace) n·p + d ≤ 0 is stored with n
// normalised, so its potential is the signed Euclidean distance. Booleans: union = min,
// intersection = max, complement = negation. Arithmetic may appear above booleans (§3.4.5).
//
// Sharing invariant: nodes are hash-consed in a process-wide table, so two structurally equal
// expressions are the *same* node (pointer-equal); repeated sub-trees of Type C constraints or
// sweeps are stored once. Nodes are immutable and may be shared between threads.
#include "orienteer/kernel/dimension.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace orienteer::kernel {

enum class Op : std::uint8_t {
    // leaves
    Constant, ///< value
    Var,      ///< the coordinate of one dimension (a primitive, not a set: non-normalised)
    Flat,     ///< sum(normal_i * p[dim_i]) + offset, normal of unit length
    // unary
    Neg,
    Abs,
    Sin,
    Cos,
    Sqrt,
    Ssqrt,
    Pow, ///< child ^ exponent (positive integer)
    // binary arithmetic
    Add,
    Sub,
    Mul,
    Div,
    // booleans (binary; n-ary unions/intersections are balanced binary trees of these)
    Min, ///< union
    Max, ///< intersection
};

/// One term of a flat: coefficient of a dimension.
struct FlatTerm {
    Dimension dim;
    double coefficient;
    bool operator==(const FlatTerm&) const = default;
};

class Node;
using NodePtr = std::shared_ptr<const Node>;

/// An immutable DAG node. Construct only through Set's factory functions (hash-consing).
/// Its own weak reference (enable_shared_from_this) is what the hash-consing table hands out a
/// new reference from, so the table's slot is one pointer (kernel/src/set.cpp). Allocated with
/// its shared_ptr control block by make_shared.
class Node : public std::enable_shared_from_this<Node> {
  public:
    Op op() const { return op_; }
    double value() const { return value_; }         ///< Constant: value; Flat: offset
    unsigned exponent() const { return exponent_; } ///< Pow
    Dimension var() const { return terms_[0].dim; } ///< Var
    std::span<const FlatTerm> terms() const { return {terms_.get(), termCount_}; } ///< Flat
    const NodePtr& a() const { return a_; } ///< first child (unary and binary ops)
    const NodePtr& b() const { return b_; } ///< second child (binary ops)
    std::size_t hash() const { return hash_; }

    // Implementation detail of hash-consing; use the Set factories.
    Node(Op op, double value, unsigned exponent, std::vector<FlatTerm> terms, NodePtr a, NodePtr b);
    /// Leaves the hash-consing table, then releases the children without recursing once per
    /// level of a deep DAG (kernel/src/set.cpp).
    ~Node();
    Node(const Node&) = delete;
    Node& operator=(const Node&) = delete;

  private:
    friend struct NodeTable;
    struct FreeTerms { // raw storage: FlatTerm has no default constructor (nor needs a destructor)
        void operator()(FlatTerm* p) const noexcept { ::operator delete(p); }
    };
    // 80 bytes: with make_shared's control block, one 112-byte malloc chunk (a separate control
    // block was one more of 32). A map holds up to millions of these.
    double value_;
    std::size_t hash_;
    NodePtr a_, b_;
    std::unique_ptr<FlatTerm[], FreeTerms> terms_; ///< Flat: by dimension; Var: its dimension
    unsigned exponent_;
    std::uint16_t termCount_;
    Op op_;
    bool interned_ = false; ///< in the table (not a candidate found equal to a node there)
};

/// A handle on a DAG node: a set (when used as one) or a primitive expression. Cheap to copy.
class Set {
  public:
    Set(); ///< the constant 0 (an empty-interior "surface everywhere" set; rarely wanted)
    explicit Set(NodePtr node);

    // --- leaves ---
    static Set constant(double value);
    static Set all();  ///< SOLID everywhere (constant -1)
    static Set none(); ///< AIR everywhere (constant +1)
    static Set var(Dimension d);
    /// The halfspace normal·p + offset ≤ 0. The normal is normalised (offset scaled with it);
    /// zero coefficients are dropped. Throws std::invalid_argument for a zero normal.
    static Set flat(std::vector<FlatTerm> normal, double offset);

    // --- booleans (thesis §3.2.7) ---
    friend Set operator|(const Set& a, const Set& b);           ///< union (min)
    friend Set operator&(const Set& a, const Set& b);           ///< intersection (max)
    friend Set operator!(const Set& a);                         ///< complement (negation)
    static Set unite(std::span<const Set> sets);                ///< balanced; none() when empty
    static Set intersect(std::span<const Set> sets);            ///< balanced; all() when empty
    friend Set difference(const Set& a, const Set& b);          ///< a ∩ !b
    friend Set symmetricDifference(const Set& a, const Set& b); ///< (a − b) ∪ (b − a)

    // --- arithmetic (primitives, thesis §3.2.5) ---
    friend Set operator+(const Set& a, const Set& b);
    friend Set operator-(const Set& a, const Set& b);
    friend Set operator*(const Set& a, const Set& b);
    friend Set operator/(const Set& a, const Set& b);
    friend Set operator-(const Set& a);
    friend Set abs(const Set& a); ///< 'thin' set (§3.2.6, §3.4.8)
    friend Set sin(const Set& a);
    friend Set cos(const Set& a);
    friend Set sqrt(const Set& a);
    friend Set ssqrt(const Set& a);
    friend Set pow(const Set& a, unsigned exponent);

    const NodePtr& node() const { return node_; }
    Op op() const { return node_->op(); }
    bool isConstant() const { return node_->op() == Op::Constant; }
    /// Pointer identity; by hash-consing, equal to structural equality.
    friend bool operator==(const Set& a, const Set& b) { return a.node_ == b.node_; }

    /// Number of distinct DAG nodes reachable (shared nodes counted once).
    std::size_t nodeCount() const;
    /// Number of distinct Flat leaves reachable ("flats" of thesis Tables 6.1–6.4).
    std::size_t flatCount() const;
    /// Dimensions this set depends on, in index order.
    std::vector<Dimension> dimensions() const;

  private:
    NodePtr node_;
};

/// Nodes alive in the process-wide hash-consing table. A node leaves the table when the last
/// Set or NodePtr holding it goes, so this falls back as maps are dropped (for tests of a
/// long-running process).
std::size_t liveNodeCount();

/// The set `op` makes of its children through the public factories (so hash-consing and the
/// factories' simplifications apply): `b` is ignored by unary ops, `exponent` by all but Pow.
/// The one place that maps an operator node back to its factory (DAG rewrites, deserialisation,
/// tapes); leaves throw std::logic_error.
Set applyOp(Op op, const Set& a, const Set& b, unsigned exponent);

/// x^n by binary exponentiation in round-to-nearest: the value every point evaluator gives Pow.
/// The interval pow rounds the same sequence of products outward, so by monotonicity of
/// rounding its bounds contain this value.
inline double powInt(double x, unsigned n) {
    double result = 1;
    bool negative = x < 0 && (n & 1u);
    double base = x < 0 ? -x : x;
    while (n) {
        if (n & 1u) result *= base;
        n >>= 1u;
        if (n) base *= base;
    }
    return negative ? -result : result;
}

/// Signed square root, the value of Ssqrt: −√(−x) below 0.
inline double ssqrtValue(double x) {
    return x < 0 ? -__builtin_sqrt(-x) : __builtin_sqrt(x);
}

} // namespace orienteer::kernel
