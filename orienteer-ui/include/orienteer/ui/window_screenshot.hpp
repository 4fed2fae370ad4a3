#pragma once
// The headless screenshot of docs/cspace.md "orienteer": the main window with SCENE (and MAP) at
// CONFIG, rendered off-screen at the requested size. Needs a QApplication (on the offscreen
// platform there is no display to reach).
#include "orienteer/mapmakers/classification.hpp"

#include <QImage>
#include <QRect>
#include <QSize>

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

namespace orienteer::ui {

class MainWindow;

/// Bad input for a screenshot (exit status 2): scene file, map file or configuration.
class ScreenshotInputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct WindowScreenshot {
    QImage image;
    mapmakers::Classification classification = mapmakers::Classification::Safe;
    bool classified = true; ///< false: nothing could classify (printed as "unknown")
    std::string source;     ///< what classified it ("map analytic", "direct interference test ...")
    QRect workspace;        ///< where the workspace view is in the image
    QRect indicator;        ///< where the classification indicator is (empty: not shown)
};

/// Opens the scene (and map) in a MainWindow that reads no settings, moves to `config` (act
/// solid off: the configuration asked for is the one shown), lays the window out at `size`
/// and grabs it. A size smaller than the window's controls allow gives the workspace view alone
/// at that size (indicator then empty). Throws ScreenshotInputError for a bad scene, map or
/// configuration (the message names the file or token); RenderError / PieceError /
/// std::runtime_error otherwise.
/// Moves the window's bodies to `config` (`--at`, docs/cspace.md "orienteer"), as a step the
/// window judges like any other. Throws ScreenshotInputError ("--at: ...") for a bad one.
void moveWindowTo(MainWindow& window, const std::string& config);

/// `prepare` (when given) runs on the shown window after the move to `config`, before the grab
/// (e.g. startDrive for `--drive`); its ScreenshotInputError passes through.
WindowScreenshot screenshotMainWindow(const std::string& scenePath,
                                      const std::optional<std::string>& mapPath,
                                      const std::string& config, QSize size,
                                      const std::function<void(MainWindow&)>& prepare = {});

} // namespace orienteer::ui
