#pragma once
// The few libspnav calls the SpaceMouse needs, behind plain functions: libspnav's header pulls
// in Xlib, whose macros (None, Bool, Status, ...) clash with Qt, so only
// space_mouse_device.cpp includes it. Built without libspnav, the device is never there.
#include <array>

namespace orienteer::ui::spacenav {

struct Event {
    enum class Kind { None, Motion, Button, Other } kind = Kind::None;
    std::array<int, 6> axes{}; ///< Motion: x, y, z, rx, ry, rz
    unsigned periodMs = 0;     ///< Motion: ms since the previous motion event (0: unknown)
    int button = 0;            ///< Button
    bool pressed = false;      ///< Button
};

/// Connects to spacenavd; false when the daemon (or libspnav) is not there.
bool open();
void close();
/// The connection's socket, for a QSocketNotifier; −1 when closed.
int fd();
/// The next pending event without blocking (Kind::None when there is none).
Event poll();

} // namespace orienteer::ui::spacenav
