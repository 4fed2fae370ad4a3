#include "orienteer/ui/plan_job.hpp"

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

PlanJob::PlanJob(QObject* parent) : WorkerJob(parent) {
    qRegisterMetaType<mm::PlanResult>();
}

bool PlanJob::start(std::shared_ptr<const mm::CSpaceMap> map, std::vector<mm::Dof> dofs,
                    std::vector<double> from, std::vector<double> to, mm::PlanOptions options) {
    if (!map) return false;
    options.cancel = cancelFlag();
    return launch(this, [map = std::move(map), dofs = std::move(dofs), from = std::move(from),
                         to = std::move(to),
                         options] { return mm::planOnMap(*map, dofs, from, to, options); });
}

} // namespace orienteer::ui
