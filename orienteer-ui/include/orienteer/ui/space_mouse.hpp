#pragma once
// The SpaceMouse (thesis §4) through libspnav, when spacenavd runs: open() connects, a
// QSocketNotifier on the connection's socket wakes the event loop, and each motion event comes
// out as motion(values, seconds). Without the daemon (or a build without libspnav) open() is
// false and statusNote() says so: the feature is simply off, never an error.
// space_mouse_mapping.hpp turns the values into a move.
#include "orienteer/ui/space_mouse_mapping.hpp"

#include <QObject>
#include <QString>

class QSocketNotifier;

namespace orienteer::ui {

class SpaceMouse : public QObject {
    Q_OBJECT
  public:
    explicit SpaceMouse(QObject* parent = nullptr);
    /// Closes the connection.
    ~SpaceMouse() override;

    /// Connects to spacenavd; false (the feature off) when it is not running.
    bool open();
    bool isOpen() const { return notifier_ != nullptr; }
    /// A line for the status bar: "SpaceMouse: on" or why it is off.
    QString statusNote() const;

  signals:
    /// A motion event: the six axis values and the time they stand for (the event's period,
    /// at most 0.1 s; 1/60 s when the daemon gives none).
    void motion(const orienteer::ui::SpaceMouseValues& values, double seconds);
    void button(int number, bool pressed);

  private:
    void readEvents();

    QSocketNotifier* notifier_ = nullptr;
    bool tried_ = false;
};

} // namespace orienteer::ui
