#include "orienteer/ui/map_build_job.hpp"

#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/kernel/cancelled.hpp"

#include "orienteer/ui/queued_call.hpp"

#include <QPointer>

#include <exception>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

MapBuildJob::MapBuildJob(QObject* parent) : QObject(parent) {
    qRegisterMetaType<std::shared_ptr<const mm::CSpaceMap>>();
}

MapBuildJob::~MapBuildJob() {
    cancel();
    if (worker_.joinable()) worker_.join();
}

std::vector<std::string> MapBuildJob::methods() {
    std::vector<std::string> names{"analytic"};
    for (const std::string& m : mm::projectionMethodNames())
        names.push_back(m);
    return names;
}

void MapBuildJob::cancel() {
    cancel_ = true;
}

void MapBuildJob::wait() {
    if (worker_.joinable()) worker_.join();
}

bool MapBuildJob::start(const mm::Scene& scene, const MapBuildRequest& request) {
    if (running_) return false;
    if (worker_.joinable()) worker_.join();
    cancel_ = false;
    running_ = true;
    QPointer<MapBuildJob> self(this);
    // Everything the worker reports goes through queued calls into this object's thread.
    auto post = [self](auto&& f) { queuedCall(self, std::forward<decltype(f)>(f)); };
    worker_ = std::thread([this, scene, request, post] {
        try {
            std::shared_ptr<const mm::CSpaceMap> map;
            if (request.method == "analytic") {
                mm::PreciseBuildOptions options;
                options.progress = [&](std::size_t done, std::size_t total) {
                    if (cancel_) throw kernel::Cancelled();
                    if (total > 0)
                        post([f = double(done) / total](MapBuildJob& j) { emit j.progress(f); });
                };
                auto built =
                    std::make_shared<mm::PreciseMap>(mm::PreciseMap::build(scene, options));
                if (cancel_) throw kernel::Cancelled();
                map = built;
            } else {
                mm::ProjectionOptions options;
                options.depth = request.depth;
                options.workspaceDepth = request.workspaceDepth;
                options.threads = request.threads;
                options.cancel = &cancel_;
                options.progress = [&](double f) {
                    post([f](MapBuildJob& j) { emit j.progress(f); });
                };
                map = mm::buildOmnimodelMap(scene, request.method, options);
            }
            post([map](MapBuildJob& j) {
                j.running_ = false;
                // Cancel pressed before the result reached the window wins, however fast the
                // build was: the user asked for no new map.
                if (j.cancel_)
                    emit j.cancelled();
                else
                    emit j.finished(map);
            });
        } catch (const kernel::Cancelled&) {
            post([](MapBuildJob& j) {
                j.running_ = false;
                emit j.cancelled();
            });
        } catch (const std::exception& e) {
            post([message = QString::fromStdString(e.what())](MapBuildJob& j) {
                j.running_ = false;
                emit j.failed(message);
            });
        }
    });
    return true;
}

} // namespace orienteer::ui
