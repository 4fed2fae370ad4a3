// planWithOmpl (motion/plan.hpp): an OMPL 1.5 geometric planner over a map. The map is OMPL's
// StateValidityChecker (classify: safe or not) and its exact short-way trace OMPL's
// MotionValidator, so every motion OMPL accepts is continuous-checked, unlike OMPL's own
// DiscreteMotionValidator. DOFs that wrap (periodic.hpp) are SO2 subspaces, the others real
// intervals: OMPL's interpolation then goes the short way round, as traceShortWay does.
// Built only when CMake finds OMPL (ORIENTEER_OMPL); no_ompl.cpp stands in otherwise.
#include "orienteer/mapmakers/motion/plan.hpp"

#include "orienteer/kernel/cancelled.hpp"
#include "orienteer/mapmakers/periodic.hpp"

#include "fixed_dofs.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>

namespace orienteer::mapmakers {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Config = std::vector<double>;

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

const std::map<std::string, Factory>& factories() {
    static const std::map<std::string, Factory> f = {
        {"rrtconnect", [](auto si) { return std::make_shared<og::RRTConnect>(si); }},
        {"rrt", [](auto si) { return std::make_shared<og::RRT>(si); }},
        {"prm", [](auto si) { return std::make_shared<og::PRM>(si); }},
        {"kpiece", [](auto si) { return std::make_shared<og::KPIECE1>(si); }},
        {"bkpiece", [](auto si) { return std::make_shared<og::BKPIECE1>(si); }},
        {"lbkpiece", [](auto si) { return std::make_shared<og::LBKPIECE1>(si); }},
        {"est", [](auto si) { return std::make_shared<og::EST>(si); }},
        {"sbl", [](auto si) { return std::make_shared<og::SBL>(si); }},
    };
    return f;
}

/// One subspace a DOF: SO2 (values in [−π, π)) for a DOF that wraps, else a real interval.
class DofSpace {
  public:
    explicit DofSpace(const std::vector<Dof>& dofs) : dofs_(dofs) {
        space_ = std::make_shared<ob::CompoundStateSpace>();
        for (const Dof& d : dofs) {
            if (wraps(d)) {
                space_->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
            } else {
                auto r = std::make_shared<ob::RealVectorStateSpace>(1);
                r->setBounds(d.lo, d.hi);
                space_->addSubspace(r, 1.0);
            }
        }
        space_->lock();
    }
    ob::StateSpacePtr space() const { return space_; }
    std::size_t size() const { return dofs_.size(); }

    void toConfig(const ob::State* s, Config& q) const {
        const auto* c = s->as<ob::CompoundState>();
        q.resize(dofs_.size());
        for (std::size_t k = 0; k < dofs_.size(); ++k)
            q[k] = wraps(dofs_[k])
                       ? wrapValue(dofs_[k], c->as<ob::SO2StateSpace::StateType>(k)->value)
                       : c->as<ob::RealVectorStateSpace::StateType>(k)->values[0];
    }
    void fromConfig(const Config& q, ob::State* s) const {
        auto* c = s->as<ob::CompoundState>();
        for (std::size_t k = 0; k < dofs_.size(); ++k) {
            if (wraps(dofs_[k])) {
                // Into [−π, π): OMPL's SO2 range.
                double v = std::remainder(q[k], 2 * std::numbers::pi);
                if (v >= std::numbers::pi) v -= 2 * std::numbers::pi;
                c->as<ob::SO2StateSpace::StateType>(k)->value = v;
            } else {
                c->as<ob::RealVectorStateSpace::StateType>(k)->values[0] = q[k];
            }
        }
    }

  private:
    std::vector<Dof> dofs_;
    std::shared_ptr<ob::CompoundStateSpace> space_;
};

/// KPIECE's grid: the first (up to) three DOFs, cells a twentieth of their ranges (OMPL's default
/// projections of SE(2) and SE(3) are the position, the first DOFs of an imported problem).
class FirstDofsProjection : public ob::ProjectionEvaluator {
  public:
    FirstDofsProjection(const DofSpace& space, const std::vector<Dof>& dofs)
        : ob::ProjectionEvaluator(space.space()), space_(space),
          dims_(std::min<std::size_t>(3, dofs.size())) {
        cellSizes_.resize(dims_);
        for (std::size_t k = 0; k < dims_; ++k)
            cellSizes_[k] = (dofs[k].hi - dofs[k].lo) / 20;
    }
    unsigned int getDimension() const override { return static_cast<unsigned>(dims_); }
    void project(const ob::State* s, Eigen::Ref<Eigen::VectorXd> out) const override {
        Config q;
        space_.toConfig(s, q);
        for (std::size_t k = 0; k < dims_; ++k)
            out[static_cast<Eigen::Index>(k)] = q[k];
    }

  private:
    const DofSpace& space_;
    std::size_t dims_;
};

/// The map's exact trace, the short way round: a motion is valid when it traces safe.
class TraceValidator : public ob::MotionValidator {
  public:
    TraceValidator(const ob::SpaceInformationPtr& si, const CSpaceMap& map,
                   const std::vector<Dof>& dofs, const DofSpace& space)
        : ob::MotionValidator(si), map_(map), dofs_(dofs), space_(space) {}
    bool checkMotion(const ob::State* a, const ob::State* b) const override {
        Config qa, qb;
        space_.toConfig(a, qa);
        space_.toConfig(b, qb);
        const bool ok = traceShortWay(map_, dofs_, qa, qb).classification == Classification::Safe;
        ok ? ++valid_ : ++invalid_;
        return ok;
    }
    bool checkMotion(const ob::State* a, const ob::State* b,
                     std::pair<ob::State*, double>& lastValid) const override {
        Config qa, qb;
        space_.toConfig(a, qa);
        space_.toConfig(b, qb);
        const TraceResult t = traceShortWay(map_, dofs_, qa, qb);
        if (t.classification == Classification::Safe) {
            ++valid_;
            return true;
        }
        ++invalid_;
        // The last valid state: just before the first non-safe point (OMPL's convention).
        if (lastValid.first) si_->getStateSpace()->interpolate(a, b, 0.99 * t.t, lastValid.first);
        lastValid.second = 0.99 * t.t;
        return false;
    }

  private:
    const CSpaceMap& map_;
    const std::vector<Dof>& dofs_;
    const DofSpace& space_;
};

} // namespace

std::vector<std::string> omplPlannerNames() {
    std::vector<std::string> names;
    for (const auto& [name, _] : factories())
        names.push_back(name);
    return names;
}

PlanResult planWithOmpl(const CSpaceMap& map, const std::vector<Dof>& dofs,
                        const std::vector<double>& from, const std::vector<double>& to,
                        const std::string& planner, const PlanOptions& options) {
    const auto factory = factories().find(planner);
    if (factory == factories().end())
        throw std::invalid_argument("plan: unknown OMPL planner '" + planner + "'");
    if (from.size() != dofs.size() || to.size() != dofs.size() || map.dofCount() != dofs.size())
        throw std::invalid_argument("plan: expected " + std::to_string(map.dofCount()) +
                                    " DOF values");
    // Fixed design parameters: plan in the slice through the start (fixed_dofs.hpp).
    if (const detail::FixedDofs fixed = detail::fixedParameters(dofs, from, to, options);
        fixed.any()) {
        const detail::FixedDofsMap slice(map, fixed);
        PlanResult r = planWithOmpl(slice, fixed.searchedDofs(dofs), fixed.searched(from),
                                    fixed.searched(to), planner, options);
        fixed.expand(r);
        return r;
    }
    for (const auto end : {PlanInputError::End::Start, PlanInputError::End::Goal}) {
        const bool start = end == PlanInputError::End::Start;
        const Config& q = start ? from : to;
        const std::string name = start ? "start" : "goal";
        for (std::size_t k = 0; k < dofs.size(); ++k)
            if (!(q[k] >= dofs[k].lo && q[k] <= dofs[k].hi))
                throw PlanInputError(end,
                                     name + " is outside the map's range of " + dofs[k].fullName);
        const Classification c = map.classify(q);
        if (c != Classification::Safe)
            throw PlanInputError(end, name + " is " + std::string(toString(c)) +
                                          " by the map: a path starts and ends at safe "
                                          "configurations");
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    // OMPL's generators all derive from one process-wide seed, fixed before the first of them
    // is made; later calls only warn (docs/cspace.md: one plan a process is reproducible).
    static const bool seeded = (ompl::RNG::setSeed(options.seed), true);
    (void)seeded;
    const DofSpace space(dofs);
    og::SimpleSetup setup(space.space());
    const ob::SpaceInformationPtr si = setup.getSpaceInformation();
    setup.setStateValidityChecker([&](const ob::State* s) {
        Config q;
        space.toConfig(s, q);
        return map.classify(q) == Classification::Safe;
    });
    si->setMotionValidator(std::make_shared<TraceValidator>(si, map, dofs, space));
    space.space()->registerDefaultProjection(std::make_shared<FirstDofsProjection>(space, dofs));
    ob::ScopedState<> start(space.space()), goal(space.space());
    space.fromConfig(from, start.get());
    space.fromConfig(to, goal.get());
    setup.setStartAndGoalStates(start, goal);
    setup.setPlanner(factory->second(si));
    setup.setup();
    ob::PlannerTerminationCondition stop = ob::plannerOrTerminationCondition(
        ob::timedPlannerTerminationCondition(options.timeLimit),
        ob::PlannerTerminationCondition([&] { return options.cancel && options.cancel->load(); }));
    const ob::PlannerStatus status = setup.solve(stop);
    if (options.cancel && options.cancel->load()) throw kernel::Cancelled();
    PlanResult r;
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
        std::ostringstream o;
        o << "OMPL's " << planner << " found no path in " << options.timeLimit
          << " s (a sampling planner proves nothing)";
        r.why = o.str();
        return r;
    }
    r.status = PlanStatus::Found;
    const og::PathGeometric& path = setup.getSolutionPath();
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
        Config q;
        space.toConfig(path.getState(i), q);
        r.path.push_back(std::move(q));
    }
    // The ends exactly as given (the SO2 subspace holds an angle in [−π, π)).
    r.path.front() = from;
    r.path.back() = to;
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
        r.length += shortWayLength(dofs, r.path[i], r.path[i + 1]);
    return r;
}

} // namespace orienteer::mapmakers
