#pragma once
// Builds a C-space map of a scene on a worker thread (the window never freezes): the omnimodel
// projections of thesis ch. 5 (buildOmnimodelMap) or the precise map of ch. 6
// (PreciseMap::build, method "analytic"). Progress and the outcome arrive as queued signals on
// the thread that owns the job; cancel() stops an omnimodel build promptly, a precise build after
// its current obstacle piece.
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"
#include "orienteer/ui/worker_job.hpp"

#include <QObject>
#include <QString>

#include <memory>
#include <string>

namespace orienteer::ui {

struct MapBuildRequest {
    std::string method = "collDetBSD"; ///< method name (docs/maps.md)
    int depth = -1;                    ///< C-space depth; < 0: the method's default
    int workspaceDepth = -1;           ///< omnimodel workspace depth; < 0: default
    unsigned threads = 0;              ///< 0: all cores
};

class MapBuildJob : public WorkerJob {
    Q_OBJECT
  public:
    explicit MapBuildJob(QObject* parent = nullptr);

    /// Every method the job can build, named as in docs/maps.md: "analytic" then the omnimodel
    /// methods.
    static std::vector<std::string> methods();

    /// Starts a build (the scene is copied). False when one is already running.
    bool start(const mapmakers::Scene& scene, const MapBuildRequest& request);

  signals:
    void progress(double fraction);
    void finished(std::shared_ptr<const orienteer::mapmakers::CSpaceMap> map);
    void failed(const QString& message);
    void cancelled();
};

} // namespace orienteer::ui
