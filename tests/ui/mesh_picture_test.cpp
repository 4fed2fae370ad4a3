// Mesh bodies are drawn with their own triangles (docs/scene-format.md "Meshes"), not their
// convex pieces: an L-shaped prism whose surface is open (one wall face missing) bounds no solid,
// so with "decompose": "auto" its piece is the convex hull, which fills the L's notch. Seen head-on
// from +z, the picture must cover the L and leave the notch empty. In 2-D the footprint (the
// union of the projected faces) is drawn: the L again, notch empty.
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/body_geometry.hpp"
#include "orienteer/ui/offscreen_renderer.hpp"
#include "orienteer/ui/workspace_picture.hpp"

#include "ui/test_scenes.hpp"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

namespace {

namespace mm = orienteer::mapmakers;
using orienteer::ui::OffscreenRenderer;
using orienteer::ui::WorkspacePicture;

// The L = [0, 2] x [0, 1] ∪ [0, 1] x [0, 2], extruded over z in [0, 0.5]; its notch is
// [1, 2] x [1, 2]. Every face but one triangle of the wall along x = 0.
void writeOpenLPrism(const std::string& path) {
    const double ring[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    std::ofstream f(path);
    for (int z = 0; z < 2; ++z)
        for (const auto& p : ring)
            f << "v " << p[0] << " " << p[1] << " " << 0.5 * z << "\n";
    // Bottom (1..6) and top (7..12): the L fanned from its corner (0, 0), convex triangles.
    const int fan[4][3] = {{1, 2, 3}, {1, 3, 4}, {1, 4, 5}, {1, 5, 6}};
    for (const auto& t : fan) {
        f << "f " << t[0] << " " << t[2] << " " << t[1] << "\n";
        f << "f " << t[0] + 6 << " " << t[1] + 6 << " " << t[2] + 6 << "\n";
    }
    for (int i = 0; i < 6; ++i) {
        const int a = i + 1, b = (i + 1) % 6 + 1;
        f << "f " << a << " " << b << " " << b + 6 << "\n";
        if (i != 5) f << "f " << a << " " << b + 6 << " " << a + 6 << "\n"; // the gap
    }
}

std::string sceneJson(int dims) {
    const std::string box = dims == 2 ? "[[-1, 3], [-1, 3]]" : "[[-1, 3], [-1, 3], [-1, 3]]";
    const std::string corner =
        dims == 2 ? "[[2.6, 2.9], [2.6, 2.9]]" : "[[2.6, 2.9], [2.6, 2.9], [2.6, 2.9]]";
    return R"({"name": "open-l", "workspace": {"dims": )" + std::to_string(dims) + R"(, "box": )" +
           box + R"(},
      "obstacles": [{"name": "l", "shape": {"mesh": {"file": "l.obj", "decompose": "auto"}}}],
      "nomads": [{"name": "dot", "shape": {"box": )" +
           corner + R"(},
        "dofs": [{"name": "x", "type": "translate", "axis": "x", "range": [-0.1, 0.1]}]}]})";
}

struct LPicture {
    QImage image;
    // Pixel of world (x, y): head-on over [-0.25, 2.25]^2 (k = 160 pixels a unit).
    static int col(double x) { return static_cast<int>(std::floor(200 + 160 * (x - 1))); }
    static int row(double y) { return static_cast<int>(std::floor(200 - 160 * (y - 1))); }
    QColor at(double x, double y) const { return QColor(image.pixel(col(x), row(y))); }
};

LPicture render(const mm::Scene& scene) {
    OffscreenRenderer r(QSize(400, 400));
    WorkspacePicture picture(scene, r.renderer());
    orienteer::test::lookHeadOn(r.renderer(), 1, 1, 1.25);
    r.renderer()->ResetCameraClippingRange(-1, 3, -1, 3, -1, 3);
    return {r.render()};
}

bool near(const QColor& a, const QColor& b) {
    return std::abs(a.red() - b.red()) <= 2 && std::abs(a.green() - b.green()) <= 2 &&
           std::abs(a.blue() - b.blue()) <= 2;
}

// Fractions of the L's and of the notch's sample points (a grid 0.05 apart, 0.05 inside each
// region's edges) whose pixel has the colour `empty`.
std::pair<double, double> emptyFractions(const LPicture& p, const QColor& empty) {
    int inL = 0, emptyInL = 0, inNotch = 0, emptyInNotch = 0;
    for (double x = 0.05; x < 2; x += 0.05)
        for (double y = 0.05; y < 2; y += 0.05) {
            const bool notch = x > 1.05 && y > 1.05;
            const bool l = (x < 0.95 || y < 0.95);
            if (!notch && !l) continue; // near the inner edges
            const bool isEmpty = near(p.at(x, y), empty);
            (notch ? inNotch : inL) += 1;
            (notch ? emptyInNotch : emptyInL) += isEmpty ? 1 : 0;
        }
    return {static_cast<double>(emptyInL) / inL, static_cast<double>(emptyInNotch) / inNotch};
}

class MeshPicture : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_TRUE(dir_.isValid());
        writeOpenLPrism(path("l.obj"));
    }
    std::string path(const std::string& name) const {
        return dir_.filePath(QString::fromStdString(name)).toStdString();
    }
    mm::Scene scene(int dims) const { return mm::parseScene(sceneJson(dims), path("l.json")); }
    QTemporaryDir dir_;
};

} // namespace

TEST_F(MeshPicture, AThreeDimensionalMeshShowsItsTrianglesNotItsHull) {
    const mm::Scene s = scene(3);
    // The premise: the mapmakers' piece is the hull (conservative), so drawing pieces would
    // fill the notch.
    ASSERT_TRUE(s.hasConservativeGeometry());
    const LPicture p = render(s);
    const QColor background = WorkspacePicture::backgroundColour();
    const auto [emptyL, emptyNotch] = emptyFractions(p, background);
    EXPECT_EQ(emptyL, 0.0) << "the L's top face has holes";
    EXPECT_EQ(emptyNotch, 1.0) << "the notch is drawn: the hull, not the triangles";
    // Drawn from the file's triangles, with no piece besides them.
    const auto geometry = orienteer::ui::obstacleGeometry(s, 0);
    ASSERT_TRUE(geometry.mesh);
    EXPECT_EQ(geometry.mesh->GetNumberOfPolys(), 19); // the file's 19 triangles
    EXPECT_TRUE(geometry.pieces.empty());
}

TEST_F(MeshPicture, ATwoDimensionalMeshShowsItsFootprint) {
    const mm::Scene s = scene(2);
    const LPicture p = render(s);
    const auto [emptyL, emptyNotch] = emptyFractions(p, WorkspacePicture::workspaceColour());
    EXPECT_EQ(emptyL, 0.0);
    EXPECT_EQ(emptyNotch, 1.0);
    EXPECT_TRUE(near(p.at(0.5, 1.5), WorkspacePicture::obstacleColour()));
    EXPECT_TRUE(near(p.at(1.5, 1.5), WorkspacePicture::workspaceColour()));
}
