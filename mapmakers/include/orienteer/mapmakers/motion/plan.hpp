#pragma once
// Motion planning over a cell-tree map or a precise map (thesis §9.6.2; docs/cspace.md "cspace
// plan").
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
//
// A precise map has no cells of its own: the planner divides its C-space obstacle by interval
// arithmetic (thesis §3.2.9–3.2.10) into safe, prohibited and undecided cells, searches them as
// above with segments traced exactly by the map, and where only undecided cells join start and
// goal halves those on the route and searches again, until a route of safe cells is found, the
// prohibited cells wall the start in (a proof: interval bounds are conservative), or the cells
// on every route are maxDepth deep (Undecided).
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/periodic.hpp"

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

class PreciseMap;

struct PlanOptions {
    /// Seeds the random shortcuts; the same seed gives the same path.
    std::uint64_t seed = 1;
    /// Seconds of planning (search and shortcuts); a search cut off here is Undecided, a path
    /// already found is returned with the shortcuts done so far.
    double timeLimit = 10;
    /// Polled throughout; when it becomes true the planner throws kernel::Cancelled.
    const std::atomic<bool>* cancel = nullptr;
    /// Precise maps: the interval division first halves undecided cells to this depth in every
    /// DOF (depth d: cells of the DOF's range over 2^d); negative: 1, the routes tried refining
    /// the rest ...
    int startDepth = -1;
    /// ... and refines them along the routes down to at most this depth.
    int maxDepth = 12;
    /// Design parameters (full names, `param.<name>`) the path may change. Every other
    /// parameter of the map keeps the start's value: the search runs in that slice of C-space,
    /// and a goal with another value is a PlanInputError (docs/cspace.md "cspace plan").
    std::vector<std::string> free;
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
    /// Searches run: 1 on a cell-tree map; on a precise map one a refinement of the division.
    std::size_t searches = 1;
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
/// (prohibited, or in or on the boundary of a contact leaf) or differs from the other in a
/// design parameter not in options.free, std::invalid_argument on wrong sizes or a `free` name
/// that is no parameter, kernel::Cancelled when cancelled.
PlanResult planOnCellTree(const CellTree& map, const std::vector<Dof>& dofs,
                          const std::vector<double>& from, const std::vector<double>& to,
                          const PlanOptions& options = {});

/// Plans from `from` to `to` over a precise map (its DOFs' seams included), as above. Throws
/// PlanInputError when start or goal is outside the ranges or not safe by the map (prohibited,
/// or in contact), std::invalid_argument on wrong sizes or depths, kernel::Cancelled when
/// cancelled. Undecided also when the start or goal is so near the obstacle that no cell of
/// maxDepth around it is proven safe.
PlanResult planOnPreciseMap(const PreciseMap& map, const std::vector<double>& from,
                            const std::vector<double>& to, const PlanOptions& options = {});

/// No planner for this kind of map (the message names the kind).
class PlanUnavailable : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

/// The map's own planner: planOnCellTree for a cell tree (the omnimodel methods),
/// planOnPreciseMap for an analytic map; PlanUnavailable for any other kind. Throws what the
/// planner throws.
PlanResult planOnMap(const CSpaceMap& map, const std::vector<Dof>& dofs,
                     const std::vector<double>& from, const std::vector<double>& to,
                     const PlanOptions& options = {});

/// The OMPL geometric planners planWithOmpl runs, by name (rrtconnect, kpiece, prm, …); empty
/// when this build has no OMPL (CMake option ORIENTEER_OMPL, Debian libompl-dev).
std::vector<std::string> omplPlannerNames();

/// Runs OMPL's planner `planner` (a name of omplPlannerNames()) from `from` to `to`: `map`'s
/// classify is its state validity checker (safe or not), `map`'s exact trace the short way
/// round its motion validator, so every segment of a returned path traces safe. DOFs that wrap
/// are SO2. OMPL proves nothing: no path within the time limit is Undecided. OMPL's process-wide
/// seed is options.seed of the first call in the process (later seeds are ignored). Throws
/// PlanInputError when start or goal is outside the ranges or not safe, std::invalid_argument
/// for an unknown planner or wrong sizes (every planner, in a build without OMPL),
/// kernel::Cancelled when cancelled.
PlanResult planWithOmpl(const CSpaceMap& map, const std::vector<Dof>& dofs,
                        const std::vector<double>& from, const std::vector<double>& to,
                        const std::string& planner, const PlanOptions& options = {});

} // namespace orienteer::mapmakers
