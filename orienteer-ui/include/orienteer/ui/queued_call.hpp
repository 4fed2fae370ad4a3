#pragma once
// Reporting from a worker thread to a QObject: f(object) runs later on the object's own thread
// (a queued call), and not at all if the object is gone by then. The background jobs
// (MapBuildJob, and PlanJob and DriveJob through worker_job.hpp) send their progress and
// outcome this way.
#include <QMetaObject>
#include <QPointer>

#include <utility>

namespace orienteer::ui {

template <class T, class F> void queuedCall(const QPointer<T>& self, F&& f) {
    QMetaObject::invokeMethod(
        self.data(),
        [self, f = std::forward<F>(f)]() mutable {
            if (self) f(*self);
        },
        Qt::QueuedConnection);
}

} // namespace orienteer::ui
