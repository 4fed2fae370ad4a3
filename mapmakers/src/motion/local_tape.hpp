#pragma once
// A map's tape pruned to a box around where a drive is now (private to drive.cpp and
// drive_contact.cpp). Every stretch of a drive reads the map's tape over small boxes (its chord,
// the contact analyser's box round a state, thesis §3.2.10); pruning the whole map tape to each
// was most of a stretch. Exact pruning keeps every value inside its box, so a tape pruned to a
// larger box B is the map's tape at every point of B, and pruning it again to a box inside B
// gives what pruning the whole tape would, at the cost of the few clauses near B. The larger box
// is kept while the boxes asked for stay inside it; it is made round a box no wider than the
// margin, the second time one is asked for near the last.
#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/prune.hpp"
#include "orienteer/kernel/tape.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace orienteer::mapmakers::detail {

class LocalTape {
  public:
    /// `dims` per DOF; `pad` per DOF: the least margin of the larger box past a box asked for.
    LocalTape(kernel::Tape full, std::vector<kernel::Dimension> dims, std::vector<double> pad)
        : full_(std::move(full)), dims_(std::move(dims)), pad_(std::move(pad)) {}

    /// The range over `box` (per DOF, dims order) and the tape pruned to it (PruneMode::Exact).
    std::pair<kernel::Interval, kernel::Tape> prune(const std::vector<kernel::Interval>& box) {
        for (std::size_t k = 0; k < box.size(); ++k)
            box_.set(dims_[k], box[k]);
        return evaluator_.evalAndPrune(around(box), box_, kernel::PruneMode::Exact);
    }

    /// A tape equal to the map's at every point of `box`: the local one when the box is inside
    /// its larger box, else the whole map's. The larger box is made round a box no wider than
    /// the margin the second time one is asked for near the last (a drive that stays: a contact
    /// followed, a release searched for), not for a one-off stretch.
    const kernel::Tape& around(const std::vector<kernel::Interval>& box) {
        if (inside(box, outer_, valid_)) return local_;
        bool small = true;
        for (std::size_t k = 0; k < box.size(); ++k)
            small = small && box[k].width() <= pad_[k];
        if (!small) return full_;
        const bool again = inside(box, near_, nearValid_);
        near_.resize(box.size());
        for (std::size_t k = 0; k < box.size(); ++k)
            near_[k] = kernel::Interval(box[k].lo() - pad_[k], box[k].hi() + pad_[k]);
        nearValid_ = true;
        if (!again) return full_;
        outer_ = near_;
        kernel::Box larger;
        for (std::size_t k = 0; k < box.size(); ++k)
            larger.set(dims_[k], outer_[k]);
        local_ = evaluator_.evalAndPrune(full_, larger, kernel::PruneMode::Exact).second;
        valid_ = true;
        return local_;
    }

  private:
    static bool inside(const std::vector<kernel::Interval>& box,
                       const std::vector<kernel::Interval>& outer, bool valid) {
        if (!valid) return false;
        for (std::size_t k = 0; k < box.size(); ++k)
            if (box[k].lo() < outer[k].lo() || box[k].hi() > outer[k].hi()) return false;
        return true;
    }

    kernel::Tape full_, local_;
    std::vector<kernel::Dimension> dims_;
    std::vector<double> pad_;
    std::vector<kernel::Interval> outer_; ///< local_'s box
    std::vector<kernel::Interval> near_;  ///< round the last small box asked for
    bool valid_ = false, nearValid_ = false;
    kernel::Box box_; ///< scratch
    kernel::IntervalEvaluator evaluator_;
};

} // namespace orienteer::mapmakers::detail
