// WorkspacePicture: the bodies of a scene appear where their poses (docs/scene-format.md "Nomads
// and their DOFs", "Manipulators") put them.
#include "orienteer/ui/workspace_picture.hpp"

#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/offscreen_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

using orienteer::mapmakers::parseConfiguration;
using orienteer::mapmakers::parseScene;
using orienteer::mapmakers::Scene;
using orienteer::ui::OffscreenRenderer;
using orienteer::ui::WorkspacePicture;

namespace {

// Workspace [-2, 2]^2; a 2 x 1 slider; a block obstacle [1, 1.8] x [-1.8, -1]; a disc obstacle.
const char* kScene2d = R"({
  "name": "two-d",
  "workspace": { "dims": 2, "box": [[-2, 2], [-2, 2]] },
  "obstacles": [ { "name": "block", "shape": { "box": [[1, 1.8], [-1.8, -1]] } },
                 { "name": "disc", "shape": { "ball": { "center": [-1.4, -1.4], "radius": 0.3 } } } ],
  "nomads": [
    { "name": "slider",
      "shape": { "hull": [[-1, -0.5], [1, -0.5], [1, 0.5], [-1, 0.5]] },
      "dofs": [
        { "name": "x", "type": "translate", "axis": "x", "range": [-2, 2] },
        { "name": "y", "type": "translate", "axis": "y", "range": [-2, 2] },
        { "name": "theta", "type": "rotate", "axis": "z", "range": [-3.2, 3.2] } ] } ],
  "manipulators": [],
  "mapmaker": { "method": "analytic" }
})";

/// Pixel of world (x, y) when WorkspacePicture::frame fits [-2, 2]^2 into a square image: the
/// camera shows half-height 1.04 * 2 (4 % margin).
struct Projection {
    int side;
    double k() const { return side / (2 * 1.04 * 2); }
    int col(double x) const { return static_cast<int>(std::floor(side / 2.0 + k() * x)); }
    int row(double y) const { return static_cast<int>(std::floor(side / 2.0 - k() * y)); }
};

bool near(const QColor& a, const QColor& b) {
    return std::abs(a.red() - b.red()) <= 1 && std::abs(a.green() - b.green()) <= 1 &&
           std::abs(a.blue() - b.blue()) <= 1;
}

QColor at(const QImage& image, const Projection& p, double x, double y) {
    return QColor(image.pixel(p.col(x), p.row(y)));
}

QImage render2d(const Scene& scene, const std::string& config, int side = 400) {
    OffscreenRenderer r(QSize(side, side));
    WorkspacePicture picture(scene, r.renderer());
    picture.pose(parseConfiguration(scene, config));
    picture.frame(QSize(side, side));
    return r.render();
}

} // namespace

TEST(WorkspacePicture, TwoDimensionalBodiesAreWhereTheirPosesSay) {
    const Scene scene = parseScene(kScene2d, "two-d.json");
    const Projection p{400};
    // theta = 1 rad counter-clockwise: body point (0.9, 0.4) lands at (0.149, 0.974); with a
    // clockwise rotation it would land at (0.823, -0.541), which this pose leaves empty.
    const QImage image = render2d(scene, "x=0,y=0,theta=1");
    const QColor slider = WorkspacePicture::bodyColour(0);
    EXPECT_TRUE(near(at(image, p, 0.149, 0.974), slider));
    EXPECT_TRUE(near(at(image, p, 0, 0), slider));
    EXPECT_TRUE(near(at(image, p, 0.823, -0.541), WorkspacePicture::workspaceColour()));
    EXPECT_TRUE(near(at(image, p, 0.9, 0.0), WorkspacePicture::workspaceColour()));
    // Obstacles, fixed.
    EXPECT_TRUE(near(at(image, p, 1.4, -1.4), WorkspacePicture::obstacleColour()));
    EXPECT_TRUE(near(at(image, p, 1.4, -0.9), WorkspacePicture::workspaceColour()));
    EXPECT_TRUE(near(at(image, p, -1.4, -1.4), WorkspacePicture::obstacleColour()));
    EXPECT_TRUE(near(at(image, p, -1.4 + 0.28, -1.4), WorkspacePicture::obstacleColour()));
    EXPECT_TRUE(near(at(image, p, -1.4 + 0.23, -1.4 + 0.23), WorkspacePicture::workspaceColour()))
        << "the disc is drawn as its bounding square";
    // Outside the workspace box: background.
    EXPECT_TRUE(near(QColor(image.pixel(2, 2)), WorkspacePicture::backgroundColour()));
}

TEST(WorkspacePicture, PoseMovesTheBody) {
    const Scene scene = parseScene(kScene2d, "two-d.json");
    const Projection p{300};
    const QColor slider = WorkspacePicture::bodyColour(0);
    const QImage left = render2d(scene, "x=-1,y=1,theta=0", 300);
    const QImage right = render2d(scene, "x=0.9,y=1.2,theta=0", 300);
    EXPECT_TRUE(near(at(left, p, -1.8, 1.4), slider));
    EXPECT_FALSE(near(at(right, p, -1.8, 1.4), slider));
    EXPECT_TRUE(near(at(right, p, 1.8, 1.6), slider));
    EXPECT_FALSE(near(at(left, p, 1.8, 1.6), slider));
}

TEST(WorkspacePicture, ThreeDimensionalSceneShowsItsBodies) {
    const Scene scene = parseScene(R"({
      "name": "three-d",
      "workspace": { "dims": 3, "box": [[-2, 2], [-2, 2], [-2, 2]] },
      "obstacles": [ { "name": "floor", "shape": { "halfspace": { "normal": [0, 0, 1], "offset": 1.5 } } } ],
      "nomads": [ { "name": "cube", "shape": { "box": [[-0.5, 0.5], [-0.5, 0.5], [-0.5, 0.5]] },
                    "dofs": [ { "name": "z", "type": "translate", "axis": "z", "range": [-1, 1] } ] } ],
      "manipulators": [],
      "mapmaker": { "method": "analytic" } })",
                                   "three-d.json");
    OffscreenRenderer r(QSize(320, 240));
    WorkspacePicture picture(scene, r.renderer());
    picture.frame(QSize(320, 240));
    const QImage image = r.render();
    // The cube is in the middle of the view, lit: a bluish shade of its colour.
    const QColor centre(image.pixel(160, 120));
    EXPECT_GT(centre.blue(), centre.red() + 40);
    EXPECT_NE(centre, WorkspacePicture::backgroundColour());
    EXPECT_TRUE(near(QColor(image.pixel(1, 1)), WorkspacePicture::backgroundColour()));
}

TEST(WorkspacePicture, EveryLinkHasItsOwnColour) {
    // A two-link arm along +x from the origin: l0 covers x in [0, 1.2], l1 x in [1.2, 1.9].
    const Scene scene = parseScene(R"({
      "name": "arm",
      "workspace": { "dims": 2, "box": [[-2, 2], [-2, 2]] },
      "obstacles": [],
      "nomads": [ { "name": "n", "shape": { "box": [[-0.2, 0.2], [-0.2, 0.2]] },
                    "dofs": [ { "name": "y", "type": "translate", "axis": "y", "range": [-2, 2] } ] } ],
      "manipulators": [ { "name": "arm", "base": [0, 0], "links": [
        { "name": "l0", "shape": { "box": [[0, 1.2], [-0.1, 0.1]] }, "next": [1.2, 0],
          "joint": { "type": "revolute", "axis": "z", "range": [-3, 3] } },
        { "name": "l1", "shape": { "box": [[0, 0.7], [-0.1, 0.1]] }, "next": [0.7, 0],
          "joint": { "type": "revolute", "axis": "z", "range": [-3, 3] } } ] } ]
    })",
                                   "arm.json");
    const Projection p{400};
    const QImage image = render2d(scene, "n.y=-1.5,arm.l0=0,arm.l1=0");
    EXPECT_TRUE(near(at(image, p, 0, -1.5), WorkspacePicture::bodyColour(0)));
    EXPECT_TRUE(near(at(image, p, 0.6, 0), WorkspacePicture::bodyColour(1)));
    EXPECT_TRUE(near(at(image, p, 1.6, 0), WorkspacePicture::bodyColour(2)));
    EXPECT_FALSE(near(WorkspacePicture::bodyColour(1), WorkspacePicture::bodyColour(2)));
}
