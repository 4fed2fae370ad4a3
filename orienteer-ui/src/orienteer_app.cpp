#include "orienteer/ui/orienteer_app.hpp"

#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/configuration.hpp"
#include "orienteer/mapmakers/convex_pieces.hpp"
#include "orienteer/mapmakers/interference_checker.hpp"
#include "orienteer/mapmakers/scene_loader.hpp"
#include "orienteer/ui/image_view.hpp"
#include "orienteer/ui/offscreen_renderer.hpp"
#include "orienteer/ui/orienteer_args.hpp"
#include "orienteer/ui/workspace_picture.hpp"

#include <QApplication>
#include <QImage>
#include <QMainWindow>
#include <QPixmap>
#include <QString>

#include <cstdlib>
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

/// The scene and configuration the command line names. Throws Failure.
struct LoadedScene {
    mm::Scene scene;
    mm::Configuration q;
};

LoadedScene loadFromArgs(const OrienteerArgs& args) {
    LoadedScene loaded;
    try {
        loaded.scene = mm::loadScene(*args.scene);
    } catch (const mm::SceneError& e) {
        throw Failure{2, e.what()};
    }
    try {
        loaded.q = args.at ? mm::parseConfiguration(loaded.scene, *args.at)
                           : mm::initialConfiguration(loaded.scene);
    } catch (const mm::ConfigError& e) {
        throw Failure{2, "--at: " + std::string(e.what())};
    }
    if (args.map) throw Failure{1, "--map: reading map files is not implemented yet in this build"};
    return loaded;
}

/// The current main window: one view of the workspace, rendered off-screen (DESIGN.md
/// "Rendering"). Its size is the view's size.
std::unique_ptr<QMainWindow> makeMainWindow(const std::optional<LoadedScene>& loaded, QSize size) {
    OffscreenRenderer renderer(size);
    std::optional<WorkspacePicture> picture;
    if (loaded) {
        picture.emplace(loaded->scene, renderer.renderer());
        picture->pose(loaded->q);
        picture->frame(size);
    }
    auto window = std::make_unique<QMainWindow>();
    window->setWindowTitle(loaded ? QString::fromStdString("Orienteer - " + loaded->scene.name)
                                  : QString("Orienteer - no scene (orienteer SCENE opens one)"));
    auto* view = new ImageView(window.get());
    view->setImage(renderer.render());
    window->setCentralWidget(view);
    window->resize(size);
    return window;
}

int runScreenshot(const OrienteerArgs& args, int argc, char** argv) {
    // Before QApplication: the offscreen platform needs no display (SPEC §3).
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    const LoadedScene loaded = loadFromArgs(args);
    mm::Classification classification{};
    try {
        classification = mm::InterferenceChecker(loaded.scene).classify(loaded.q);
    } catch (const mm::CheckerError& e) {
        throw Failure{1, e.what()};
    }
    const QSize size = args.size.value_or(kDefaultWindowSize);
    auto window = makeMainWindow(loaded, size);
    const QImage image = window->grab().toImage();
    if (image.size() != size)
        throw Failure{1, "the window came out " + std::to_string(image.width()) + "x" +
                             std::to_string(image.height()) + " instead of " +
                             std::to_string(size.width()) + "x" + std::to_string(size.height())};
    if (!image.save(QString::fromStdString(*args.screenshot), "PNG"))
        throw Failure{1, "cannot write '" + *args.screenshot + "'"};
    std::cout << "classification: " << mm::toString(classification) << "\n";
    return 0;
}

int runWindow(const OrienteerArgs& args, int argc, char** argv) {
    if (!displayAvailable()) throw Failure{1, noDisplayAdvice(args)};
    std::optional<LoadedScene> loaded;
    if (args.scene) loaded = loadFromArgs(args);
    QApplication app(argc, argv);
    auto window = makeMainWindow(loaded, args.size.value_or(kDefaultWindowSize));
    window->show();
    return app.exec();
}

} // namespace

std::string orienteerHelp() {
    return R"(orienteer - walk through a configuration-space map (Orienteer)

Usage:
  orienteer [SCENE [--map MAP]]
      Open the application window on SCENE (and MAP, or build one from the window).
  orienteer SCENE [--map MAP] --at CONFIG --screenshot OUT.png [--size WxH]
      Headless: render the main window off-screen at CONFIG, write OUT.png, print
      "classification: <word>" and exit. Needs no display.
  orienteer --help
      This text.

CONFIG is a comma-separated list of DOF=value, e.g. "slider.x=1.5,slider.y=0,slider.theta=0.3".
--size WxH sets the window (or screenshot) size in pixels; default 1280x800.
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
