#pragma once
// Classification with short-circuit (thesis §3.2.10's identities read as evaluation order): the
// min/max clauses above the root form a skeleton whose leaves are arithmetic terms; the class of
// a value (prohibited < contact < safe, by the tolerance) commutes with min and max, so a max is
// safe as soon as one operand is and a min prohibited as soon as one operand is. Leaves are
// evaluated depth first from the root — each node's operands cheapest first, or in the order
// learned from sample configurations (least expected work per chance of deciding the node) —
// each from its own clauses (those no other leaf needs), by a QueryTape (query_tape.hpp), and the
// evaluation stops when the root's class is decided. A clause several leaves share belongs to
// the group of the first leaf in the order that needs it and runs once a query, when a leaf
// reading it first runs (after the groups it reads in turn): a query decided by a few leaves
// skips most shared work. A decided node's remaining leaves are skipped when no node outside it
// reads them (it is "closed"); elsewhere a leaf runs unless all its parents are decided, so the
// root is always decided. The answer is the class of the full tape's value at q, bit for bit
// the values the full tape computes (same operations, same order within each clause).
#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/query_tape.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace orienteer::kernel {

class ShortCircuit {
  public:
    ShortCircuit() = default;
    ShortCircuit(const Tape& tape, std::span<const Dimension> dofs, double tolerance);
    /// The same classifier with its evaluation order learned from `samples` (configurations,
    /// dofs.size() values each): each min/max node takes first the operand with the least
    /// expected work per chance of deciding it alone (a max safe, a min prohibited) at the
    /// samples. Every answer is the same as without samples; only the work differs.
    ShortCircuit(const Tape& tape, std::span<const Dimension> dofs, double tolerance,
                 std::span<const double> samples);
    /// 0 prohibited (value < −tolerance), 1 contact (|value| ≤ tolerance), 2 safe; −1 only when
    /// not usable() (evaluate the whole tape). `executed` (optional): clauses run; `leavesRun`
    /// (optional): leaves evaluated (each costs some bookkeeping besides its code).
    int classify(const double* q, std::vector<double>& slots, std::size_t* executed = nullptr,
                 std::size_t* leavesRun = nullptr) const;
    /// Clauses of the whole tape (to compare with `executed`).
    std::size_t size() const { return code_.size(); }
    bool usable() const { return root_ >= 0; }
    std::size_t prefixSize() const { return prefixEnd_; } ///< shared clauses, run first
    std::size_t leafCount() const { return leaves_.size(); }
    std::size_t nodeCount() const { return nodes_.size(); }

  private:
    /// Per tape clause (leaves and skeleton nodes): expected work, and the fractions of the
    /// samples where it is safe and prohibited.
    struct Priority {
        std::vector<double> cost, safe, prohibited;
    };
    void build(const Tape& tape, std::span<const Dimension> dofs, const Priority* priority);
    /// Every leaf's class at q, written at its tape clause.
    void leafClasses(const double* q, std::vector<double>& slots,
                     std::vector<std::int8_t>& classOf) const;

    struct Node {
        bool isMax = false;
        std::uint32_t clause = 0;  ///< in the tape
        bool closed = false;       ///< no leaf or node below it has a parent outside its subtree
        std::uint8_t children = 0; ///< child edges (leaves and nodes): 2, min and max are binary
        std::uint32_t rangeBegin = 0, rangeEnd = 0; ///< leaves_ first visited through it
        std::vector<std::uint32_t> parents;         ///< while building; then parents_[pBegin, pEnd)
        std::uint32_t pBegin = 0, pEnd = 0;
    };
    struct Leaf {
        std::uint32_t begin = 0, end = 0;             ///< code of its own clauses (may be empty)
        std::uint32_t groupsBegin = 0, groupsEnd = 0; ///< groups_ it needs, in groupOrder_
        std::uint32_t directBegin = 0, directEnd = 0; ///< groups its own clauses read, in deps_
        std::uint32_t slot = 0;
        std::uint32_t clause = 0; ///< in the tape
        bool constant = false;    ///< a constant leaf (folded: never emitted), value `value`
        double value = 0;
        std::vector<std::uint32_t> parents; ///< while building; then parents_[pBegin, pEnd)
        std::uint32_t pBegin = 0, pEnd = 0;
    };
    struct Group {
        std::uint32_t begin = 0, end = 0;       ///< code range
        std::uint32_t depBegin = 0, depEnd = 0; ///< groups its clauses read, in deps_
    };
    QueryTape code_;
    std::uint32_t prefixEnd_ = 0; ///< code of every group (what the eager order ran first)
    std::vector<Node> nodes_;
    std::vector<Leaf> leaves_;  ///< in evaluation order
    std::vector<Group> groups_; ///< shared clauses, by the first leaf (in order) that needs them
    std::vector<std::uint32_t> groupOrder_; ///< per leaf, ascending: dependencies first
    std::vector<std::uint32_t> parents_;    ///< of every node and leaf, flat
    std::vector<std::uint32_t> deps_;       ///< direct group dependencies, flat
    int root_ = -1;
    double tolerance_ = 0;
};

} // namespace orienteer::kernel
