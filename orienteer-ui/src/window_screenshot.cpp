#include "orienteer/ui/window_screenshot.hpp"

#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/classification_indicator.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/workspace_view.hpp"

#include <QApplication>
#include <QPixmap>
#include <QString>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

void moveWindowTo(MainWindow& window, const std::string& config) {
    mm::Configuration q;
    try {
        q = mm::parseConfiguration(window.model()->scene(), config);
    } catch (const mm::ConfigError& e) {
        throw ScreenshotInputError(std::string("--at: ") + e.what());
    }
    window.model()->requestMove(q);
}

WindowScreenshot screenshotMainWindow(const std::string& scenePath,
                                      const std::optional<std::string>& mapPath,
                                      const std::string& config, QSize size,
                                      const std::function<void(MainWindow&)>& prepare) {
    MainWindow window(false);
    try {
        window.openScene(QString::fromStdString(scenePath));
    } catch (const mm::SceneError& e) {
        throw ScreenshotInputError(e.what());
    }
    if (mapPath) {
        try {
            window.openMap(QString::fromStdString(*mapPath));
        } catch (const mm::MapFileError& e) {
            throw ScreenshotInputError(std::string("--map: ") + e.what());
        } catch (const std::invalid_argument& e) {
            throw ScreenshotInputError("--map " + *mapPath + ": " + e.what());
        }
    }
    moveWindowTo(window, config);
    window.resize(size);
    window.show();
    QApplication::processEvents();
    if (prepare) {
        // On the shown window, so that what it shows (docks, selectors) is laid out as a user
        // would see it.
        prepare(window);
        QApplication::processEvents();
    }
    WindowScreenshot shot;
    shot.classification = window.model()->classification();
    shot.classified = window.model()->classified();
    shot.source = window.model()->classificationSource();
    if (window.size() == size) {
        shot.image = window.grab().toImage();
        auto rectOf = [&](const QWidget* w) {
            return QRect(w->mapTo(&window, QPoint(0, 0)), w->size());
        };
        shot.workspace = rectOf(window.workspaceView());
        shot.indicator = rectOf(window.indicator());
    } else {
        // Smaller than the window's controls allow: the workspace view alone, at that size.
        WorkspaceView view(window.model()->scene());
        view.setMinimumSize(1, 1);
        view.resize(size);
        const auto& report = window.model()->report();
        view.showConfiguration(window.model()->configuration(), report ? &*report : nullptr);
        shot.image = view.image().convertToFormat(QImage::Format_RGB32);
        shot.workspace = QRect(QPoint(0, 0), size);
    }
    if (shot.image.size() != size)
        throw std::runtime_error("the screenshot came out " + std::to_string(shot.image.width()) +
                                 "x" + std::to_string(shot.image.height()) + " instead of " +
                                 std::to_string(size.width()) + "x" +
                                 std::to_string(size.height()));
    return shot;
}

} // namespace orienteer::ui
