#include "orienteer/ui/plan_job.hpp"

#include "orienteer/kernel/cancelled.hpp"

#include "orienteer/ui/queued_call.hpp"

#include <QPointer>

#include <exception>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

PlanJob::PlanJob(QObject* parent) : QObject(parent) {
    qRegisterMetaType<mm::PlanResult>();
}

PlanJob::~PlanJob() {
    cancel();
    if (worker_.joinable()) worker_.join();
}

void PlanJob::cancel() {
    cancel_ = true;
}

void PlanJob::wait() {
    if (worker_.joinable()) worker_.join();
}

bool PlanJob::start(std::shared_ptr<const mm::CSpaceMap> map, std::vector<mm::Dof> dofs,
                    std::vector<double> from, std::vector<double> to, mm::PlanOptions options) {
    if (running_ || !map) return false;
    if (worker_.joinable()) worker_.join();
    cancel_ = false;
    running_ = true;
    options.cancel = &cancel_;
    QPointer<PlanJob> self(this);
    // Everything the worker reports goes through queued calls into this object's thread.
    auto post = [self](auto&& f) { queuedCall(self, std::forward<decltype(f)>(f)); };
    worker_ = std::thread([this, map = std::move(map), dofs = std::move(dofs),
                           from = std::move(from), to = std::move(to), options, post] {
        try {
            mm::PlanResult result = mm::planOnMap(*map, dofs, from, to, options);
            post([result = std::move(result)](PlanJob& j) {
                j.running_ = false;
                // Cancel pressed before the result reached the window wins, as for map builds.
                if (j.cancel_)
                    emit j.cancelled();
                else
                    emit j.finished(result);
            });
        } catch (const kernel::Cancelled&) {
            post([](PlanJob& j) {
                j.running_ = false;
                emit j.cancelled();
            });
        } catch (const std::exception& e) {
            post([message = QString::fromStdString(e.what())](PlanJob& j) {
                j.running_ = false;
                emit j.failed(message);
            });
        }
    });
    return true;
}

} // namespace orienteer::ui
