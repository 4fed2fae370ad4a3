#pragma once
// Motion planning for the window (thesis §9.6.2; docs/cspace.md "cspace plan") on a worker
// thread, as MapBuildJob builds maps: the outcome arrives as a queued signal on the thread that
// owns the job, and cancel() stops the planner at its next poll.
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/motion/plan.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/ui/worker_job.hpp"

#include <QString>

#include <memory>
#include <vector>

namespace orienteer::ui {

class PlanJob : public WorkerJob {
    Q_OBJECT
  public:
    explicit PlanJob(QObject* parent = nullptr);

    /// Plans on `map` (kept alive by the job until the worker ends) from `from` to `to`.
    /// `options.cancel` is the job's own. False when a plan is already running.
    bool start(std::shared_ptr<const mapmakers::CSpaceMap> map, std::vector<mapmakers::Dof> dofs,
               std::vector<double> from, std::vector<double> to, mapmakers::PlanOptions options);

  signals:
    void finished(const orienteer::mapmakers::PlanResult& result);
    /// Bad start or goal, or no planner for the map: the one-sentence reason.
    void failed(const QString& message);
    void cancelled();
};

} // namespace orienteer::ui
