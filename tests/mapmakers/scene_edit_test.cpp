// Obstacle edits as edits of the scene file's JSON (mapmakers/io/scene_edit.hpp): after a
// translation by δ every convex piece of the obstacle is the old one moved by δ (each shape
// kind, a rotated transform, design-parameter expressions at every design); a dragged corner is
// where it was plus δ in the world however its node is turned; every other key of the file is
// kept; a typed placement reads back as typed.
#include "orienteer/mapmakers/io/scene_edit.hpp"
#include "orienteer/mapmakers/io/scene_file.hpp"
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>

namespace {

namespace mm = orienteer::mapmakers;

// Every kind with coordinates, inside the box so clipping leaves the pieces as drawn.
const char* kKinds = R"({
  "name": "kinds",
  "description": "kept as it is",
  "workspace": { "dims": 2, "box": [[-20, 20], [-20, 20]] },
  "obstacles": [
    { "name": "b", "shape": { "box": [[2, 4], [-1, 1]] } },
    { "name": "h", "shape": { "hull": [[-1, -1], [1, -1], [0, 2]] } },
    { "name": "p", "shape": { "polygon": [[0, 0], [3, 0], [3, 1], [1, 1], [1, 3], [0, 3]] } },
    { "name": "u", "shape": { "union": [ { "box": [[5, 6], [5, 6]] },
        { "transform": { "translate": [1, 2], "rotate": [{ "axis": "z", "angle": 0.7 }],
                         "shape": { "hull": [[0, 0], [2, 0], [0, 1]] } } } ] } },
    { "name": "c", "shape": { "ball": { "center": [-5, -5], "radius": 1 } } }
  ],
  "nomads": [ { "name": "n", "shape": { "box": [[-0.5, 0.5], [-0.5, 0.5]] },
                "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-9, 9] } ],
                "initial": { "x": -9 } } ],
  "mapmaker": { "method": "analytic" }
})";

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void expectPiecesMoved(const mm::Scene& a, const mm::Scene& b, std::size_t obstacle,
                       const Eigen::Vector3d& delta) {
    const auto pa = mm::obstaclePieces(a, obstacle), pb = mm::obstaclePieces(b, obstacle);
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
        EXPECT_EQ(pa[i].isBall, pb[i].isBall);
        if (pa[i].isBall) {
            EXPECT_LT((pa[i].center + delta - pb[i].center).norm(), 1e-12);
        }
        ASSERT_EQ(pa[i].vertices.size(), pb[i].vertices.size());
        for (std::size_t v = 0; v < pa[i].vertices.size(); ++v)
            EXPECT_LT((pa[i].vertices[v] + delta - pb[i].vertices[v]).norm(), 1e-12)
                << a.obstacles[obstacle].name << " piece " << i << " vertex " << v;
    }
}

TEST(SceneEdit, TranslationMovesEveryPieceOfEveryKind) {
    const mm::Scene before = mm::parseScene(kKinds, "kinds.json");
    const Eigen::Vector3d delta(1.25, -0.5, 0);
    for (std::size_t i = 0; i < before.obstacles.size(); ++i) {
        const std::string text = mm::translateObstacle(kKinds, 2, i, delta);
        const mm::Scene after = mm::parseScene(text, "kinds.json");
        expectPiecesMoved(before, after, i, delta);
        for (std::size_t j = 0; j < before.obstacles.size(); ++j)
            if (j != i) expectPiecesMoved(before, after, j, Eigen::Vector3d::Zero());
        // The rest of the file as it was: the description, the mapmaker settings, the nomad.
        EXPECT_NE(text.find("kept as it is"), std::string::npos);
        EXPECT_EQ(after.mapmaker.json, before.mapmaker.json);
        EXPECT_EQ(after.nomads.size(), 1u);
        EXPECT_EQ(after.dofs.size(), before.dofs.size());
    }
}

TEST(SceneEdit, AHalfspaceMovesByItsOffset) {
    // y ≤ −2 as n = (0, 2), d = 4 (unnormalised): moved up by 3 it is y ≤ 1.
    const std::string text = R"({ "workspace": { "dims": 2, "box": [[-5, 5], [-5, 5]] },
      "obstacles": [ { "name": "floor", "shape": { "halfspace": { "normal": [0, 2], "offset": 4 } } } ] })";
    const mm::Scene after = mm::parseScene(mm::translateObstacle(text, 2, 0, {0.5, 3, 0}), "f");
    const mm::Shape& s = after.obstacles[0].shape;
    EXPECT_DOUBLE_EQ(s.offset, -1); // n·p + d ≤ 0 with |n| = 1: y − 1 ≤ 0
    EXPECT_TRUE(s.normal.isApprox(Eigen::Vector3d(0, 1, 0)));
}

TEST(SceneEdit, ExpressionsStayExpressionsAndMoveAtEveryDesign) {
    const std::string path =
        std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/snap_fit_2d.json";
    const std::string text = readFile(path);
    const mm::Scene before = mm::parseScene(text, path);
    ASSERT_EQ(before.parameters.size(), 1u);
    const Eigen::Vector3d delta(-0.75, 0.4, 0);
    const std::string edited = mm::translateObstacle(text, 2, 0, delta);
    EXPECT_NE(edited.find("(depth) + 0.4"), std::string::npos) << edited;
    const mm::Scene after = mm::parseScene(edited, path);
    ASSERT_EQ(after.parameters.size(), 1u);
    for (double depth : {0.3, 1.0, 2.5}) {
        const mm::Scene a = mm::designAt(before, std::vector<double>{depth});
        const mm::Scene b = mm::designAt(after, std::vector<double>{depth});
        expectPiecesMoved(a, b, 0, delta);
    }
}

TEST(SceneEdit, ACornerMovesByTheWorldDeltaThroughARotatedTransform) {
    const mm::Scene before = mm::parseScene(kKinds, "kinds.json");
    const auto corners = mm::obstacleVertices(before, 3); // the box has none; the turned hull 3
    ASSERT_EQ(corners.size(), 3u);
    EXPECT_EQ(corners[0].path, (std::vector<std::size_t>{1, 0}));
    const Eigen::Vector3d delta(0.3, 0.45, 0);
    const mm::Scene after =
        mm::parseScene(mm::moveObstacleVertex(kKinds, 2, 3, corners[1], delta), "kinds.json");
    const auto moved = mm::obstacleVertices(after, 3);
    EXPECT_LT((moved[1].world - (corners[1].world + delta)).norm(), 1e-12);
    EXPECT_LT((moved[0].world - corners[0].world).norm(), 1e-12);
    EXPECT_LT((moved[2].world - corners[2].world).norm(), 1e-12);
}

TEST(SceneEdit, APlacementReadsBackAsTyped) {
    const std::string text = R"({ "workspace": { "dims": 3, "box": [[-5, 5], [-5, 5], [-5, 5]] },
      "obstacles": [ { "name": "b", "shape": { "box": [[1, 2], [-1, 1], [-1, 1]] } } ] })";
    ASSERT_TRUE(mm::obstaclePlacement(text, 3, 0));
    EXPECT_TRUE(mm::obstaclePlacement(text, 3, 0)->translate.isZero(0));
    mm::Placement p;
    p.translate = {0.5, -1, 2};
    p.angles = {0.2, -0.3, 1.1};
    const std::string placed = mm::placeObstacle(text, 3, 0, p);
    const mm::Scene s = mm::parseScene(placed, "p");
    ASSERT_EQ(s.obstacles[0].shape.kind, mm::Shape::Kind::Transform);
    const Eigen::Matrix3d r = mm::axisRotation(mm::Axis::X, 0.2) *
                              mm::axisRotation(mm::Axis::Y, -0.3) *
                              mm::axisRotation(mm::Axis::Z, 1.1);
    EXPECT_TRUE(s.obstacles[0].shape.transform().linear().isApprox(r, 1e-12));
    EXPECT_TRUE(s.obstacles[0].shape.transform().translation().isApprox(p.translate, 1e-12));
    const auto read = mm::obstaclePlacement(placed, 3, 0);
    ASSERT_TRUE(read);
    EXPECT_LT((read->translate - p.translate).norm(), 1e-12);
    EXPECT_LT((read->angles - p.angles).norm(), 1e-9);
    // Placed again, the transform is replaced, not nested.
    const mm::Scene again = mm::parseScene(mm::placeObstacle(placed, 3, 0, {}), "p");
    ASSERT_EQ(again.obstacles[0].shape.kind, mm::Shape::Kind::Transform);
    EXPECT_EQ(again.obstacles[0].shape.children[0].kind, mm::Shape::Kind::Box);
    EXPECT_TRUE(again.obstacles[0].shape.transform().isApprox(Eigen::Isometry3d::Identity()));
}

TEST(SceneEdit, ARotateListInAnotherOrderReadsAsTheSameRotation) {
    const std::string text = R"({ "workspace": { "dims": 3, "box": [[-5, 5], [-5, 5], [-5, 5]] },
      "obstacles": [ { "name": "b", "shape": { "transform": { "rotate": [
          { "axis": "z", "angle": 0.4 }, { "axis": "x", "angle": -0.9 } ],
          "shape": { "box": [[1, 2], [-1, 1], [-1, 1]] } } } } ] })";
    const mm::Scene s = mm::parseScene(text, "r");
    const auto read = mm::obstaclePlacement(text, 3, 0);
    ASSERT_TRUE(read);
    const Eigen::Matrix3d r = mm::axisRotation(mm::Axis::X, read->angles.x()) *
                              mm::axisRotation(mm::Axis::Y, read->angles.y()) *
                              mm::axisRotation(mm::Axis::Z, read->angles.z());
    EXPECT_TRUE(r.isApprox(s.obstacles[0].shape.transform().linear(), 1e-12));
    // Written back, it is the same solid.
    const mm::Scene back = mm::parseScene(mm::placeObstacle(text, 3, 0, *read), "r");
    EXPECT_TRUE(
        back.obstacles[0].shape.transform().isApprox(s.obstacles[0].shape.transform(), 1e-12));
}

TEST(SceneEdit, AParametricPlacementIsNotEditableByNumbers) {
    const std::string path =
        std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/snap_fit_2d.json";
    // snap_fit's housing is a union (no outer transform): its placement is the identity.
    EXPECT_TRUE(mm::obstaclePlacement(readFile(path), 2, 0));
    const std::string text = R"({ "workspace": { "dims": 2, "box": [[-5, 5], [-5, 5]] },
      "parameters": [ { "name": "w", "range": [0, 1] } ],
      "obstacles": [ { "name": "b", "shape": { "transform": { "translate": ["w", 0],
                       "shape": { "box": [[1, 2], [-1, 1]] } } } } ] })";
    EXPECT_FALSE(mm::obstaclePlacement(text, 2, 0));
    EXPECT_THROW(mm::translateObstacle(text, 2, 3, {1, 0, 0}), mm::SceneWriteError);
}

} // namespace
