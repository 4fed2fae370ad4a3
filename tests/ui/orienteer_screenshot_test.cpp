// `orienteer ... --screenshot` (docs/cspace.md "orienteer") run as a user would, without a display:
// the PNG shows the main window with the scene at CONFIG, the classification line is the FCL ground
// truth, bad input exits 2.
#include "orienteer/ui/workspace_picture.hpp"
#include "util/run_process.hpp"
#include "util/spec_scene.hpp"

#include <QImage>
#include <QRectF>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

using orienteer::test::runProgram;
using orienteer::ui::WorkspacePicture;

namespace {

// The example scene of docs/scene-format.md.
const char* kRectangles = orienteer::test::kSpecRectangles;

// No display and no platform chosen: the program must pick offscreen itself.
const std::vector<std::string> kNoDisplay{"DISPLAY=", "WAYLAND_DISPLAY=", "QT_QPA_PLATFORM="};

struct TempDir {
    std::string path;
    TempDir() {
        char pattern[] = "/tmp/orienteer-shot-XXXXXX";
        path = mkdtemp(pattern);
    }
    ~TempDir() { std::system(("rm -rf '" + path + "'").c_str()); }
    std::string file(const std::string& name, const std::string& text = "") const {
        const std::string p = path + "/" + name;
        if (!text.empty()) std::ofstream(p) << text;
        return p;
    }
};

bool near(const QColor& a, const QColor& b) {
    return std::abs(a.red() - b.red()) <= 1 && std::abs(a.green() - b.green()) <= 1 &&
           std::abs(a.blue() - b.blue()) <= 1;
}

/// Where the [-10, 10]^2 workspace box is in a screenshot of the main window: the bounding
/// rectangle of the workspace colour (the view is one part of the window, beside the docks).
QRectF workspaceBox(const QImage& image) {
    int left = image.width(), right = -1, top = image.height(), bottom = -1;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (near(QColor(image.pixel(x, y)), WorkspacePicture::workspaceColour())) {
                left = std::min(left, x);
                right = std::max(right, x);
                top = std::min(top, y);
                bottom = std::max(bottom, y);
            }
    return QRectF(QPointF(left, top), QPointF(right + 1, bottom + 1));
}

/// Pixel colour of world (x, y) given the box's place in the image.
QColor worldPixel(const QImage& image, const QRectF& box, double x, double y) {
    const double k = box.width() / 20;
    return QColor(image.pixel(static_cast<int>(std::floor(box.center().x() + k * x)),
                              static_cast<int>(std::floor(box.center().y() - k * y))));
}

} // namespace

TEST(OrienteerScreenshot, WritesTheSceneAtTheConfigurationAndItsClassification) {
    TempDir dir;
    const std::string scene = dir.file("rectangles.json", kRectangles);
    const std::string png = dir.file("out.png");
    auto r = runProgram("orienteer",
                        {scene, "--at", "slider.x=-5,slider.y=3,slider.theta=0", "--screenshot",
                         png, "--size", "640x480"},
                        kNoDisplay);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "classification: safe\n");
    QImage image(QString::fromStdString(png));
    ASSERT_FALSE(image.isNull()) << "no PNG written";
    EXPECT_EQ(image.size(), QSize(640, 480));
    const QRectF box = workspaceBox(image);
    ASSERT_GT(box.width(), 100);
    EXPECT_NEAR(box.width(), box.height(), 2); // square workspace, square on screen
    const QColor slider = WorkspacePicture::bodyColour(0);
    EXPECT_TRUE(near(worldPixel(image, box, -5, 3), slider));
    EXPECT_TRUE(near(worldPixel(image, box, -5.9, 3.4), slider));
    EXPECT_TRUE(near(worldPixel(image, box, -5, 3.7), WorkspacePicture::workspaceColour()));
    EXPECT_TRUE(near(worldPixel(image, box, 3, 0), WorkspacePicture::obstacleColour()));
    EXPECT_TRUE(near(worldPixel(image, box, 4.3, 0), WorkspacePicture::workspaceColour()));
    EXPECT_TRUE(near(worldPixel(image, box, 10.3, 0), WorkspacePicture::backgroundColour()));
}

TEST(OrienteerScreenshot, ProhibitedAndContactConfigurations) {
    TempDir dir;
    const std::string scene = dir.file("rectangles.json", kRectangles);
    auto overlap = runProgram("orienteer",
                              {scene, "--at", "x=2.5,y=0,theta=0", "--screenshot",
                               dir.file("a.png"), "--size", "200x100"},
                              kNoDisplay);
    EXPECT_EQ(overlap.status, 0) << overlap.err;
    EXPECT_EQ(overlap.out, "classification: prohibited\n");
    // Slider's right edge x = 1 + 1 = 2 touches the block's left face.
    auto touch = runProgram(
        "orienteer",
        {scene, "--at", "x=1,y=0,theta=0", "--screenshot", dir.file("b.png"), "--size", "200x100"},
        kNoDisplay);
    EXPECT_EQ(touch.status, 0) << touch.err;
    EXPECT_EQ(touch.out, "classification: contact\n");
    EXPECT_EQ(QImage(QString::fromStdString(dir.file("b.png"))).size(), QSize(200, 100));
}

TEST(OrienteerScreenshot, NothingToClassifyWithIsUnknownNeverSafe) {
    // A ball minus balls has no convex pieces: no interference test, and no map given. The
    // disc overlaps the obstacle here, so "safe" would be a lie.
    const std::string scene =
        std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/bitten_sphere_2d.json";
    TempDir dir;
    auto r = runProgram(
        "orienteer",
        {scene, "--at", "x=2.2,y=0.3", "--screenshot", dir.file("u.png"), "--size", "640x480"},
        kNoDisplay);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "classification: unknown\n");
}

TEST(OrienteerScreenshot, BadInputExitsTwoWithTheReason) {
    TempDir dir;
    const std::string scene = dir.file("rectangles.json", kRectangles);
    const std::string png = dir.file("out.png");
    struct Case {
        std::vector<std::string> args;
        const char* message;
    };
    const std::vector<Case> cases{
        {{scene, "--at", "x=0,y=0,theta=0", "--screenshot", png, "--size", "12"}, "--size"},
        {{scene, "--at", "x=0,y=0,theta=0", "--screenshot", png, "--size", "0x10"}, "'0x10'"},
        {{scene, "--at", "x=50,y=0,theta=0", "--screenshot", png}, "slider.x"},
        {{scene, "--at", "bogus=1", "--screenshot", png}, "bogus"},
        {{dir.file("missing.json"), "--at", "x=0", "--screenshot", png}, "missing.json"},
        {{dir.file("broken.json", "{ \"name\": "), "--at", "x=0", "--screenshot", png},
         "broken.json"},
        {{scene, "--screenshot", png}, "--at"},
        {{scene, "--at", "x=0,y=0,theta=0", "--screenshot", png, "--colour", "red"},
         "unknown option '--colour'"},
    };
    for (const Case& c : cases) {
        auto r = runProgram("orienteer", c.args, kNoDisplay);
        EXPECT_EQ(r.status, 2) << c.message << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_TRUE(QImage(QString::fromStdString(png)).isNull()) << "wrote a PNG anyway";
    }
}

TEST(OrienteerScreenshot, ABadMapFileExitsTwoNamingTheFile) {
    TempDir dir;
    const std::string scene = dir.file("rectangles.json", kRectangles);
    const std::string map = dir.file("m.map", "x");
    auto r = runProgram(
        "orienteer",
        {scene, "--map", map, "--at", "x=0,y=0,theta=0", "--screenshot", dir.file("out.png")},
        kNoDisplay);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--map"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(map), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not an Orienteer map file"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_TRUE(QImage(QString::fromStdString(dir.file("out.png"))).isNull());
}

TEST(OrienteerWindow, WithoutADisplaySaysHowToTakeAScreenshot) {
    TempDir dir;
    const std::string scene = dir.file("rectangles.json", kRectangles);
    auto r = runProgram("orienteer", {scene}, kNoDisplay);
    EXPECT_EQ(r.status, 1) << "Qt must not abort (status -1)";
    EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--screenshot OUT.png"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(scene), std::string::npos) << r.err;
    auto bare = runProgram("orienteer", {}, kNoDisplay);
    EXPECT_EQ(bare.status, 1);
    EXPECT_NE(bare.err.find("--screenshot"), std::string::npos) << bare.err;
}
