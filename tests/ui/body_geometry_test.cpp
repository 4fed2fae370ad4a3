// Shapes with no convex-piece form (curved differences: the bitten spheres of thesis §5.12) are
// drawn from their sampled kernel sets: the bite shows where the bite is, the ball where the ball
// is, in the workspace picture and in the headless screenshot of the main window.
#include "orienteer/ui/body_geometry.hpp"

#include "orienteer/mapmakers/scene/body_sets.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/collision_highlight.hpp"
#include "orienteer/ui/offscreen_renderer.hpp"
#include "orienteer/ui/window_screenshot.hpp"
#include "orienteer/ui/workspace_picture.hpp"

#include <QColor>

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

std::string scenePath(const std::string& name) {
    return std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + name;
}

bool near(const QColor& a, const QColor& b, int tol = 1) {
    return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol &&
           std::abs(a.blue() - b.blue()) <= tol;
}

/// Pixel of world (x, y) when WorkspacePicture::frame fits a square box of half-side `half`
/// centred at 0 into a square image (4 % margin), and the same inside a sub-rectangle.
struct Projection {
    QRect area;
    double half;
    double k() const { return area.height() / (2 * 1.04 * half); }
    QPoint at(double x, double y) const {
        return QPoint(static_cast<int>(std::floor(area.left() + area.width() / 2.0 + k() * x)),
                      static_cast<int>(std::floor(area.top() + area.height() / 2.0 - k() * y)));
    }
};

// The 2-D polygon area of a triangle mesh at z = 0.
double area2d(vtkPolyData* mesh) {
    double total = 0;
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    mesh->GetPolys()->InitTraversal();
    while (mesh->GetPolys()->GetNextCell(n, ids)) {
        double p[3][3];
        for (int k = 0; k < 3; ++k)
            mesh->GetPoint(ids[k], p[k]);
        total += 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                        (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]));
    }
    return total;
}

} // namespace

TEST(BodyGeometry, APolytopeKeepsItsExactPiecesAndABittenBallIsSampled) {
    const mm::Scene scene = mm::loadScene(scenePath("bitten_sphere_2d.json"));
    const BodyGeometry bitten = obstacleGeometry(scene, 0);
    EXPECT_TRUE(bitten.sampled);
    EXPECT_TRUE(bitten.pieces.empty());
    ASSERT_TRUE(bitten.surface && bitten.outline);
    EXPECT_GT(bitten.surface->GetNumberOfPolys(), 100);
    EXPECT_GT(bitten.outline->GetNumberOfLines(), 100);
    // The nomad is a plain ball: one exact curved piece.
    const BodyGeometry ball = movingGeometry(scene, scene.movingBodies().front());
    EXPECT_FALSE(ball.sampled);
    ASSERT_EQ(ball.pieces.size(), 1u);
    EXPECT_TRUE(ball.pieces.front().isBall);
}

TEST(BodyGeometry, TheSampledFillOfADiscHasTheDiscsArea) {
    mm::Shape disc;
    disc.kind = mm::Shape::Kind::Ball;
    disc.center = Eigen::Vector3d(0.5, -0.25, 0);
    disc.radius = 3;
    const auto set = mm::shapeSet(disc, 2, mm::FrameDims::world());
    const BodyGeometry g = contourSet(set, 2, disc.bounds(2), SamplingResolution{}.cells2d);
    const double exact = std::numbers::pi * 9;
    EXPECT_NEAR(area2d(g.surface), exact, 2e-3 * exact);
    // Every boundary point is on the circle, to a small fraction of a grid cell (6 / 320).
    double worst = 0;
    for (vtkIdType i = 0; i < g.outline->GetNumberOfPoints(); ++i) {
        double p[3];
        g.outline->GetPoint(i, p);
        worst = std::max(worst, std::abs(std::hypot(p[0] - 0.5, p[1] + 0.25) - 3));
    }
    EXPECT_LT(worst, 0.1 * 6 / 320);
}

TEST(BodyGeometry, TheBittenDiscIsDrawnWithItsBites) {
    const mm::Scene scene = mm::loadScene(scenePath("bitten_sphere_2d.json"));
    const int side = 500;
    OffscreenRenderer r(QSize(side, side));
    WorkspacePicture picture(scene, r.renderer());
    picture.frame(QSize(side, side));
    const QImage image = r.render();
    const Projection p{QRect(0, 0, side, side), 10};
    auto colourAt = [&](double x, double y) { return QColor(image.pixel(p.at(x, y))); };
    const QColor obstacle = WorkspacePicture::obstacleColour();
    const QColor free = WorkspacePicture::workspaceColour();
    // The ball of radius 3 about the origin.
    EXPECT_TRUE(near(colourAt(0, 0), obstacle));
    EXPECT_TRUE(near(colourAt(-1.5, 1.0), obstacle));
    EXPECT_TRUE(near(colourAt(2.7, -0.6), obstacle));
    // The bites (radius 0.6) are holes in it: their centres, all inside the radius-3 circle.
    for (const auto& [x, y] :
         {std::pair{2.4, 1.2}, {-1.8, 2.2}, {0.3, -2.9}, {-2.5, -1.2}, {1.5, 2.5}})
        EXPECT_TRUE(near(colourAt(x, y), free)) << "bite at " << x << ", " << y;
    // Just beside a bite, towards the centre of the ball: solid again.
    EXPECT_TRUE(near(colourAt(2.4 - 0.95, 1.2 - 0.45), obstacle));
    // Outside the ball.
    EXPECT_TRUE(near(colourAt(3.4, 0), free));
    // The disc nomad at its initial (-8, 8).
    EXPECT_TRUE(near(colourAt(-8, 8), WorkspacePicture::bodyColour(0)));
}

TEST(BodyGeometry, TheBittenSphereIsASurfaceWithBitesIn3d) {
    const mm::Scene scene = mm::loadScene(scenePath("bitten_sphere_3d.json"));
    const BodyGeometry g = obstacleGeometry(scene, 0);
    ASSERT_TRUE(g.sampled);
    // Vertices lie on the big sphere or on a bite's sphere (radius 0.7 about its centre).
    const Eigen::Vector3d bite(2.4, 1.2, 0.5);
    std::size_t onBite = 0;
    double worst = 0;
    for (vtkIdType i = 0; i < g.surface->GetNumberOfPoints(); ++i) {
        double q[3];
        g.surface->GetPoint(i, q);
        const Eigen::Vector3d v(q[0], q[1], q[2]);
        const double big = std::abs(v.norm() - 3), small = std::abs((v - bite).norm() - 0.7);
        if (small < 0.02 && v.norm() < 2.95) ++onBite;
        double nearest = std::min(big, small);
        for (const Eigen::Vector3d& c : {Eigen::Vector3d(-1.8, 2.2, 0.5),
                                         {0.3, -2.9, 0.5},
                                         {-2.5, -1.2, 0.5},
                                         {1.5, 2.5, 0.5}})
            nearest = std::min(nearest, std::abs((v - c).norm() - 0.7));
        worst = std::max(worst, nearest);
    }
    EXPECT_GT(onBite, 50u) << "the inside of the bite is part of the surface";
    EXPECT_LT(worst, 0.03);
    // Drawn: the middle of the picture is the lit grey sphere, the corner the background.
    OffscreenRenderer r(QSize(320, 240));
    WorkspacePicture picture(scene, r.renderer());
    picture.frame(QSize(320, 240));
    const QImage image = r.render();
    const QColor centre(image.pixel(160, 120));
    EXPECT_FALSE(near(centre, WorkspacePicture::backgroundColour(), 6));
    EXPECT_LT(std::abs(centre.red() - centre.blue()), 20) << "neutral grey, not a body colour";
}

TEST(BodyGeometry, TheScreenshotOfTheBittenSphereShowsTheBite) {
    const WindowScreenshot shot = screenshotMainWindow(scenePath("bitten_sphere_2d.json"),
                                                       std::nullopt, "x=-8,y=8", QSize(1280, 800));
    ASSERT_FALSE(shot.image.isNull());
    // The workspace view frames the [-10, 10]^2 box in its rectangle.
    const QRect view = shot.workspace;
    ASSERT_GT(view.width(), 200);
    const double half = 10 * std::max(1.0, static_cast<double>(view.height()) / view.width());
    const Projection p{view, half};
    auto colourAt = [&](double x, double y) { return QColor(shot.image.pixel(p.at(x, y))); };
    EXPECT_TRUE(near(colourAt(0, 0), WorkspacePicture::obstacleColour()));
    EXPECT_TRUE(near(colourAt(1.2, -1.6), WorkspacePicture::obstacleColour()));
    EXPECT_TRUE(near(colourAt(2.4, 1.2), WorkspacePicture::workspaceColour())) << "the bite";
    EXPECT_TRUE(near(colourAt(-2.5, -1.2), WorkspacePicture::workspaceColour())) << "the bite";
    EXPECT_TRUE(near(colourAt(-8, 8), WorkspacePicture::bodyColour(0)));
}

TEST(BodyGeometry, ASampledBodyIsOutlinedAlongItsBoundaryWhenItCollides) {
    const mm::Scene scene = mm::loadScene(scenePath("bitten_sphere_2d.json"));
    const int side = 500;
    OffscreenRenderer r(QSize(side, side));
    const SceneGeometry geometry = SceneGeometry::of(scene);
    WorkspacePicture picture(scene, geometry, r.renderer());
    CollisionHighlight highlight(scene, geometry, r.renderer());
    picture.frame(QSize(side, side));
    // FCL cannot check this scene: a report as a map-based checker would give it.
    mm::CheckReport report;
    report.classification = mm::Classification::Prohibited;
    report.colliding.push_back({"ball", "bitten", mm::Classification::Prohibited, 0, 0.5});
    const mm::Configuration q = mm::parseConfiguration(scene, "x=0,y=3.5");
    picture.pose(q);
    highlight.show(q, &report);
    ASSERT_EQ(highlight.highlighted().size(), 2u);
    const QImage image = r.render();
    const Projection p{QRect(0, 0, side, side), 10};
    const QColor red = CollisionHighlight::prohibitedColour();
    auto redNear = [&](double x, double y) {
        const QPoint c = p.at(x, y);
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx)
                if (near(QColor(image.pixel(c + QPoint(dx, dy))), red, 8)) return true;
        return false;
    };
    // The ball's rim, and the bite's edge on the obstacle (a circle of radius 0.6 about
    // (2.4, 1.2)), are outlined; the middle of the obstacle is not.
    EXPECT_TRUE(redNear(-3, 0));
    EXPECT_TRUE(redNear(3, 0));
    EXPECT_TRUE(redNear(0, 4.5)) << "the nomad disc at (0, 3.5)";
    EXPECT_TRUE(redNear(2.4 - 0.6, 1.2));
    EXPECT_FALSE(redNear(0, 0));
    EXPECT_FALSE(redNear(2.4, 1.2)) << "the bite's centre is free, not outline";
}
