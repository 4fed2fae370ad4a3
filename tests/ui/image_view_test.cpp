// ImageView shows a rendered QImage 1:1: what the widget paints is the image, pixel for pixel.
#include "orienteer/ui/image_view.hpp"
#include "orienteer/ui/offscreen_renderer.hpp"
#include "test_scenes.hpp"

#include <QPixmap>

#include <gtest/gtest.h>

using orienteer::test::addFlatSquare;
using orienteer::test::FlatSquare;
using orienteer::test::lookHeadOn;
using orienteer::test::setBackground;
using orienteer::ui::ImageView;
using orienteer::ui::OffscreenRenderer;

namespace {

QImage renderTwoSquares(QSize size) {
    OffscreenRenderer r(size);
    setBackground(r.renderer(), QColor(0, 0, 255));
    addFlatSquare(r.renderer(), FlatSquare{0, 0, 1, 1, QColor(255, 0, 0)});
    addFlatSquare(r.renderer(), FlatSquare{-2, -1.5, -0.5, -0.25, QColor(250, 200, 10)});
    lookHeadOn(r.renderer(), 0, 0, 2);
    return r.render();
}

} // namespace

TEST(ImageView, GrabEqualsTheRenderedImagePixelForPixel) {
    const QImage image = renderTwoSquares(QSize(240, 160));
    ImageView view;
    view.setImage(image);
    EXPECT_EQ(view.sizeHint(), image.size());
    view.resize(view.sizeHint());
    view.show();
    const QImage grabbed = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
    const QImage expected = image.convertToFormat(QImage::Format_RGB32);
    ASSERT_EQ(grabbed.size(), expected.size());
    int differing = 0;
    for (int row = 0; row < expected.height(); ++row)
        for (int col = 0; col < expected.width(); ++col)
            if (grabbed.pixel(col, row) != expected.pixel(col, row)) ++differing;
    EXPECT_EQ(differing, 0);
    // Not trivially equal: the picture has three colours in it.
    EXPECT_NE(expected.pixel(5, 5), expected.pixel(130, 60));
}

TEST(ImageView, SizeHintFollowsTheImage) {
    ImageView view;
    EXPECT_EQ(view.sizeHint(), QSize(0, 0));
    view.setImage(QImage(30, 20, QImage::Format_RGBX8888));
    EXPECT_EQ(view.sizeHint(), QSize(30, 20));
    view.setImage(renderTwoSquares(QSize(64, 48)));
    EXPECT_EQ(view.sizeHint(), QSize(64, 48));
    EXPECT_EQ(view.image().size(), QSize(64, 48));
}
