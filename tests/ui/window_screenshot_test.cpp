// The headless screenshot (docs/cspace.md "orienteer") of the main window on resources scenes: the
// indicator's colour and word, and the nomad drawn where its pose puts it (and no longer where it
// was). Projection from WorkspacePicture::frame's documented framing, independently of VTK.
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/classification_indicator.hpp"
#include "orienteer/ui/window_screenshot.hpp"
#include "orienteer/ui/workspace_picture.hpp"

#include "ui/test_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

const std::string kScenes = std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/";

QPoint project(const mm::Scene& scene, QRect view, double x, double y) {
    const double aspect = double(view.width()) / view.height();
    const Eigen::Vector3d extent = scene.boxHi - scene.boxLo;
    const double s = 1.04 * std::max(extent.y() / 2, extent.x() / 2 / aspect);
    const double k = view.height() / (2 * s);
    const Eigen::Vector3d c = (scene.boxLo + scene.boxHi) / 2;
    return view.topLeft() + QPoint(int(std::floor(view.width() / 2.0 + k * (x - c.x()))),
                                   int(std::floor(view.height() / 2.0 - k * (y - c.y()))));
}

bool near(const QColor& a, const QColor& b, int tol = 6) {
    return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol &&
           std::abs(a.blue() - b.blue()) <= tol;
}

/// Share of the indicator's pixels that have its classification colour exactly (the rest is
/// the word and the rounded corners).
double indicatorFill(const WindowScreenshot& shot, const QColor& colour) {
    int hits = 0, total = 0;
    for (int y = shot.indicator.top(); y <= shot.indicator.bottom(); ++y)
        for (int x = shot.indicator.left(); x <= shot.indicator.right(); ++x) {
            ++total;
            hits += near(orienteer::test::rgbAt(shot.image, x, y), colour, 2);
        }
    return total ? double(hits) / total : 0;
}

TEST(WindowScreenshot, RectanglesSafeAndProhibited) {
    const mm::Scene scene = mm::loadScene(kScenes + "rectangles.json");
    const QSize size(1280, 800);
    const WindowScreenshot safe = screenshotMainWindow(
        kScenes + "rectangles.json", std::nullopt, "slider.x=-5,slider.y=4,slider.theta=0", size);
    const WindowScreenshot hit = screenshotMainWindow(
        kScenes + "rectangles.json", std::nullopt, "slider.x=3,slider.y=0,slider.theta=0.3", size);
    safe.image.save("/tmp/orienteer_rectangles_safe.png");
    hit.image.save("/tmp/orienteer_rectangles_prohibited.png");
    ASSERT_EQ(safe.image.size(), size);
    EXPECT_EQ(safe.classification, mm::Classification::Safe);
    EXPECT_EQ(hit.classification, mm::Classification::Prohibited);
    EXPECT_NE(safe.source.find("no map"), std::string::npos);

    EXPECT_GT(indicatorFill(safe, ClassificationIndicator::colour(mm::Classification::Safe)), 0.5);
    EXPECT_GT(indicatorFill(hit, ClassificationIndicator::colour(mm::Classification::Prohibited)),
              0.5);
    EXPECT_LT(indicatorFill(hit, ClassificationIndicator::colour(mm::Classification::Safe)), 0.01);

    ASSERT_GT(safe.workspace.width(), 400);
    const QColor nomad = WorkspacePicture::bodyColour(0);
    const QColor free = WorkspacePicture::workspaceColour();
    auto pixel = [&](const WindowScreenshot& s, double x, double y) {
        const QPoint p = project(scene, s.workspace, x, y);
        return orienteer::test::rgbAt(s.image, p.x(), p.y());
    };
    // Safe: the nomad at (-5, 4); the prohibited shot's pose (3, 0) shows the block.
    EXPECT_TRUE(near(pixel(safe, -5, 4), nomad));
    EXPECT_TRUE(near(pixel(safe, -5.8, 4.3), nomad));
    EXPECT_TRUE(near(pixel(safe, 3, 0), WorkspacePicture::obstacleColour()));
    // Prohibited: the nomad at (3, 0) turned by 0.3 rad, and gone from (-5, 4).
    EXPECT_TRUE(near(pixel(hit, 3, 0), nomad));
    const double c = std::cos(0.3), s = std::sin(0.3);
    EXPECT_TRUE(near(pixel(hit, 3 + 0.8 * c - 0.3 * s, 0.8 * s + 0.3 * c), nomad));
    EXPECT_TRUE(near(pixel(hit, -5, 4), free));
}

TEST(WindowScreenshot, EveryResourceSceneRendersAtItsInitialConfiguration) {
    std::map<std::string, std::string> failures;
    for (const std::string name : {"two_link_arm.json", "six_nomads_2d.json", "cuboids.json",
                                   "two_nomads_3d.json", "six_link_arm.json"}) {
        const mm::Scene scene = mm::loadScene(kScenes + name);
        const std::string at = mm::formatConfiguration(scene, mm::initialConfiguration(scene));
        const WindowScreenshot shot =
            screenshotMainWindow(kScenes + name, std::nullopt, at, QSize(900, 600));
        EXPECT_EQ(shot.image.size(), QSize(900, 600)) << name;
        EXPECT_GT(indicatorFill(shot, ClassificationIndicator::colour(shot.classification)), 0.5)
            << name;
        // Some pixel of the workspace view has the first body's colour (3-D scenes shade it,
        // so look for the hue family rather than the exact colour there).
        const QColor body = WorkspacePicture::bodyColour(0);
        bool seen = false;
        for (int y = shot.workspace.top(); y <= shot.workspace.bottom() && !seen; y += 2)
            for (int x = shot.workspace.left(); x <= shot.workspace.right() && !seen; x += 2) {
                const QColor p = orienteer::test::rgbAt(shot.image, x, y);
                seen = scene.dims == 2 ? near(p, body)
                                       : p.saturation() > 80 && std::abs(p.hue() - body.hue()) < 12;
            }
        EXPECT_TRUE(seen) << name;
        shot.image.save(QString::fromStdString("/tmp/orienteer_" + name + ".png"));
    }
}

TEST(WindowScreenshot, BadInputNamesWhatIsWrong) {
    try {
        screenshotMainWindow(kScenes + "rectangles.json", std::nullopt, "slider.z=1",
                             QSize(640, 480));
        FAIL() << "no error";
    } catch (const ScreenshotInputError& e) {
        EXPECT_NE(std::string(e.what()).find("slider.z"), std::string::npos) << e.what();
    }
    EXPECT_THROW(screenshotMainWindow(kScenes + "nope.json", std::nullopt, "x=0", QSize(640, 480)),
                 ScreenshotInputError);
    EXPECT_THROW(screenshotMainWindow(kScenes + "rectangles.json", kScenes + "rectangles.json",
                                      "slider.x=0,slider.y=0,slider.theta=0", QSize(640, 480)),
                 ScreenshotInputError);
}

} // namespace
