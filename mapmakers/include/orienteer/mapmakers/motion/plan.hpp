#pragma once
// Motion planning over a cell-tree map (thesis §9.6.2; docs/cspace.md "cspace plan").
//
// A path is searched (A*) through the graph of face-adjacent safe leaves (motion/cell_graph.hpp),
// turned into configurations through the centres of the leaves and of the face patches they
// share, and shortened by shortcuts that the map's exact trace accepts (short way round across
// periodic seams, periodic.hpp). Every segment of a returned path traces safe.
//
// When no safe route exists the planner asks whether any route could: the leaves that are not
// prohibited (safe or contact) and joined to the start. On a conservative map every
// configuration of a prohibited leaf is prohibited, so if that component misses the goal, no
// collision-free path exists at all: NoPath is a proof. If it holds the goal, only contact
// (undecided) leaves join start and goal, and a deeper map may decide: Undecided. A map that is
// not conservative (collDetPoint) proves nothing: Undecided.
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/periodic.hpp"

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

struct PlanOptions {
    /// Seeds the random shortcuts; the same seed gives the same path.
    std::uint64_t seed = 1;
    /// Seconds of planning (search and shortcuts); a search cut off here is Undecided, a path
    /// already found is returned with the shortcuts done so far.
    double timeLimit = 10;
    /// Polled throughout; when it becomes true the planner throws kernel::Cancelled.
    const std::atomic<bool>* cancel = nullptr;
};

enum class PlanStatus { Found, NoPath, Undecided };

/// A closed box of C-space, one [lo, hi] a DOF (a leaf of the map's division).
struct CellBox {
    std::vector<double> lo, hi;
};

struct PlanResult {
    PlanStatus status = PlanStatus::Undecided;
    /// Found: the waypoints, first the start and last the goal as given; consecutive ones are
    /// joined by short-way segments that the map traces safe.
    std::vector<std::vector<double>> path;
    double length = 0; ///< sum of the segments' shortWayLength
    std::string why;   ///< NoPath / Undecided: one sentence, for `no path: …` / `undecided: …`
    std::size_t cellsSearched = 0; ///< leaves expanded, by both searches
    std::size_t cellsInMap = 0;
    /// Undecided on a conservative map: the fewest contact leaves a start–goal route crosses,
    /// and the deepest of them (C-space depth in its most divided DOF).
    std::size_t contactCellsOnRoute = 0;
    int contactDepth = 0;
    /// NoPath: the wall of the proof, the prohibited leaves face-adjacent (seam included) to the
    /// start's component of non-prohibited leaves. Every configuration in them is prohibited on
    /// a conservative map, and every way out of the component enters one. In tree order.
    std::vector<CellBox> wall;
};

/// The start or goal is not a configuration the planner can start from or reach.
class PlanInputError : public std::invalid_argument {
  public:
    enum class End { Start, Goal };
    PlanInputError(End end, const std::string& what) : std::invalid_argument(what), end(end) {}
    End end;
};

/// Plans from `from` to `to` over `map`. `dofs` is the map's DOFs (a map file's header, or the
/// scene's); those that wraps() turn the short way round.
/// Throws PlanInputError when start or goal is outside the box or not safe by the map's trace
/// (prohibited, or in or on the boundary of a contact leaf), std::invalid_argument on wrong
/// sizes, kernel::Cancelled when cancelled.
PlanResult planOnCellTree(const CellTree& map, const std::vector<Dof>& dofs,
                          const std::vector<double>& from, const std::vector<double>& to,
                          const PlanOptions& options = {});

} // namespace orienteer::mapmakers
