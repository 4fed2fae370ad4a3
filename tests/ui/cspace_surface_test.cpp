// The 3-DOF contoured slice (thesis Figure 6.7): the sampled field has the map's sign, and the
// picture of the rectangles C-obstacle over x, y, theta shows the obstacle surface where the
// FCL checker says the obstacle is — seen along theta, a pixel is the surface's colour exactly
// where some orientation collides — with a marker at the current configuration.
#include "orienteer/ui/cspace_surface.hpp"

#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"

#include <QApplication>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

mm::Scene rectangles() {
    return mm::loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/rectangles.json");
}

std::shared_ptr<const mm::PreciseMap> rectanglesMap() {
    static const auto map =
        std::make_shared<const mm::PreciseMap>(mm::PreciseMap::build(rectangles()));
    return map;
}

/// The surface's lit colour: red well above green and blue (the background is pale grey-green).
bool surfaceLike(const QColor& c) {
    return c.red() > c.green() + 60 && c.red() > c.blue() + 60;
}

} // namespace

TEST(CSpaceSurface, TheSampledPotentialHasTheMapsSign) {
    const mm::Scene s = rectangles();
    const auto map = rectanglesMap();
    const std::vector<double> base{-5, 0, 0};
    const std::size_t n = 9;
    const SampledField f = sampleField(*map, s.dofs, base, {0, 1, 2}, n);
    ASSERT_EQ(f.values.size(), n * n * n);
    std::size_t inside = 0;
    for (std::size_t c = 0; c < n; ++c)
        for (std::size_t b = 0; b < n; ++b)
            for (std::size_t a = 0; a < n; ++a) {
                std::vector<double> q{-9 + 18.0 * a / (n - 1), -9 + 18.0 * b / (n - 1),
                                      s.dofs[2].lo + (s.dofs[2].hi - s.dofs[2].lo) * c / (n - 1)};
                const double v = f.at(a, b, c);
                const mm::Classification expected = std::abs(v) <= map->tolerance()
                                                        ? mm::Classification::Contact
                                                    : v < 0 ? mm::Classification::Prohibited
                                                            : mm::Classification::Safe;
                EXPECT_EQ(map->classify(q), expected) << a << "," << b << "," << c;
                inside += v < 0;
            }
    EXPECT_GT(inside, 0u);
    // Finer, through another plane and other axes: next to every sign change (where the contour
    // interpolates) the value is the map's potential itself.
    const std::size_t m = 24;
    const std::vector<double> other{1.5, -0.5, 0.8};
    const SampledField h = sampleField(*map, s.dofs, other, {2, 0, 1}, m);
    auto value = [&](std::size_t k, std::size_t i) {
        const mm::Dof& d = s.dofs[k];
        return i + 1 == m ? d.hi : d.lo + static_cast<double>(i) * (d.hi - d.lo) / (m - 1);
    };
    std::size_t border = 0;
    for (std::size_t c = 0; c < m; ++c)
        for (std::size_t b = 0; b < m; ++b)
            for (std::size_t a = 0; a + 1 < m; ++a) {
                const bool change = (h.at(a, b, c) >= 0) != (h.at(a + 1, b, c) >= 0);
                if (!change) continue;
                for (std::size_t e : {a, a + 1}) {
                    // Field axes (theta, x, y): configuration (x, y, theta) = (b, c, e).
                    const std::vector<double> q{value(0, b), value(1, c), value(2, e)};
                    EXPECT_EQ(h.at(e, b, c), map->potential(q));
                    ++border;
                }
            }
    EXPECT_GT(border, 20u);
    // Any other map: the classification coded.
    const mm::InterferenceChecker checker(s);
    const SampledField g = sampleField(
        [&](std::span<const double> configs, std::span<mm::Classification> out) {
            mm::Configuration q = mm::initialConfiguration(s);
            for (std::size_t i = 0; i < out.size(); ++i) {
                std::copy_n(configs.begin() + 3 * i, 3, q.values.begin());
                out[i] = checker.classify(q);
            }
        },
        s.dofs, base, {0, 1, 2}, 5);
    EXPECT_EQ(g.at(2, 2, 2), 1.0);  // (0, 0, 0): the slider in free space
    EXPECT_EQ(g.at(3, 2, 2), -1.0); // (4.5, 0, 0): it overlaps the block [2, 4] x [-1, 1]
    EXPECT_THROW(sampleField(*map, s.dofs, base, {0, 1, 1}, 5), std::invalid_argument);
}

TEST(CSpaceSurface, SeenAlongThetaTheObstacleCoversWhereSomeOrientationCollides) {
    const mm::Scene s = rectangles();
    const auto map = rectanglesMap();
    CSpaceSurface surface(QSize(400, 400));
    surface.setField(sampleField(*map, s.dofs, std::vector<double>{-5, 0, 0}, {0, 1, 2}, 56),
                     s.dofs);
    surface.setMarker(std::vector<double>{-5, 0, 0});
    EXPECT_GT(surface.triangles(), 500u);
    surface.viewAlong(2);
    const QImage image = surface.render(QSize(400, 400));
    // Parallel view down theta: unit (a, b) at column 200 + k (a - 0.5), row 200 - k (b - 0.5),
    // k = 400 / 1.1 pixels per unit; a = (x + 9) / 18, b = (y + 9) / 18.
    auto pixel = [&](double x, double y) {
        const double k = 400 / 1.1;
        return QColor(image.pixel(static_cast<int>(200 + k * ((x + 9) / 18 - 0.5)),
                                  static_cast<int>(200 - k * ((y + 9) / 18 - 0.5))));
    };
    // The slider (2 x 1) overlaps the block [2, 4] x [-1, 1] for some theta iff its centre is
    // within its largest half-extent (0.5 .. 1.118) of the block; checked independently by FCL.
    const mm::InterferenceChecker checker(s);
    auto collidesSomehow = [&](double x, double y) {
        for (int t = 0; t < 64; ++t) {
            mm::Configuration q = mm::initialConfiguration(s);
            q.values = {x, y, -3.1 + 6.2 * t / 63};
            if (checker.classify(q) == mm::Classification::Prohibited) return true;
        }
        return false;
    };
    for (const auto& [x, y] : {std::pair{3.0, 0.6}, {3.0, 1.6}, {1.4, -0.6}, {4.7, 0.5}}) {
        ASSERT_TRUE(collidesSomehow(x, y));
        EXPECT_TRUE(surfaceLike(pixel(x, y))) << x << ", " << y;
    }
    for (const auto& [x, y] : {std::pair{3.0, 2.7}, {0.3, 0.6}, {6.0, -0.6}, {-6, 5}}) {
        ASSERT_FALSE(collidesSomehow(x, y));
        EXPECT_EQ(pixel(x, y), CSpaceSurface::backgroundColour()) << x << ", " << y;
    }
}

TEST(CSpaceSurface, TheObliqueViewShowsTheSurfaceAndTheMarkerMoves) {
    const mm::Scene s = rectangles();
    const auto map = rectanglesMap();
    CSpaceSurface surface(QSize(360, 300));
    surface.setField(sampleField(*map, s.dofs, std::vector<double>{-5, 0, 0}, {0, 1, 2}, 40),
                     s.dofs);
    surface.setMarker(std::vector<double>{-5, 0, 0});
    const QImage a = surface.render(QSize(360, 300));
    int coloured = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            coloured += surfaceLike(QColor(a.pixel(x, y)));
    EXPECT_GT(coloured, 500);
    // The marker (a dark ball) is where the configuration projects, and follows it.
    const QPointF m =
        surface.project({surface.unitOf(0, -5), surface.unitOf(1, 0), surface.unitOf(2, 0)});
    EXPECT_LT(QColor(a.pixel(m.toPoint())).lightness(), 60);
    surface.setMarker(std::vector<double>{7, 7, 2});
    const QImage b = surface.render(QSize(360, 300));
    EXPECT_GT(QColor(b.pixel(m.toPoint())).lightness(), 60);
}

TEST(CSpaceSurface, TheSliceViewShowsThreeDofsOnRequest) {
    ConfigurationModel model(rectangles());
    model.setMap(rectanglesMap());
    CSpaceSliceView view(&model);
    view.resize(300, 300);
    view.show();
    QApplication::processEvents();
    EXPECT_THROW(view.setSurfaceDof(1), std::invalid_argument);
    view.setSurfaceDof(2);
    ASSERT_NE(view.surface(), nullptr);
    view.surface()->viewAlong(2);
    view.redrawSurface();
    int coloured = 0;
    const QImage& image = view.image();
    ASSERT_EQ(image.size(), QSize(300, 300));
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            coloured += surfaceLike(QColor(image.pixel(x, y)));
    EXPECT_GT(coloured, 300);
    // Back to the flat slice.
    view.setSurfaceDof(std::nullopt);
    EXPECT_EQ(view.surface(), nullptr);
    EXPECT_EQ(view.image().pixel(view.pixelOf(3, 0.6) + QPoint(4, -4)),
              CSpaceSliceView::colour(mm::Classification::Prohibited).rgb());
}
