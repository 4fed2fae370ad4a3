#pragma once
// The mechanism's drive (thesis §9.6.1; mapmakers motion/drive.hpp) on a worker thread, as
// PlanJob plans: a long drive (a curved contact is traced chord by chord) must not freeze the
// window. The outcome arrives as a signal on the thread that owns the job; cancel() stops the
// drive at its next stretch.
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/ui/worker_job.hpp"

#include <QString>

#include <memory>

namespace orienteer::ui {

class DriveJob : public WorkerJob {
    Q_OBJECT
  public:
    explicit DriveJob(QObject* parent = nullptr);

    /// Drives `request` over `map` (kept alive by the job until the worker ends). False when a
    /// drive is already running.
    bool start(std::shared_ptr<const mapmakers::CSpaceMap> map, mapmakers::DriveRequest request);

  signals:
    void finished(const orienteer::mapmakers::DriveResult& result);
    /// Bad input (DriveInputError) or another failure: the one-sentence reason.
    void failed(const QString& message);
    void cancelled();
};

} // namespace orienteer::ui
