#pragma once
// A map's tape pruned to the cells of a fixed lattice over its DOFs, with its range there
// (private to the drive's LocalTape, local_tape.hpp). A drive that leaves the box its local tape
// was pruned to (a long chord through free C-space, a stroke back, a new start) would otherwise
// read the whole map tape: a fold or a prune of every clause per stretch. Far from every contact
// a cell's range alone decides what the drive asks there (no contact, no hit, not prohibited),
// and it is kept, so a drive passing there again reads one interval.
//
// Per DOF k the lattice's root is the DOF's range widened by half of it each side (a periodic
// DOF's unwrapped chord, a pruning box's margin past a range end), width W. A cell is, per DOF,
// a part at a level L ≤ kDeepest: [i·h, (i+2)·h] past the root's start, h = W·2^−(L+1), the parts
// of a level overlapping by half so that every side no wider than h lies inside one (a side at a
// halving point, a fixed DOF at 0, has a part round it). The cell round a box is, per DOF, the
// deepest part containing the box's side. Its tape is its parent's pruned to it (PruneMode::Exact,
// thesis §3.2.10) and its range the interval evaluation there; the parent is the cell with every
// level cut to the step below its deepest (kSteps; the root's tape is the full tape), which
// contains it. Exact pruning keeps every value inside the cell, so a cell's tape is the map's
// tape at every point of the cell, and its range encloses every value there; what a cell holds
// depends on the cell alone, never on what was asked before.
//
// A cell is made the second time it is asked for (a drive passing there again), not for a
// one-off stretch; until then the full tape serves, with no range. The cells kept are dropped
// together (trim()) once they hold about a million clauses (some tens of megabytes).
#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/interval.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace orienteer::mapmakers::detail {

class TapeLattice {
  public:
    /// Deepest level: a part there is 2^−19 of its DOF's range wide (a DOF a drive keeps fixed is
    /// a point: the cell is thin there, and its tape has the clauses of that value).
    static constexpr int kDeepest = 20;
    /// The parent of a cell at most kSteps[i + 1] deep (its deepest DOF) has every level cut to
    /// kSteps[i]; level 0 everywhere is the root.
    static constexpr int kSteps[] = {0, 4, 10, kDeepest};

    TapeLattice() = default;
    /// `dims` and `ranges` per DOF (ranges: the DOFs' [lo, hi]).
    TapeLattice(kernel::Tape full, std::vector<kernel::Dimension> dims,
                std::vector<kernel::Interval> ranges);

    struct Cell {
        const kernel::Tape* tape; ///< equal to the full tape inside the cell
        kernel::Interval range;   ///< encloses the map's potential there; entire: not known
        bool kept = false;        ///< a kept cell (else the full tape, range not known)
    };
    /// The cell round `box` (per DOF): the full tape and an entire range for a box outside the
    /// root or a cell asked for the first time. The tape is kept until the next trim().
    Cell around(const std::vector<kernel::Interval>& box);
    /// Drops every cell when they hold too much (their tapes are no longer valid references).
    void trim();

    std::size_t cells() const { return cells_.size(); } ///< cells kept (for tests)

  private:
    /// Per DOF: level << 56 | index.
    using Key = std::vector<std::uint64_t>;
    struct KeyHash {
        std::size_t operator()(const Key& k) const;
    };
    struct Kept {
        kernel::Tape tape;
        kernel::Interval range;
    };
    kernel::Interval side(std::size_t k, int level, std::uint64_t index) const;
    const Kept* keptOf(const Key& key, bool make);

    kernel::Tape full_;
    std::vector<kernel::Dimension> dims_;
    std::vector<double> rootLo_, rootWidth_; ///< per DOF
    std::unordered_map<Key, Kept, KeyHash> cells_;
    std::unordered_map<Key, bool, KeyHash> asked_; ///< asked for once, not made
    Key lastAsked_;                                ///< the last cell asked for the first time
    std::size_t keptClauses_ = 0;
    kernel::IntervalEvaluator evaluator_;
    kernel::Box box_; ///< scratch
    Key key_;         ///< scratch
};

} // namespace orienteer::mapmakers::detail
