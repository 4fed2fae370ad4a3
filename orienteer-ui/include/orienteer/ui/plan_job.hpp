#pragma once
// Motion planning for the window (thesis §9.6.2; docs/cspace.md "cspace plan") on a worker
// thread, as MapBuildJob builds maps: the outcome arrives as a queued signal on the thread that
// owns the job, and cancel() stops the planner at its next poll.
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/motion/plan.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

namespace orienteer::ui {

class PlanJob : public QObject {
    Q_OBJECT
  public:
    explicit PlanJob(QObject* parent = nullptr);
    /// Cancels and waits for the worker.
    ~PlanJob() override;

    /// Plans on `map` (kept alive by the job until the worker ends) from `from` to `to`.
    /// `options.cancel` is the job's own. False when a plan is already running.
    bool start(std::shared_ptr<const mapmakers::CSpaceMap> map, std::vector<mapmakers::Dof> dofs,
               std::vector<double> from, std::vector<double> to, mapmakers::PlanOptions options);
    void cancel();
    bool running() const { return running_; }
    /// Blocks until the worker has stopped (its signals still arrive through the event loop).
    void wait();

  signals:
    void finished(const orienteer::mapmakers::PlanResult& result);
    /// Bad start or goal, or no planner for the map: the one-sentence reason.
    void failed(const QString& message);
    void cancelled();

  private:
    std::thread worker_;
    std::atomic<bool> cancel_{false};
    bool running_ = false;
};

} // namespace orienteer::ui
