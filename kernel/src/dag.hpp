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

constexpr bool isUnary(Op op) {
    return op >= Op::Neg && op <= Op::Pow;
}
constexpr bool isBinary(Op op) {
    return op >= Op::Add;
}
constexpr bool isLeaf(Op op) {
    return op <= Op::Flat;
}

const char* opName(Op op);

// Public in set.hpp; kept under these names for the kernel's own sources.
using kernel::applyOp;
using kernel::powInt;
using kernel::ssqrtValue;

} // namespace orienteer::kernel::detail
