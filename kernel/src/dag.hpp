#pragma once
// Internal helpers shared by the kernel's sources: the hash-consing table and DAG traversal.
#include "orienteer/kernel/set.hpp"

#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

namespace orienteer::kernel::detail {

/// The unique node with these fields (creating it if needed). No simplification is applied:
/// the caller guarantees the fields are canonical (Set factories, deserialisation).
NodePtr intern(Op op, double value, unsigned exponent, std::vector<FlatTerm> terms, NodePtr a,
               NodePtr b);

/// Every node reachable from root once, children before parents; root last. Iterative, so deep
/// DAGs do not exhaust the stack.
std::vector<const Node*> topologicalOrder(const Node* root);

/// The walk of topologicalOrder with the visited set the caller's: `first(n)` says whether n is
/// met for the first time (and records it), `emit(n)` takes the nodes in that order. Tape::compile
/// passes its node → clause table as the visited set, so that it holds one table, not two.
template <class First, class Emit> void postOrder(const Node* root, First&& first, Emit&& emit) {
    std::vector<std::pair<const Node*, bool>> stack{{root, false}};
    while (!stack.empty()) {
        auto [n, expanded] = stack.back();
        stack.pop_back();
        if (expanded) {
            emit(n);
            continue;
        }
        if (!first(n)) continue;
        stack.emplace_back(n, true);
        if (n->b()) stack.emplace_back(n->b().get(), false);
        if (n->a()) stack.emplace_back(n->a().get(), false);
    }
}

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
