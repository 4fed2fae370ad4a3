#pragma once
// A map's tape pruned to a box around where a drive is now (private to drive.cpp and
// drive_contact.cpp). Every stretch of a drive reads the map's tape over small boxes (its chord,
// the contact analyser's box round a state, thesis §3.2.10); pruning the whole map tape to each
// was most of a stretch. Exact pruning keeps every value inside its box, so a tape pruned to a
// larger box B is the map's tape at every point of B, and pruning it again to a box inside B
// gives what pruning the whole tape would, at the cost of the few clauses near B. A larger box
// is kept while the boxes asked for stay inside it (a few are kept, the least recently used
// replaced); one is made round a box no wider than the margin, the second time one is asked for
// near the last.
//
// A drive's next drive usually starts where it ended (a mechanism driven stroke by stroke), so
// the local tape outlives a drive: forMap() keeps one per thread, for the last map driven on it.
// It is known by its full tape's clause storage, which the cache holds a copy of (tapes share
// their data), so while cached no other tape can have that storage: a different map always gets
// a fresh LocalTape, and a kept one is only read inside the box it was pruned to.
//
// Outside the larger box the map's tape is read pruned to the cell of a fixed lattice round the
// box asked for (tape_lattice.hpp), not whole: the cells a drive passes through are kept, so a
// stroke back, a chord through free C-space or a new contact reads the few clauses there.
//
// The drive's end is kept too (lastEnd): a state the drive checked to be within the contact band,
// so a drive that starts there needs no new check that its start is not prohibited.
#include "tape_lattice.hpp"

#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/prune.hpp"
#include "orienteer/kernel/query_tape.hpp"
#include "orienteer/kernel/tape.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace orienteer::mapmakers::detail {

class LocalTape {
  public:
    /// `dims` and `ranges` per DOF (ranges: the DOFs' [lo, hi], the lattice's).
    LocalTape(kernel::Tape full, std::vector<kernel::Dimension> dims,
              std::vector<kernel::Interval> ranges)
        : full_(std::move(full)), dims_(std::move(dims)), ranges_(std::move(ranges)),
          lattice_(full_, dims_, ranges_), generation_(++generations()) {
        kept_.reserve(kLarger); // a larger box's tape stays where it is while others are made
    }

    /// This thread's LocalTape for a map whose tape is `full` (per DOF `dims`, `ranges`): the one
    /// the last drive on this thread used when it was for the same tape, DOFs and ranges (it
    /// keeps its larger box, pruned tapes and end), else a new one in its place.
    static LocalTape& forMap(const kernel::Tape& full, const std::vector<kernel::Dimension>& dims,
                             const std::vector<kernel::Interval>& ranges) {
        thread_local LocalTape kept{kernel::Tape(), {}, {}};
        const bool same = kept.full_.clauses().data() == full.clauses().data() &&
                          kept.full_.size() == full.size() && kept.dims_ == dims &&
                          sameRanges(kept.ranges_, ranges);
        if (!same) kept = LocalTape(full, dims, ranges);
        return kept;
    }

    /// Per DOF, the least margin of a larger box made from now on past the box asked for: the
    /// drive's (a DOF it keeps fixed needs only the contact analyser's margin). A larger box made
    /// before stays valid: it is only read inside itself.
    void setPad(std::vector<double> pad) { pad_ = std::move(pad); }

    /// Which LocalTape this is: a new one (another map) has another number, though forMap()
    /// gives it the same place (what is kept with it, such as an analyser, is then stale).
    std::uint64_t generation() const { return generation_; }

    /// The last drive's end on this map, when it was checked to be within the contact band (no
    /// deeper than a quarter tolerance: not prohibited); empty otherwise.
    const std::vector<double>& lastEnd() const { return lastEnd_; }
    void setLastEnd(std::vector<double> q) { lastEnd_ = std::move(q); }

    /// Whether configuration q (per DOF) is inside a larger box, where value() holds.
    bool holds(std::span<const double> q) {
        for (std::size_t e = 0; e < kept_.size(); ++e)
            if (holds(kept_[e], q)) return use(e), true;
        return false;
    }
    /// The map's potential at q, for q where holds(q): the local tape's value, which exact
    /// pruning keeps equal to the whole tape's bit for bit (the same clauses left, in order).
    double value(std::span<const double> q) {
        Larger& l = kept_[current_];
        if (!l.codeValid) l.code = kernel::QueryTape(l.tape, dims_), l.codeValid = true;
        return l.code.eval(q.data(), slots_);
    }

    /// The range over `box` (per DOF, dims order) and the tape pruned to it (PruneMode::Exact),
    /// from the smaller of the local tape there and a kept lattice cell round the box (the
    /// analyser's box round a contact met again is a cell of a few clauses).
    std::pair<kernel::Interval, kernel::Tape> prune(const std::vector<kernel::Interval>& box) {
        lattice_.trim();
        for (std::size_t k = 0; k < box.size(); ++k)
            box_.set(dims_[k], box[k]);
        const kernel::Tape* from = &tapeAround(box);
        if (const kernel::Tape* cell = lattice_.around(box).tape; cell->size() < from->size())
            from = cell;
        return evaluator_.evalAndPrune(*from, box_, kernel::PruneMode::Exact);
    }

    /// A tape equal to the map's at every point of `box`: a local one when the box is inside
    /// its larger box, else the lattice cell's round it (or the whole map's). A larger box is
    /// made round a box no wider than the margin the second time one is asked for near the
    /// last (a drive that stays: a contact followed, a release searched for), not for a one-off
    /// stretch. The reference holds until the next call.
    const kernel::Tape& around(const std::vector<kernel::Interval>& box) {
        lattice_.trim();
        return tapeAround(box);
    }

    /// A lower bound of the map's potential over `box` (per DOF) outside the larger boxes, from
    /// the lattice cell round it (tape_lattice.hpp); −∞ when not known (inside a larger box,
    /// where the local tape serves, or a cell not kept).
    double floor(const std::vector<kernel::Interval>& box) {
        lattice_.trim();
        if (keeping(box)) return -std::numeric_limits<double>::infinity();
        const kernel::Interval r = lattice_.around(box).range;
        return r.isEmpty() ? -std::numeric_limits<double>::infinity() : r.lo();
    }
    /// The kept lattice cell round `box` outside the larger boxes (its tape, equal to the map's
    /// there, and its range); none inside a larger box or for a cell not kept.
    std::optional<std::pair<kernel::Tape, kernel::Interval>>
    cell(const std::vector<kernel::Interval>& box) {
        lattice_.trim();
        if (keeping(box)) return std::nullopt;
        const TapeLattice::Cell c = lattice_.around(box);
        if (!c.kept) return std::nullopt;
        return std::pair(*c.tape, c.range);
    }
    /// The same for a configuration q (per DOF).
    double floor(std::span<const double> q) {
        point_.resize(q.size());
        for (std::size_t k = 0; k < q.size(); ++k)
            point_[k] = kernel::Interval(q[k]);
        return floor(point_);
    }

    /// Makes a larger box round `box` now, if it is not inside one already and no wider than
    /// the margin: where a drive knows it will stay (the band round a new contact, which its
    /// next stretch starts from).
    void settle(const std::vector<kernel::Interval>& box) {
        lattice_.trim();
        if (keeping(box)) return;
        std::vector<kernel::Interval> outer(box.size());
        for (std::size_t k = 0; k < box.size(); ++k) {
            if (!(box[k].width() <= pad_[k])) return;
            outer[k] = kernel::Interval(box[k].lo() - pad_[k], box[k].hi() + pad_[k]);
        }
        make(outer);
    }

  private:
    static std::uint64_t& generations() {
        thread_local std::uint64_t made = 0;
        return made;
    }

    /// A larger box and the tape pruned to it. A few are kept, the least recently used
    /// replaced: a mechanism driven back and forth meets its contacts again (the 6-DOF catch
    /// bounced off the housing at two places in turn).
    struct Larger {
        std::vector<kernel::Interval> outer;
        kernel::Tape tape;
        kernel::QueryTape code; ///< tape's, made on the first value() after it changes
        bool codeValid = false;
        std::size_t used = 0;
    };
    static constexpr std::size_t kLarger = 4;

    static bool holds(const Larger& l, std::span<const double> q) {
        for (std::size_t k = 0; k < q.size(); ++k)
            if (!(q[k] >= l.outer[k].lo() && q[k] <= l.outer[k].hi())) return false;
        return true;
    }
    void use(std::size_t e) {
        current_ = e;
        kept_[e].used = ++clock_;
    }
    /// Whether `box` is inside a larger box (which is then the current one).
    bool keeping(const std::vector<kernel::Interval>& box) {
        for (std::size_t e = 0; e < kept_.size(); ++e)
            if (inside(box, kept_[e].outer, true)) return use(e), true;
        return false;
    }

    const kernel::Tape& tapeAround(const std::vector<kernel::Interval>& box) {
        if (keeping(box)) return kept_[current_].tape;
        bool small = true;
        for (std::size_t k = 0; k < box.size(); ++k)
            small = small && box[k].width() <= pad_[k];
        if (!small) return *lattice_.around(box).tape;
        const bool again = inside(box, near_, nearValid_);
        near_.resize(box.size());
        for (std::size_t k = 0; k < box.size(); ++k)
            near_[k] = kernel::Interval(box[k].lo() - pad_[k], box[k].hi() + pad_[k]);
        nearValid_ = true;
        if (!again) return *lattice_.around(box).tape;
        return make(near_);
    }

    const kernel::Tape& make(const std::vector<kernel::Interval>& outer) {
        std::size_t e = kept_.size();
        if (e == kLarger)
            e = std::size_t(
                std::min_element(kept_.begin(), kept_.end(),
                                 [](const Larger& a, const Larger& b) { return a.used < b.used; }) -
                kept_.begin());
        else
            kept_.emplace_back();
        Larger& l = kept_[e];
        l.outer = outer;
        kernel::Box larger;
        for (std::size_t k = 0; k < outer.size(); ++k)
            larger.set(dims_[k], outer[k]);
        l.tape =
            evaluator_.evalAndPrune(*lattice_.around(outer).tape, larger, kernel::PruneMode::Exact)
                .second;
        l.codeValid = false;
        use(e);
        return l.tape;
    }

    static bool sameRanges(const std::vector<kernel::Interval>& a,
                           const std::vector<kernel::Interval>& b) {
        if (a.size() != b.size()) return false;
        for (std::size_t k = 0; k < a.size(); ++k)
            if (a[k].lo() != b[k].lo() || a[k].hi() != b[k].hi()) return false;
        return true;
    }

    static bool inside(const std::vector<kernel::Interval>& box,
                       const std::vector<kernel::Interval>& outer, bool valid) {
        if (!valid) return false;
        for (std::size_t k = 0; k < box.size(); ++k)
            if (box[k].lo() < outer[k].lo() || box[k].hi() > outer[k].hi()) return false;
        return true;
    }

    kernel::Tape full_;
    std::vector<kernel::Dimension> dims_;
    std::vector<kernel::Interval> ranges_;
    std::vector<double> pad_;
    TapeLattice lattice_; ///< after full_, dims_ and ranges_
    std::vector<double> lastEnd_;
    std::uint64_t generation_ = 0;
    std::vector<Larger> kept_;
    std::size_t current_ = 0, clock_ = 0; ///< the larger box last found or made; its use
    std::vector<kernel::Interval> near_;  ///< round the last small box asked for
    bool nearValid_ = false;
    std::vector<double> slots_;           ///< value()'s scratch
    kernel::Box box_;                     ///< scratch
    std::vector<kernel::Interval> point_; ///< scratch
    kernel::IntervalEvaluator evaluator_;
};

} // namespace orienteer::mapmakers::detail
