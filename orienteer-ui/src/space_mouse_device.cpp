#include "space_mouse_device.hpp"

#ifdef ORIENTEER_HAVE_SPNAV
#include <spnav.h>
#endif

namespace orienteer::ui::spacenav {

#ifdef ORIENTEER_HAVE_SPNAV

bool open() {
    return spnav_open() != -1;
}

void close() {
    spnav_close();
}

int fd() {
    return spnav_fd();
}

Event poll() {
    spnav_event e;
    Event out;
    if (spnav_poll_event(&e) == 0) return out;
    switch (e.type) {
    case SPNAV_EVENT_MOTION:
        out.kind = Event::Kind::Motion;
        out.axes = {e.motion.x, e.motion.y, e.motion.z, e.motion.rx, e.motion.ry, e.motion.rz};
        out.periodMs = e.motion.period;
        break;
    case SPNAV_EVENT_BUTTON:
        out.kind = Event::Kind::Button;
        out.button = e.button.bnum;
        out.pressed = e.button.press != 0;
        break;
    default:
        out.kind = Event::Kind::Other;
    }
    return out;
}

#else

bool open() {
    return false;
}
void close() {}
int fd() {
    return -1;
}
Event poll() {
    return {};
}

#endif

} // namespace orienteer::ui::spacenav
