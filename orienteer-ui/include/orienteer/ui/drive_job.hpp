#pragma once
// The mechanism's drive (thesis §9.6.1; mapmakers motion/drive.hpp) on a worker thread, as
// PlanJob plans: a long drive (a curved contact is traced chord by chord) must not freeze the
// window. The outcome arrives as a signal on the thread that owns the job; cancel() stops the
// drive at its next stretch.
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <thread>

namespace orienteer::ui {

class DriveJob : public QObject {
    Q_OBJECT
  public:
    explicit DriveJob(QObject* parent = nullptr);
    /// Cancels and waits for the worker.
    ~DriveJob() override;

    /// Drives `request` over `map` (kept alive by the job until the worker ends). False when a
    /// drive is already running.
    bool start(std::shared_ptr<const mapmakers::CSpaceMap> map, mapmakers::DriveRequest request);
    void cancel();
    bool running() const { return running_; }
    /// Blocks until the worker has stopped (its signal still arrives through the event loop).
    void wait();

  signals:
    void finished(const orienteer::mapmakers::DriveResult& result);
    /// Bad input (DriveInputError) or another failure: the one-sentence reason.
    void failed(const QString& message);
    void cancelled();

  private:
    std::thread worker_;
    std::atomic<bool> cancel_{false};
    bool running_ = false;
};

} // namespace orienteer::ui
