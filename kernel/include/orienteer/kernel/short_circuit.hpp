#pragma once
// Classification with short-circuit (thesis §3.2.10's identities read as evaluation order): the
// min/max clauses above the root form a skeleton whose leaves are arithmetic terms; the class of
// a value (prohibited < contact < safe, by the tolerance) commutes with min and max, so a max is
// safe as soon as one operand is and a min prohibited as soon as one operand is. Leaves are
// evaluated cheapest first, each from its own clauses (those no other leaf needs; shared clauses
// run first), by a QueryTape (query_tape.hpp) in that order, and the evaluation stops when the
// root's class is decided. The answer is the class of the full tape's value at q.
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
    /// 0 prohibited (value < −tolerance), 1 contact (|value| ≤ tolerance), 2 safe; −1 when the
    /// tape has no min/max root or the skeleton left the root undecided (evaluate the whole
    /// tape). `executed` (optional): clauses run.
    int classify(const double* q, std::vector<double>& slots,
                 std::size_t* executed = nullptr) const;
    /// Clauses of the whole tape (to compare with `executed`).
    std::size_t size() const { return code_.size(); }
    bool usable() const { return root_ >= 0; }

  private:
    struct Node {
        bool isMax = false;
        std::uint32_t children = 0; ///< child edges (leaves and nodes)
        std::uint32_t rangeEnd = 0; ///< leaves_ index after this node's leaves
        std::vector<std::uint32_t> parents;
    };
    struct Leaf {
        std::uint32_t begin = 0, end = 0; ///< code range (empty: computed in the prefix)
        std::uint32_t slot = 0;
        std::vector<std::uint32_t> parents;
    };
    QueryTape code_;
    std::uint32_t prefixEnd_ = 0;
    std::vector<Node> nodes_;
    std::vector<Leaf> leaves_; ///< in evaluation order
    std::vector<std::int8_t> agg0_;
    std::vector<std::uint32_t> pending0_;
    int root_ = -1;
    double tolerance_ = 0;
};

} // namespace orienteer::kernel
