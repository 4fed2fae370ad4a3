#include "orienteer/ui/drive_job.hpp"

#include "orienteer/mapmakers/motion/drive_cells.hpp"
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

DriveJob::DriveJob(QObject* parent) : WorkerJob(parent) {}

bool DriveJob::start(std::shared_ptr<const mm::CSpaceMap> map, mm::DriveRequest request) {
    const auto* precise = dynamic_cast<const mm::PreciseMap*>(map.get());
    const auto* cells = dynamic_cast<const mm::CellTree*>(map.get());
    if (!precise && !cells) return false;
    return launch(this, [map = std::move(map), precise, cells, request = std::move(request),
                         cancel = cancelFlag()] {
        mm::DriveOptions options;
        options.cancel = cancel;
        return precise ? mm::drive(*precise, request, options)
                       : mm::drive(*cells, request, options);
    });
}

} // namespace orienteer::ui
