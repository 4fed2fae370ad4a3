// OffscreenRenderer (docs/architecture.md "Rendering"): a known scene renders to the pixels its
// geometry predicts, headless, with several renderers alive at once.
#include "orienteer/ui/offscreen_renderer.hpp"
#include "test_scenes.hpp"

#include <GL/osmesa.h>

#include <gtest/gtest.h>

#include <map>
#include <memory>

using orienteer::test::addFlatSquare;
using orienteer::test::expectedPixels;
using orienteer::test::FlatSquare;
using orienteer::test::lookHeadOn;
using orienteer::test::PixelRect;
using orienteer::test::rgbAt;
using orienteer::test::setBackground;
using orienteer::ui::OffscreenRenderer;

namespace {

const QColor kRed(255, 0, 0), kBlue(0, 0, 255), kGreen(0, 255, 0), kWhite(255, 255, 255);

// The unit square in the upper right of the view centre: an image flipped top to bottom or
// left to right puts it elsewhere.
const FlatSquare kRedSquare{0, 0, 1, 1, kRed};

/// Every pixel is `inside` within `rect` and `outside` elsewhere; returns how many differ.
int countMismatches(const QImage& image, const PixelRect& rect, const QColor& inside,
                    const QColor& outside) {
    int wrong = 0;
    for (int row = 0; row < image.height(); ++row)
        for (int col = 0; col < image.width(); ++col)
            if (rgbAt(image, col, row) != (rect.contains(col, row) ? inside : outside)) ++wrong;
    return wrong;
}

std::map<QRgb, int> histogram(const QImage& image) {
    std::map<QRgb, int> counts;
    for (int row = 0; row < image.height(); ++row)
        for (int col = 0; col < image.width(); ++col)
            ++counts[image.pixel(col, row) | 0xff000000u];
    return counts;
}

void buildRedOnBlue(OffscreenRenderer& r) {
    setBackground(r.renderer(), kBlue);
    addFlatSquare(r.renderer(), kRedSquare);
    lookHeadOn(r.renderer(), 0, 0, 2);
}

// A second, different scene: a wide green rectangle left of centre on white.
const FlatSquare kGreenBar{-3, -1, -1, 0.6, kGreen};
void buildGreenOnWhite(OffscreenRenderer& r) {
    setBackground(r.renderer(), kWhite);
    addFlatSquare(r.renderer(), kGreenBar);
    lookHeadOn(r.renderer(), 0, 0, 4);
}

} // namespace

TEST(OffscreenRenderer, RedSquareLandsWhereTheGeometrySays) {
    OffscreenRenderer r(QSize(200, 100));
    buildRedOnBlue(r);
    const QImage image = r.render();

    ASSERT_EQ(image.size(), QSize(200, 100));
    EXPECT_EQ(image.format(), QImage::Format_RGBX8888);
    // 25 pixels a unit (100 rows for 4 units): the square covers columns 100..124, rows 25..49.
    const PixelRect rect = expectedPixels(kRedSquare, image.size(), 0, 0, 2);
    ASSERT_EQ(rect.left, 100);
    ASSERT_EQ(rect.top, 25);
    ASSERT_EQ(rect.right, 125);
    ASSERT_EQ(rect.bottom, 50);

    EXPECT_EQ(rgbAt(image, 112, 37), kRed);
    EXPECT_EQ(rgbAt(image, 5, 5), kBlue);
    EXPECT_EQ(rgbAt(image, 112, 62), kBlue) << "image is upside down";
    EXPECT_EQ(rgbAt(image, 87, 37), kBlue) << "image is mirrored";
    // The square's corners, one pixel either side of each edge.
    EXPECT_EQ(rgbAt(image, 100, 49), kRed);
    EXPECT_EQ(rgbAt(image, 99, 49), kBlue);
    EXPECT_EQ(rgbAt(image, 100, 50), kBlue);
    EXPECT_EQ(rgbAt(image, 124, 25), kRed);
    EXPECT_EQ(rgbAt(image, 125, 25), kBlue);
    EXPECT_EQ(rgbAt(image, 124, 24), kBlue);
    EXPECT_EQ(countMismatches(image, rect, kRed, kBlue), 0);
}

TEST(OffscreenRenderer, ImageIsNeitherBlankNorBlackAndHasOnlySceneColours) {
    OffscreenRenderer r(QSize(64, 48));
    buildRedOnBlue(r);
    const auto counts = histogram(r.render());
    ASSERT_EQ(counts.size(), 2u) << "expected exactly red and blue (MSAA off, unlit)";
    EXPECT_EQ(counts.count(0xff000000u), 0u) << "black pixels: the GL calls went nowhere";
    // 12 pixels a unit: the unit square is 12 x 12 pixels.
    EXPECT_EQ(counts.at(kRed.rgb()), 144);
    EXPECT_EQ(counts.at(kBlue.rgb()), 64 * 48 - 144);
}

TEST(OffscreenRenderer, RequestedSizeIsTheImageSize) {
    for (QSize size : {QSize(1, 1), QSize(37, 211), QSize(1280, 800)}) {
        OffscreenRenderer r(size);
        setBackground(r.renderer(), kBlue);
        const QImage image = r.render();
        EXPECT_EQ(image.size(), size);
        EXPECT_EQ(rgbAt(image, size.width() - 1, size.height() - 1), kBlue);
    }
}

TEST(OffscreenRenderer, RenderRepeatsIdentically) {
    OffscreenRenderer r(QSize(120, 90));
    buildRedOnBlue(r);
    const QImage first = r.render();
    EXPECT_EQ(r.render(), first);
}

TEST(OffscreenRenderer, TwoRenderersAliveAtOnceInterleaved) {
    OffscreenRenderer a(QSize(200, 100));
    buildRedOnBlue(a);
    auto b = std::make_unique<OffscreenRenderer>(QSize(160, 120));
    buildGreenOnWhite(*b);
    const PixelRect redRect = expectedPixels(kRedSquare, QSize(200, 100), 0, 0, 2);
    // 15 pixels a unit: the bar covers columns 35..64, rows 51..74.
    const PixelRect greenRect = expectedPixels(kGreenBar, QSize(160, 120), 0, 0, 4);
    ASSERT_EQ(greenRect.left, 35);
    ASSERT_EQ(greenRect.top, 51);

    for (int round = 0; round < 3; ++round) {
        const QImage fromA = a.render();
        const QImage fromB = b->render();
        ASSERT_EQ(fromA.size(), QSize(200, 100));
        ASSERT_EQ(fromB.size(), QSize(160, 120));
        EXPECT_EQ(countMismatches(fromA, redRect, kRed, kBlue), 0) << "round " << round;
        EXPECT_EQ(countMismatches(fromB, greenRect, kGreen, kWhite), 0) << "round " << round;
    }
    // Changing one scene leaves the other alone.
    setBackground(b->renderer(), kBlue);
    EXPECT_EQ(countMismatches(b->render(), greenRect, kGreen, kBlue), 0);
    EXPECT_EQ(countMismatches(a.render(), redRect, kRed, kBlue), 0);
    // Destroying one leaves the other working.
    b.reset();
    EXPECT_EQ(countMismatches(a.render(), redRect, kRed, kBlue), 0);
}

TEST(OffscreenRenderer, LeavesNoContextCurrentAfterRendering) {
    ASSERT_EQ(OSMesaGetCurrentContext(), nullptr);
    {
        OffscreenRenderer r(QSize(32, 32));
        buildRedOnBlue(r);
        r.render();
        EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
    }
    EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
}

TEST(OffscreenRenderer, RestoresAForeignCurrentContext) {
    // Someone else's context and buffer, current before we render, is current again after.
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, 0};
    OSMesaContext foreign = OSMesaCreateContextAttribs(attributes, nullptr);
    ASSERT_NE(foreign, nullptr);
    std::vector<unsigned char> buffer(8 * 8 * 4);
    ASSERT_TRUE(OSMesaMakeCurrent(foreign, buffer.data(), GL_UNSIGNED_BYTE, 8, 8));
    {
        OffscreenRenderer r(QSize(32, 32));
        buildRedOnBlue(r);
        EXPECT_EQ(countMismatches(r.render(), expectedPixels(kRedSquare, QSize(32, 32), 0, 0, 2),
                                  kRed, kBlue),
                  0);
        EXPECT_EQ(OSMesaGetCurrentContext(), foreign);
    }
    EXPECT_EQ(OSMesaGetCurrentContext(), foreign);
    GLint width = 0, height = 0, format = 0;
    void* current = nullptr;
    ASSERT_TRUE(OSMesaGetColorBuffer(foreign, &width, &height, &format, &current));
    EXPECT_EQ(current, buffer.data());
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(foreign);
}

TEST(OffscreenRenderer, ResizeChangesTheImageAndKeepsTheGeometry) {
    OffscreenRenderer r(QSize(200, 100));
    buildRedOnBlue(r);
    EXPECT_EQ(countMismatches(r.render(), expectedPixels(kRedSquare, QSize(200, 100), 0, 0, 2),
                              kRed, kBlue),
              0);
    for (QSize size : {QSize(320, 240), QSize(40, 20), QSize(640, 480)}) {
        r.resize(size);
        EXPECT_EQ(r.size(), size);
        const QImage image = r.render();
        ASSERT_EQ(image.size(), size);
        const PixelRect rect = expectedPixels(kRedSquare, size, 0, 0, 2);
        EXPECT_EQ(countMismatches(image, rect, kRed, kBlue), 0)
            << size.width() << "x" << size.height();
    }
}

TEST(OffscreenRenderer, RefusesNonPositiveSizes) {
    EXPECT_THROW(OffscreenRenderer(QSize(0, 10)), std::invalid_argument);
    EXPECT_THROW(OffscreenRenderer(QSize(10, -1)), std::invalid_argument);
    OffscreenRenderer r(QSize(10, 10));
    EXPECT_THROW(r.resize(QSize(0, 0)), std::invalid_argument);
    EXPECT_EQ(r.size(), QSize(10, 10));
}
