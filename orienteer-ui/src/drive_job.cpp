#include "orienteer/ui/drive_job.hpp"

#include "orienteer/kernel/cancelled.hpp"
#include "orienteer/mapmakers/motion/drive_cells.hpp"
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/ui/queued_call.hpp"

#include <QPointer>

#include <exception>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

DriveJob::DriveJob(QObject* parent) : QObject(parent) {}

DriveJob::~DriveJob() {
    cancel();
    if (worker_.joinable()) worker_.join();
}

void DriveJob::cancel() {
    cancel_ = true;
}

void DriveJob::wait() {
    if (worker_.joinable()) worker_.join();
}

bool DriveJob::start(std::shared_ptr<const mm::CSpaceMap> map, mm::DriveRequest request) {
    const auto* precise = dynamic_cast<const mm::PreciseMap*>(map.get());
    const auto* cells = dynamic_cast<const mm::CellTree*>(map.get());
    if (running_ || (!precise && !cells)) return false;
    if (worker_.joinable()) worker_.join();
    cancel_ = false;
    running_ = true;
    QPointer<DriveJob> self(this);
    auto post = [self](auto&& f) { queuedCall(self, std::forward<decltype(f)>(f)); };
    worker_ = std::thread(
        [this, map = std::move(map), precise, cells, request = std::move(request), post] {
            try {
                mm::DriveOptions options;
                options.cancel = &cancel_;
                mm::DriveResult result = precise ? mm::drive(*precise, request, options)
                                                 : mm::drive(*cells, request, options);
                post([result = std::move(result)](DriveJob& j) {
                    j.running_ = false;
                    if (j.cancel_)
                        emit j.cancelled();
                    else
                        emit j.finished(result);
                });
            } catch (const kernel::Cancelled&) {
                post([](DriveJob& j) {
                    j.running_ = false;
                    emit j.cancelled();
                });
            } catch (const std::exception& e) {
                post([message = QString::fromStdString(e.what())](DriveJob& j) {
                    j.running_ = false;
                    emit j.failed(message);
                });
            }
        });
    return true;
}

} // namespace orienteer::ui
