#include "orienteer/ui/orienteer_app.hpp"

#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/drive_start.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/orienteer_args.hpp"
#include "orienteer/ui/window_screenshot.hpp"

#include <QApplication>
#include <QImage>
#include <QMainWindow>
#include <QPixmap>
#include <QString>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace orienteer::ui {

namespace {

namespace mm = orienteer::mapmakers;

const QSize kDefaultWindowSize(1280, 800);

/// Bad input (exit 2) or another failure (exit 1), with a message for stderr.
struct Failure {
    int status;
    std::string message;
};

bool envSet(const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0';
}

/// A window can open: a display is named, or the user chose a Qt platform plugin explicitly.
bool displayAvailable() {
    return envSet("DISPLAY") || envSet("WAYLAND_DISPLAY") || envSet("QT_QPA_PLATFORM");
}

std::string noDisplayAdvice(const OrienteerArgs& args) {
    const std::string scene = args.scene.value_or("SCENE");
    return "orienteer: no display (DISPLAY and WAYLAND_DISPLAY are unset), so the window cannot "
           "open.\n"
           "Take a screenshot instead, which needs no display:\n"
           "  orienteer " +
           scene +
           " --at CONFIG --screenshot OUT.png [--size WxH]\n"
           "or run the window on a virtual display: xvfb-run orienteer " +
           scene + "\n";
}

int runScreenshot(const OrienteerArgs& args, int argc, char** argv) {
    // Before QApplication: the offscreen platform needs no display (docs/cspace.md "orienteer").
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    WindowScreenshot shot;
    try {
        std::function<void(MainWindow&)> prepare;
        if (args.drive) prepare = [&args](MainWindow& w) { startDrive(w, *args.drive, args.free); };
        shot = screenshotMainWindow(*args.scene, args.map, *args.at,
                                    args.size.value_or(kDefaultWindowSize), prepare);
    } catch (const ScreenshotInputError& e) {
        throw Failure{2, e.what()};
    }
    if (!shot.image.save(QString::fromStdString(*args.screenshot), "PNG"))
        throw Failure{1, "cannot write '" + *args.screenshot + "'"};
    std::cout << "classification: "
              << (shot.classified ? std::string(mm::toString(shot.classification)) : "unknown")
              << "\n";
    return 0;
}

int runWindow(const OrienteerArgs& args, int argc, char** argv) {
    if (!displayAvailable()) throw Failure{1, noDisplayAdvice(args)};
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Orienteer");
    QApplication::setApplicationName("orienteer");
    MainWindow window;
    if (args.scene) {
        try {
            window.openScene(QString::fromStdString(*args.scene));
        } catch (const mm::SceneError& e) {
            throw Failure{2, e.what()};
        }
        if (args.map) {
            try {
                window.openMap(QString::fromStdString(*args.map));
            } catch (const std::exception& e) {
                throw Failure{2, std::string("--map: ") + e.what()};
            }
        }
        try {
            if (args.at) moveWindowTo(window, *args.at);
        } catch (const ScreenshotInputError& e) {
            throw Failure{2, e.what()};
        }
    }
    if (args.size) window.resize(*args.size);
    window.enableSpaceMouse();
    window.show();
    if (args.drive) {
        try {
            startDrive(window, *args.drive, args.free); // shown: its docks laid out as toggled
        } catch (const ScreenshotInputError& e) {
            throw Failure{2, e.what()};
        }
    }
    return app.exec();
}

} // namespace

std::string orienteerHelp() {
    return R"(orienteer - walk through a configuration-space map (Orienteer)

Usage:
  orienteer [SCENE [--map MAP] [--at CONFIG]]
      Open the application window on SCENE (and MAP, or build one from the window),
      starting at CONFIG (default: the scene's initial configuration).
  orienteer SCENE [--map MAP] --at CONFIG --screenshot OUT.png [--size WxH]
      Headless: render the main window off-screen at CONFIG, write OUT.png, print
      "classification: <word>" and exit. Needs no display.
  orienteer --help
      This text.

SCENE is a scene file (.json) or an OMPL.app problem (.cfg), converted as "cspace import" does
(File > Save scene as... writes it as a scene file).
CONFIG is a comma-separated list of DOF=value, e.g. "slider.x=1.5,slider.y=0,slider.theta=0.3".
--size WxH sets the window (or screenshot) size in pixels; default 1280x800.
--drive "dof=value,..." [--free "dof,..."] (with --map, an analytic or cell-tree map): start in Drive mode
with those DOFs driven (to the values) and free, the rest fixed, as "cspace drive" drives.
Without a display (no DISPLAY / WAYLAND_DISPLAY), use --screenshot or xvfb-run.
Exit status: 0 success, 2 bad input (the message names the file, key or line), 1 other failure.
)";
}

int runOrienteer(int argc, char** argv) {
    try {
        const OrienteerArgs args =
            parseOrienteerArgs(std::vector<std::string>(argv + 1, argv + argc));
        if (args.help) {
            std::cout << orienteerHelp();
            return 0;
        }
        return args.screenshotMode() ? runScreenshot(args, argc, argv)
                                     : runWindow(args, argc, argv);
    } catch (const UsageError& e) {
        std::cerr << "orienteer: " << e.what() << "\n";
        return 2;
    } catch (const Failure& f) {
        std::cerr << (f.message.rfind("orienteer:", 0) == 0 ? "" : "orienteer: ") << f.message
                  << (f.message.ends_with('\n') ? "" : "\n");
        return f.status;
    } catch (const mm::PieceError& e) {
        std::cerr << "orienteer: cannot draw the scene: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "orienteer: " << e.what() << "\n";
        return 1;
    }
}

} // namespace orienteer::ui
