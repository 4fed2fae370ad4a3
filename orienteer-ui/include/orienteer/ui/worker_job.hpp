#pragma once
// A job that computes one result on a worker thread and reports it on the thread that owns the
// job (PlanJob, DriveJob, MapBuildJob): finished(result), cancelled(), or failed(message), each
// through a queued call (queued_call.hpp). A cancel asked before the result reaches the owner
// wins: the user asked for no new result, however fast it came. The derived class declares the
// three signals (and any others its compute posts, such as a map build's progress).
#include "orienteer/kernel/cancelled.hpp"
#include "orienteer/ui/queued_call.hpp"

#include <QObject>
#include <QPointer>
#include <QString>

#include <atomic>
#include <exception>
#include <thread>
#include <type_traits>
#include <utility>

namespace orienteer::ui {

class WorkerJob : public QObject {
  public:
    using QObject::QObject;
    /// Cancels and waits for the worker.
    ~WorkerJob() override {
        cancel();
        wait();
    }

    void cancel() { cancel_ = true; }
    bool running() const { return running_; }
    /// Blocks until the worker has stopped (its signal still arrives through the event loop).
    void wait() {
        if (worker_.joinable()) worker_.join();
    }

  protected:
    /// Runs compute() (which polls cancelFlag()) on a new worker; false when one is running. A
    /// compute that takes an argument is given `post`, which runs f(Job&) on the owner's thread
    /// (for progress reports).
    template <class Job, class Compute> bool launch(Job* job, Compute compute) {
        if (running_) return false;
        wait();
        cancel_ = false;
        running_ = true;
        QPointer<Job> self(job);
        auto post = [self](auto&& f) { queuedCall(self, std::forward<decltype(f)>(f)); };
        worker_ = std::thread([compute = std::move(compute), post]() mutable {
            try {
                auto result = [&] {
                    if constexpr (std::is_invocable_v<Compute&, decltype(post)&>)
                        return compute(post);
                    else
                        return compute();
                }();
                post([result = std::move(result)](Job& j) {
                    j.running_ = false;
                    if (j.cancel_)
                        emit j.cancelled();
                    else
                        emit j.finished(result);
                });
            } catch (const kernel::Cancelled&) {
                post([](Job& j) {
                    j.running_ = false;
                    emit j.cancelled();
                });
            } catch (const std::exception& e) {
                post([message = QString::fromStdString(e.what())](Job& j) {
                    j.running_ = false;
                    emit j.failed(message);
                });
            }
        });
        return true;
    }
    const std::atomic<bool>* cancelFlag() const { return &cancel_; }

  private:
    std::thread worker_;
    std::atomic<bool> cancel_{false};
    bool running_ = false;
};

} // namespace orienteer::ui
