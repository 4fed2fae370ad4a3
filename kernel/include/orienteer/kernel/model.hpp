#pragma once
// Models and recursive division (svLis sv_model, thesis §3.2.8, §3.2.10, §3.4.7): a model is a
// box and its sets, each held as a tape pruned to the box; division splits the box in two along
// an axis chosen by a decision callback, re-prunes each child's tapes from its parent's, and
// recurses. Today only its own tests use it: the omnimodel projections, the precise map's slice
// and field samplers and its classify cache each still run a divide-and-prune recursion of their
// own (issue #12 part 2.3 makes them policies over one kernel recursion).
//
// Threads: models are values (tapes are shared, immutable). divide() is re-entrant: it keeps no
// state outside its arguments except a per-thread IntervalEvaluator, so any child may be handed
// to another thread and divided there with the same options (progress is then accumulated
// across threads; the callbacks must be thread-safe).
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/prune.hpp"
#include "orienteer/kernel/tape.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <span>
#include <stop_token>
#include <utility>
#include <vector>

namespace orienteer::kernel {

class Model;

/// Whether to divide a model and where: split `dim` at `at` (strictly inside the box).
struct Decision {
    bool divide;
    Dimension dim;
    double at;
    static Decision leaf(); ///< do not divide (dim is a placeholder)
    static Decision split(Dimension d, double at) { return {true, d, at}; }
};

using DecisionPolicy = std::function<Decision(const Model&)>;

class Model {
  public:
    /// Compiles each set and prunes it to box.
    Model(Box box, std::span<const Set> sets, PruneMode mode = PruneMode::Exact);
    /// Prunes each tape to box.
    Model(Box box, std::span<const Tape> tapes, PruneMode mode = PruneMode::Exact);
    /// One set.
    Model(Box box, const Set& set, PruneMode mode = PruneMode::Exact)
        : Model(std::move(box), std::span<const Set>(&set, 1), mode) {}

    const Box& box() const { return box_; }
    std::span<const Tape> tapes() const { return tapes_; } ///< pruned to box()
    /// Each set's range over box(). In PruneMode::Membership a range is that of the pruned,
    /// sign-equivalent tape ([-1,-1] / [1,1] once decided), so only its sign is meaningful.
    std::span<const Interval> ranges() const { return ranges_; }
    /// SOLID / AIR when the range proves it, else SURFACE (thesis §3.2.9).
    Membership membership(std::size_t set) const;
    /// True when some set's range crosses zero (may contain surface).
    bool anyUndecided() const;
    unsigned depth() const { return depth_; }
    /// This box's share of the root box's volume (products of the split ratios).
    double volumeFraction() const { return fraction_; }
    PruneMode mode() const { return mode_; }

    /// The two halves {lower, upper} of splitting dim at `at`, tapes re-pruned from this model's.
    /// Throws std::invalid_argument unless lo < at < hi in dim.
    std::pair<Model, Model> split(Dimension dim, double at) const;

    /// Children, present after divide() with keepTree, or after setChildren().
    bool hasChildren() const { return children_ != nullptr; }
    const Model& lower() const;
    const Model& upper() const;
    Model& lower();
    Model& upper();
    void setChildren(Model lower, Model upper);
    void clearChildren() { children_.reset(); }

    /// Number of leaves of the kept tree under this model (1 if no children).
    std::size_t leafCount() const;

  private:
    Model() = default;
    Box box_;
    std::vector<Tape> tapes_;
    std::vector<Interval> ranges_;
    unsigned depth_ = 0;
    double fraction_ = 1.0;
    PruneMode mode_ = PruneMode::Exact;
    std::shared_ptr<std::pair<Model, Model>> children_;
};

/// Divide while depth < maxDepth, the longest named dimension is wider than minWidth, and some
/// set may have surface in the box; halve the longest dimension (svLis's default, §3.2.10).
DecisionPolicy halveLongest(unsigned maxDepth, double minWidth = 0.0);

enum class DivisionStatus { Completed, Cancelled };

struct DivisionOptions {
    /// Called for each leaf (a model the policy did not divide), depth first, lower child first.
    std::function<void(const Model&)> leaf;
    /// Keep the children in the model tree (otherwise they are dropped once visited).
    bool keepTree = false;
    /// Called after each leaf with the fraction of the root volume finished so far.
    std::function<void(double)> progress;
    /// Checked at every division step; when stop is requested divide() returns Cancelled soon.
    std::stop_token stop;
    /// Progress accumulator, shared by copies of these options (so by parallel subtrees).
    std::shared_ptr<std::atomic<double>> done = std::make_shared<std::atomic<double>>(0.0);
};

/// Recursively divides `model` by `decide`, delivering leaves to options.leaf.
DivisionStatus divide(Model& model, const DecisionPolicy& decide,
                      const DivisionOptions& options = {});

} // namespace orienteer::kernel
