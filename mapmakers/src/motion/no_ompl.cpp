// This build has no OMPL (CMake option ORIENTEER_OMPL off, or libompl-dev not found): no OMPL
// planner names, and planWithOmpl refuses (motion/plan.hpp). ompl_plan.cpp replaces this file.
#include "orienteer/mapmakers/motion/plan.hpp"

namespace orienteer::mapmakers {

std::vector<std::string> omplPlannerNames() {
    return {};
}

PlanResult planWithOmpl(const CSpaceMap&, const std::vector<Dof>&, const std::vector<double>&,
                        const std::vector<double>&, const std::string& planner,
                        const PlanOptions&) {
    throw std::invalid_argument("plan: OMPL planner '" + planner +
                                "' requested, but this build has no OMPL");
}

} // namespace orienteer::mapmakers
