#include "orienteer/mapmakers/motion/plan.hpp"

#include "cell_planner.hpp"

namespace orienteer::mapmakers {

PlanResult planOnCellTree(const CellTree& map, const std::vector<Dof>& dofs,
                          const std::vector<double>& from, const std::vector<double>& to,
                          const PlanOptions& options) {
    if (from.size() != map.dofCount() || to.size() != map.dofCount())
        throw std::invalid_argument("plan: expected " + std::to_string(map.dofCount()) +
                                    " DOF values");
    detail::PlanBudget budget(options);
    return detail::CellPlanner(map, map, dofs, budget, options.seed).run(from, to);
}

} // namespace orienteer::mapmakers
