#pragma once
// Internal helpers shared by the kernel's sources: the hash-consing table and DAG traversal.
#include "orienteer/kernel/set.hpp"

#include <bit>
#include <cstdint>
#include <vector>

namespace orienteer::kernel::detail {

/// The unique node with these fields (creating it if needed). No simplification is applied:
/// the caller guarantees the fields are canonical (Set factories, deserialisation).
NodePtr intern(Op op, double value, unsigned exponent, std::vector<FlatTerm> terms, NodePtr a,
               NodePtr b);

/// Every node reachable from root once, children before parents; root last. Iterative, so deep
/// DAGs do not exhaust the stack.
std::vector<const Node*> topologicalOrder(const Node* root);

inline bool isUnary(Op op) {
    return op >= Op::Neg && op <= Op::Pow;
}
inline bool isBinary(Op op) {
    return op >= Op::Add;
}
inline bool isLeaf(Op op) {
    return op <= Op::Flat;
}

const char* opName(Op op);

/// The set `op` makes of its children through the public factories (so hash-consing and the
/// factories' simplifications apply): `b` is ignored by unary ops, `exponent` by all but Pow.
/// The one place that maps an operator node back to its factory; leaves throw logic_error.
Set applyOp(Op op, const Set& a, const Set& b, unsigned exponent);

/// x^n by binary exponentiation in round-to-nearest. The interval pow rounds the same sequence of
/// products outward, so by monotonicity of rounding its bounds contain this value.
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

inline double ssqrtValue(double x) {
    return x < 0 ? -__builtin_sqrt(-x) : __builtin_sqrt(x);
}

} // namespace orienteer::kernel::detail
