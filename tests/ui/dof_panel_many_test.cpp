// The DOF panel with many DOFs (issue #13 item 5): in a 1280 x 800 window every slider of a
// 12-DOF scene (two SE(3) nomads) and of an 18-DOF one (six_nomads_2d) can be scrolled into
// view, whole and wide enough to drag, and the window never asks for more than the screen.
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/main_window.hpp"

#include <QApplication>
#include <QFile>
#include <QGuiApplication>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include <string>

namespace {

using orienteer::ui::DofPanel;
using orienteer::ui::MainWindow;

// Two free boxes in 3-D, x, y, z, yaw, pitch, roll each: 12 DOFs.
const char* kTwelveDofs = R"({
  "name": "two-se3", "workspace": {"dims": 3, "box": [[-4, 4], [-4, 4], [-4, 4]]},
  "obstacles": [{"name": "floor", "shape": {"box": [[-4, 4], [-4, 4], [-4, -3.5]]}}],
  "nomads": [
    {"name": "a", "shape": {"box": [[-0.5, 0.5], [-0.3, 0.3], [-0.2, 0.2]]},
     "initial": {"x": -2},
     "dofs": [{"name": "x", "type": "translate", "axis": "x", "range": [-3, 3]},
              {"name": "y", "type": "translate", "axis": "y", "range": [-3, 3]},
              {"name": "z", "type": "translate", "axis": "z", "range": [-3, 3]},
              {"name": "yaw", "type": "rotate", "axis": "z", "range": [-3.14159, 3.14159]},
              {"name": "pitch", "type": "rotate", "axis": "y", "range": [-1.5, 1.5]},
              {"name": "roll", "type": "rotate", "axis": "x", "range": [-3.14159, 3.14159]}]},
    {"name": "b", "shape": {"box": [[-0.5, 0.5], [-0.3, 0.3], [-0.2, 0.2]]},
     "initial": {"x": 2},
     "dofs": [{"name": "x", "type": "translate", "axis": "x", "range": [-3, 3]},
              {"name": "y", "type": "translate", "axis": "y", "range": [-3, 3]},
              {"name": "z", "type": "translate", "axis": "z", "range": [-3, 3]},
              {"name": "yaw", "type": "rotate", "axis": "z", "range": [-3.14159, 3.14159]},
              {"name": "pitch", "type": "rotate", "axis": "y", "range": [-1.5, 1.5]},
              {"name": "roll", "type": "rotate", "axis": "x", "range": [-3.14159, 3.14159]}]}]
})";

QScrollArea* scrollOf(DofPanel* panel) {
    // DofPanel ← viewport ← QScrollArea (MainWindow::setScene).
    QWidget* viewport = panel->parentWidget();
    return viewport ? qobject_cast<QScrollArea*>(viewport->parentWidget()) : nullptr;
}

// Opens `scenePath` in a 1280 x 800 window and checks every slider and the window's size.
void expectEverySliderReachable(const QString& scenePath, std::size_t dofs) {
    MainWindow window(false);
    window.openScene(scenePath);
    window.resize(1280, 800);
    window.show();
    QApplication::processEvents();
    ASSERT_EQ(window.size(), QSize(1280, 800)) << "the window grew to fit its controls";

    const QSize minimum = window.minimumSizeHint().expandedTo(window.minimumSize());
    EXPECT_LE(minimum.width(), 1280);
    EXPECT_LE(minimum.height(), 800);
    const QSize screen = QGuiApplication::primaryScreen()->availableGeometry().size();
    EXPECT_LE(minimum.width(), screen.width()) << "screen " << screen.width();
    EXPECT_LE(minimum.height(), screen.height()) << "screen " << screen.height();

    DofPanel* panel = window.dofPanel();
    QScrollArea* scroll = scrollOf(panel);
    ASSERT_NE(scroll, nullptr);
    const QList<QSlider*> sliders = panel->findChildren<QSlider*>();
    ASSERT_EQ(static_cast<std::size_t>(sliders.size()), dofs);
    // A usable share at once (compact rows), the rest by scrolling.
    int seenAtOnce = 0;
    const QRect viewport = scroll->viewport()->rect();
    for (QSlider* s : sliders)
        if (viewport.contains(QRect(s->mapTo(scroll->viewport(), QPoint(0, 0)), s->size())))
            ++seenAtOnce;
    EXPECT_GE(seenAtOnce, 6) << "rows are not compact: " << seenAtOnce << " of " << dofs;
    for (QSlider* s : sliders) {
        scroll->ensureWidgetVisible(s, 0, 0);
        QApplication::processEvents();
        const QRect inViewport(s->mapTo(scroll->viewport(), QPoint(0, 0)), s->size());
        EXPECT_TRUE(viewport.contains(inViewport))
            << s->objectName().toStdString() << " cannot be scrolled into view";
        EXPECT_GE(s->width(), 80) << s->objectName().toStdString() << " too narrow to drag";
        const QRect inWindow(s->mapTo(&window, QPoint(0, 0)), s->size());
        EXPECT_TRUE(window.rect().contains(inWindow)) << s->objectName().toStdString();
    }
    EXPECT_FALSE(scroll->horizontalScrollBar()->isVisible()) << "rows wider than the dock";
}

} // namespace

TEST(DofPanelManyDofs, TwelveDofsAreEachReachableInA1280x800Window) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath("two_se3.json");
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(kTwelveDofs);
    f.close();
    expectEverySliderReachable(path, 12);
}

TEST(DofPanelManyDofs, EighteenDofsAreEachReachableInA1280x800Window) {
    expectEverySliderReachable(
        QString(ORIENTEER_SOURCE_DIR) + "/resources/scenes/six_nomads_2d.json", 18);
}
