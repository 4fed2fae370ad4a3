#include "orienteer/mapmakers/motion/plan.hpp"

#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "cell_planner.hpp"
#include "fixed_dofs.hpp"

namespace orienteer::mapmakers {

PlanResult planOnCellTree(const CellTree& map, const std::vector<Dof>& dofs,
                          const std::vector<double>& from, const std::vector<double>& to,
                          const PlanOptions& options) {
    if (from.size() != map.dofCount() || to.size() != map.dofCount())
        throw std::invalid_argument("plan: expected " + std::to_string(map.dofCount()) +
                                    " DOF values");
    const detail::FixedDofs fixed = detail::fixedParameters(dofs, from, to, options);
    detail::PlanBudget budget(options);
    if (!fixed.any())
        return detail::CellPlanner(map, map, dofs, budget, options.seed).run(from, to);
    // The slice through the start: its cells are the map's, so its trace is the map's.
    const CellTree slice = detail::sliceCellTree(map, fixed);
    PlanResult r = detail::CellPlanner(slice, slice, fixed.searchedDofs(dofs), budget, options.seed)
                       .run(fixed.searched(from), fixed.searched(to));
    fixed.expand(r);
    return r;
}

PlanResult planOnMap(const CSpaceMap& map, const std::vector<Dof>& dofs,
                     const std::vector<double>& from, const std::vector<double>& to,
                     const PlanOptions& options) {
    if (const auto* tree = dynamic_cast<const CellTree*>(&map))
        return planOnCellTree(*tree, dofs, from, to, options);
    if (const auto* precise = dynamic_cast<const PreciseMap*>(&map))
        return planOnPreciseMap(*precise, from, to, options);
    throw PlanUnavailable("plan works on cell-tree and analytic maps, not on " + map.method() +
                          " maps");
}

} // namespace orienteer::mapmakers
