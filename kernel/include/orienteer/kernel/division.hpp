#pragma once
// Recursive division: the project's one divide-and-prune recursion (svLis's model division,
// thesis §3.2.8, §3.2.10, §3.4.7; libfive's renderer does the same). A *region* — a box, and
// whatever its caller attaches to it (pixels, a known map, a predivModel node) — is examined:
// the tape handed down from its parent is evaluated over the region's box by interval
// arithmetic and, when the region's children will need it, pruned to the box. A policy then
// decides what the region is: a leaf (decided, or at the resolution) or divided, each child
// descending with the region's pruned tape.
//
// Every divider of the project is a policy over Division:
//   - the omnimodel projections (mapmakers/src/omnimodel/projection_policies.hpp): C-space,
//     workspace, predivModel and isotropicBSD divisions (thesis ch. 5);
//   - the precise map's slice raster and field sampler (mapmakers/src/precise/grid_division.hpp);
//   - the precise map's query cache, which descends one level along the queries' path
//     (mapmakers/src/precise/precise_map.cpp);
//   - the first hit along a segment (kernel/src/first_hit.cpp, thesis §9.6.1).
//
// A Policy provides
//   using Region = …;  using Result = …;
//   const Box& box(const Region&);            // the region's box (may be the policy's scratch)
//   Examine examine(Region&);                 // what the region needs evaluated
//   Result divide(const Division<Policy>&, Region&, const Examination&);
// and divide() calls Division::descend(examination.tape(), child) for each child it makes.
//
// Threads: descend() keeps no state of its own but a per-thread IntervalEvaluator, so a policy
// may descend into children on other threads (the projections do, through oneTBB); the policy
// is then responsible for its own shared state.
#include "orienteer/kernel/cancelled.hpp"
#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/prune.hpp"
#include "orienteer/kernel/tape.hpp"

#include <atomic>
#include <cstddef>
#include <optional>

namespace orienteer::kernel {

/// What a region's examination evaluates.
enum class Examine : std::uint8_t {
    Skip,  ///< nothing: the policy knows the region's answer without the tape
    Range, ///< the range over the box (the region will not be divided)
    Prune, ///< the range and the tape pruned to the box, for the region's children
};

/// What examining a region found.
class Examination {
  public:
    /// False when the policy asked Examine::Skip: range() is then everything, tape() the parent's.
    bool examined() const { return examined_; }
    /// Conservative range of the potential over the box (in PruneMode::Membership and ::Band
    /// that of the pruned, sign- or class-equivalent tape).
    Interval range() const { return examined_ ? range_ : Interval::entire(); }
    /// SOLID / AIR when the range proves it, else SURFACE (thesis §3.2.9).
    Membership membership() const {
        if (!examined_) return Membership::Surface; // an empty (NaN) range is SURFACE too
        if (range_.hi() < 0) return Membership::Solid;
        if (range_.lo() > 0) return Membership::Air;
        return Membership::Surface;
    }
    /// A tape valid inside the box: pruned to it when Prune was asked and the parent's tape was
    /// long enough to be worth pruning (DivisionSettings::pruneMinClauses), else the parent's.
    const Tape& tape() const { return pruned_ ? *pruned_ : *parent_; }
    /// The tape the region descended with (valid inside its parent's box).
    const Tape& parent() const { return *parent_; }
    /// True when tape() is a new tape pruned to this box.
    bool pruned() const { return pruned_.has_value(); }

  private:
    template <class> friend class Division;
    explicit Examination(const Tape& parent) : parent_(&parent) {}
    const Tape* parent_;
    std::optional<Tape> pruned_;
    Interval range_;
    bool examined_ = false;
};

struct DivisionSettings {
    /// How tapes are pruned (prune.hpp): Exact keeps every value, Membership only every sign,
    /// Band every class at ±tolerance (and every value within it).
    PruneMode mode = PruneMode::Exact;
    /// A parent tape shorter than this is not pruned (Prune then acts as Range): building a
    /// pruned tape costs more than evaluating a short one in every descendant.
    std::size_t pruneMinClauses = 0;
    /// Polled before every examination; once set, descend() throws Cancelled.
    const std::atomic<bool>* cancel = nullptr;
    /// PruneMode::Band's τ.
    double tolerance = 0.0;
};

/// The per-thread evaluator every Division on this thread shares (src/division.cpp).
IntervalEvaluator& divisionEvaluator();

template <class Policy> class Division {
  public:
    using Region = typename Policy::Region;
    using Result = typename Policy::Result;

    explicit Division(Policy& policy, DivisionSettings settings = {})
        : policy_(policy), settings_(settings) {}

    const DivisionSettings& settings() const { return settings_; }

    /// Examines `region` over `tape` (a tape valid inside the region's box: the root's, or the
    /// parent region's Examination::tape()) and lets the policy divide it.
    Result descend(const Tape& tape, Region& region) const {
        if (settings_.cancel && settings_.cancel->load(std::memory_order_relaxed))
            throw Cancelled();
        Examination e(tape);
        const Examine how = policy_.examine(region);
        if (how != Examine::Skip) {
            e.examined_ = true;
            IntervalEvaluator& evaluator = divisionEvaluator();
            if (how == Examine::Prune && tape.size() >= settings_.pruneMinClauses) {
                auto [range, pruned] = evaluator.evalAndPrune(tape, policy_.box(region),
                                                              settings_.mode, settings_.tolerance);
                e.range_ = range;
                e.pruned_.emplace(std::move(pruned));
            } else {
                e.range_ = evaluator.eval(tape, policy_.box(region));
            }
        }
        return policy_.divide(*this, region, e);
    }

  private:
    Policy& policy_;
    DivisionSettings settings_;
};

} // namespace orienteer::kernel
