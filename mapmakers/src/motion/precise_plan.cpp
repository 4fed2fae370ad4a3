// planOnPreciseMap (motion/plan.hpp): the cell search of cell_planner.hpp over an interval
// division of the map's set (precise_division.hpp), refined where the route is undecided.
#include "orienteer/mapmakers/motion/plan.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "cell_planner.hpp"
#include "lazy_route.hpp"
#include "precise_division.hpp"

#include <algorithm>
#include <sstream>

namespace orienteer::mapmakers {

namespace {

using detail::PreciseDivision;

/// Checks an endpoint against the map itself (not its cells).
void checkEndpoint(const PreciseMap& map, const std::vector<double>& q, PlanInputError::End end) {
    const std::string name = end == PlanInputError::End::Start ? "start" : "goal";
    const std::vector<Dof>& dofs = map.dofs();
    for (std::size_t k = 0; k < dofs.size(); ++k)
        if (!(q[k] >= dofs[k].lo && q[k] <= dofs[k].hi))
            throw PlanInputError(end, name + " is outside the map's range of " + dofs[k].fullName);
    const Classification c = map.classify(q);
    if (c == Classification::Prohibited)
        throw PlanInputError(end, name + " is prohibited by the map");
    if (c == Classification::Contact)
        throw PlanInputError(end, name + " is in contact (on the C-space obstacle's surface, "
                                         "within the map's tolerance): a path starts and ends "
                                         "at safe configurations");
}

/// Refines the cells holding q (and its copies a whole turn away) until they are all safe;
/// false when one stays undecided at the deepest division.
bool refineAround(PreciseDivision& division, const std::vector<Dof>& dofs,
                  const std::vector<double>& q) {
    for (const std::vector<double>& r : detail::representatives(dofs, q))
        for (;;) {
            bool refined = false, undecided = false;
            for (const PreciseDivision::Node n : division.leavesAt(r)) {
                if (division.kind(n) == CellTree::Kind::Safe) continue;
                // q is safe, so a prohibited cell cannot hold it; a contact one may.
                if (!division.refinable(n)) {
                    undecided = true;
                    continue;
                }
                division.refine(n);
                refined = true;
            }
            if (division.timedOut()) return true; // reported by the search
            if (!refined) {
                if (undecided && r == q) return false;
                break;
            }
        }
    return true;
}

} // namespace

PlanResult planOnPreciseMap(const PreciseMap& map, const std::vector<double>& from,
                            const std::vector<double>& to, const PlanOptions& options) {
    const std::vector<Dof>& dofs = map.dofs();
    if (from.size() != dofs.size() || to.size() != dofs.size())
        throw std::invalid_argument("plan: expected " + std::to_string(dofs.size()) +
                                    " DOF values");
    if (options.maxDepth < 1 || options.maxDepth > 30 || options.startDepth > options.maxDepth)
        throw std::invalid_argument("plan: expected start depth ≤ max depth, 1 ≤ max depth ≤ 30");
    checkEndpoint(map, from, PlanInputError::End::Start);
    checkEndpoint(map, to, PlanInputError::End::Goal);
    // Fixed design parameters: the division and the search keep to the slice through the start
    // (fixed_dofs.hpp); the map traces its segments with the fixed values put back.
    const detail::FixedDofs fixed = detail::fixedParameters(dofs, from, to, options);
    const detail::FixedDofsMap slice(map, fixed);
    const std::vector<Dof> searchedDofs = fixed.searchedDofs(dofs);
    const std::vector<double> searchedFrom = fixed.searched(from), searchedTo = fixed.searched(to);
    detail::PlanBudget budget(options);
    // Auto: one halving of every DOF; the routes refine the rest (lazy_route.hpp).
    const int startDepth = options.startDepth >= 0 ? options.startDepth : 1;
    PreciseDivision division(map, std::min(startDepth, options.maxDepth), options.maxDepth, budget,
                             fixed);
    std::size_t searched = 0, searches = 0;
    auto undecided = [&](const std::string& why) {
        PlanResult r;
        r.why = why;
        r.cellsSearched = searched;
        r.searches = searches;
        r.cellsInMap = division.cellCount();
        return r;
    };
    auto timeLimit = [&] {
        std::ostringstream o;
        o << "time limit of " << budget.limit() << " s reached while dividing the map ("
          << division.cellCount() << " cells)";
        return undecided(o.str());
    };
    for (const auto* q : {&from, &to})
        if (!refineAround(division, dofs, *q)) {
            std::ostringstream o;
            o << (q == &from ? "start" : "goal")
              << " is so near the obstacle that no cell around it at depth " << options.maxDepth
              << " is proven safe by interval arithmetic; a deeper division may decide";
            return undecided(o.str());
        }
    if (division.timedOut() || budget.expired()) return timeLimit();
    for (;;) {
        // Refine along the cheapest route until it is safe or none is left (lazy_route.hpp);
        // then the cell search over the division decides, as over any conservative cell tree.
        detail::LazyRouter router(division, dofs, from, to, budget);
        for (;;) {
            const detail::LazyRoute l = router.step(searched);
            ++searches;
            if (division.timedOut() || budget.expired()) return timeLimit();
            if (l != detail::LazyRoute::Refined) break;
        }
        const CellTree cells = division.cells();
        detail::CellPlanner planner(cells, slice, searchedDofs, budget, options.seed);
        PlanResult r = planner.run(searchedFrom, searchedTo);
        fixed.expand(r);
        searched = r.cellsSearched += searched;
        r.searches = ++searches;
        if (r.status != PlanStatus::Undecided || planner.contactRoute().empty()) return r;
        // Only undecided cells join start and goal: halve those on the route and search again.
        bool refined = false;
        for (const CellGraph::Leaf l : planner.contactRoute()) {
            const PreciseDivision::Node n = division.leafNode(l);
            if (!division.refinable(n)) continue;
            division.refine(n);
            refined = true;
        }
        if (division.timedOut() || budget.expired()) return timeLimit();
        if (!refined) {
            std::ostringstream o;
            o << "start and goal are joined only through cells that interval arithmetic leaves "
                 "undecided at the deepest division (the fewest a route crosses: "
              << r.contactCellsOnRoute << ", at depth " << options.maxDepth << ")";
            r.why = o.str();
            return r;
        }
    }
}

} // namespace orienteer::mapmakers
