#pragma once
// The search shared by `cspace plan` on cell-tree maps and on precise maps (motion/plan.hpp,
// thesis §9.6.2): A* over the face-adjacent safe leaves of a conservative cell division
// (motion/cell_graph.hpp), waypoints through the leaves' centres and shared faces, shortcuts that
// an exact trace accepts; when no safe route exists, the start's component of non-prohibited
// leaves decides between "no path" (a proof) and "undecided".
//
// The division and the trace may be two maps: a cell-tree map is both; a precise map is traced
// exactly while its cells come from an interval division of its set (precise_division.hpp).
#include "orienteer/mapmakers/motion/cell_graph.hpp"
#include "orienteer/mapmakers/motion/plan.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

namespace orienteer::mapmakers::detail {

/// The configurations equal to q modulo whole turns inside the box (q first): more than q
/// itself only where a wrapping range is longer than a turn, or q sits on a one-turn seam.
std::vector<std::vector<double>> representatives(const std::vector<Dof>& dofs,
                                                 const std::vector<double>& q);

/// The time limit and cancellation of one `plan` call, shared by every search it runs.
class PlanBudget {
  public:
    explicit PlanBudget(const PlanOptions& o)
        : start_(std::chrono::steady_clock::now()), limit_(o.timeLimit), cancel_(o.cancel) {}
    /// Cancellation throws kernel::Cancelled; the time limit is reported.
    bool expired() const;
    double limit() const { return limit_; }
    const std::atomic<bool>* cancel() const { return cancel_; }

  private:
    std::chrono::steady_clock::time_point start_;
    double limit_;
    const std::atomic<bool>* cancel_;
};

/// One search over `cells`, every segment checked by `exact`'s trace (short way round). `cells`
/// must be conservative for `exact`: every configuration of a Safe leaf safe by `exact`, of a
/// Prohibited leaf prohibited (cells.conservative() false: prohibited leaves prove nothing).
class CellPlanner {
  public:
    CellPlanner(const CellTree& cells, const CSpaceMap& exact, const std::vector<Dof>& dofs,
                PlanBudget& budget, std::uint64_t seed);
    ~CellPlanner();

    /// Throws PlanInputError when start or goal is outside the box, prohibited, or in or on a
    /// leaf that is not safe.
    PlanResult run(const std::vector<double>& from, const std::vector<double>& to);

    /// After an Undecided result on a conservative division: the contact leaves of the route
    /// that crosses the fewest of them (empty when the time limit cut the search off).
    const std::vector<CellGraph::Leaf>& contactRoute() const;
    const CellGraph& graph() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace orienteer::mapmakers::detail
