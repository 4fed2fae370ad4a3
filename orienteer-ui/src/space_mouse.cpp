#include "orienteer/ui/space_mouse.hpp"

#include "space_mouse_device.hpp"

#include <QSocketNotifier>

#include <algorithm>

namespace orienteer::ui {

SpaceMouse::SpaceMouse(QObject* parent) : QObject(parent) {}

SpaceMouse::~SpaceMouse() {
    if (notifier_) spacenav::close();
}

bool SpaceMouse::open() {
    if (notifier_) return true;
    tried_ = true;
    if (!spacenav::open()) return false;
    const int fd = spacenav::fd();
    if (fd < 0) {
        spacenav::close();
        return false;
    }
    notifier_ = new QSocketNotifier(fd, QSocketNotifier::Read, this);
    connect(notifier_, &QSocketNotifier::activated, this, &SpaceMouse::readEvents);
    return true;
}

QString SpaceMouse::statusNote() const {
    if (notifier_) return "SpaceMouse: on";
#ifdef ORIENTEER_HAVE_SPNAV
    return tried_ ? "SpaceMouse: off (spacenavd is not running)" : "SpaceMouse: off";
#else
    return "SpaceMouse: off (built without libspnav)";
#endif
}

void SpaceMouse::readEvents() {
    for (;;) {
        const spacenav::Event e = spacenav::poll();
        if (e.kind == spacenav::Event::Kind::None) break;
        if (e.kind == spacenav::Event::Kind::Motion) {
            const double seconds = e.periodMs == 0 ? 1.0 / 60 : std::min(0.1, e.periodMs / 1000.0);
            emit motion(e.axes, seconds);
        } else if (e.kind == spacenav::Event::Kind::Button) {
            emit button(e.button, e.pressed);
        }
    }
}

} // namespace orienteer::ui
