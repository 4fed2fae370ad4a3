#include "orienteer/ui/map_build_job.hpp"

#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/kernel/cancelled.hpp"

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

MapBuildJob::MapBuildJob(QObject* parent) : WorkerJob(parent) {
    qRegisterMetaType<std::shared_ptr<const mm::CSpaceMap>>();
}

std::vector<std::string> MapBuildJob::methods() {
    std::vector<std::string> names{"analytic"};
    for (const std::string& m : mm::projectionMethodNames())
        names.push_back(m);
    return names;
}

bool MapBuildJob::start(const mm::Scene& scene, const MapBuildRequest& request) {
    return launch(this, [scene, request, cancel = cancelFlag()](auto& post) {
        std::shared_ptr<const mm::CSpaceMap> map;
        if (request.method == "analytic") {
            mm::PreciseBuildOptions options;
            options.progress = [&](std::size_t done, std::size_t total) {
                if (*cancel) throw kernel::Cancelled();
                if (total > 0)
                    post([f = double(done) / total](MapBuildJob& j) { emit j.progress(f); });
            };
            auto built = std::make_shared<mm::PreciseMap>(mm::PreciseMap::build(scene, options));
            if (*cancel) throw kernel::Cancelled();
            map = built;
        } else {
            mm::ProjectionOptions options;
            options.depth = request.depth;
            options.workspaceDepth = request.workspaceDepth;
            options.threads = request.threads;
            options.cancel = cancel;
            options.progress = [&](double f) { post([f](MapBuildJob& j) { emit j.progress(f); }); };
            map = mm::buildOmnimodelMap(scene, request.method, options);
        }
        return map;
    });
}

} // namespace orienteer::ui
