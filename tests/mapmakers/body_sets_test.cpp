// Bodies as kernel sets agree with the convex pieces the FCL checker is built from: at random
// points of every bundled scene's bodies, set membership (potential sign) equals "inside some
// piece" (points within 1e-7 of a piece boundary are skipped).
#include "orienteer/mapmakers/scene/body_sets.hpp"
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include "orienteer/kernel/evaluate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

using namespace orienteer::mapmakers;
namespace fs = std::filesystem;
using orienteer::kernel::Point;

namespace {

// Signed margin of p w.r.t. the union of pieces: < 0 inside, > 0 outside (max of facet values
// for a polytope, distance − radius for a ball; min over pieces).
double margin(const std::vector<ConvexPiece>& pieces, const Eigen::Vector3d& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& piece : pieces) {
        double m = -std::numeric_limits<double>::infinity();
        if (piece.isBall)
            m = (p - piece.center).norm() - piece.radius;
        else
            for (const auto& h : piece.halfspaces)
                m = std::max(m, h.eval(p));
        best = std::min(best, m);
    }
    return best;
}

void compare(const orienteer::kernel::Set& set, const std::vector<ConvexPiece>& pieces,
             const Eigen::AlignedBox3d& box, int dims, const FrameDims& f,
             const std::string& what) {
    std::mt19937 rng(7);
    int inside = 0, tested = 0;
    for (int i = 0; i < 3000; ++i) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (int k = 0; k < dims; ++k)
            p[k] = std::uniform_real_distribution<double>(box.min()[k], box.max()[k])(rng);
        const double m = margin(pieces, p);
        if (std::abs(m) < 1e-7) continue;
        Point q;
        for (int k = 0; k < dims; ++k)
            q.set(f.axes[k], p[k]);
        const double v = orienteer::kernel::evaluate(set, q);
        ++tested;
        inside += m < 0;
        ASSERT_EQ(v < 0, m < 0) << what << " at (" << p.transpose() << "): set " << v << ", pieces "
                                << m;
    }
    EXPECT_GT(tested, 2000) << what;
    EXPECT_GT(inside, 0) << what << ": no sample fell inside; the test would prove nothing";
}

} // namespace

TEST(BodySets, KernelSetsMatchConvexPiecesOnEveryScene) {
    const fs::path dir = fs::path(ORIENTEER_SOURCE_DIR) / "resources" / "scenes";
    const FrameDims f = FrameDims::world();
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".json" || e.path().filename().string().rfind("bitten", 0) == 0)
            continue;
        const Scene s = loadScene(e.path().string());
        for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
            const auto pieces = obstaclePieces(s, i);
            Eigen::AlignedBox3d box;
            for (const auto& p : pieces) {
                if (p.isBall)
                    box.extend(Eigen::AlignedBox3d(p.center.array() - p.radius,
                                                   p.center.array() + p.radius));
                for (const auto& v : p.vertices)
                    box.extend(v);
            }
            box.min().array() -= 0.5;
            box.max().array() += 0.5;
            compare(obstacleSet(s, i, f), pieces, box, s.dims, f,
                    e.path().filename().string() + " " + s.obstacles[i].name);
        }
        for (const auto& ref : s.movingBodies()) {
            const auto pieces = movingPieces(s, ref);
            Eigen::AlignedBox3d box = s.movingShape(ref).bounds(s.dims);
            // A margin in proportion to the body (a URDF's links are centimetres, the thesis's
            // bodies metres), so that samples fall inside it as well as outside.
            double size = 0;
            for (int k = 0; k < s.dims; ++k)
                size = std::max(size, box.max()[k] - box.min()[k]);
            const double pad = std::min(0.5, 0.5 * size);
            box.min().array() -= pad;
            box.max().array() += pad;
            compare(movingSet(s, ref, f), pieces, box, s.dims, f,
                    e.path().filename().string() + " " + s.movingName(ref));
        }
    }
}

TEST(BodySets, TransformsMoveFlatsExactly) {
    const Scene s = parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "nomads":[{"name":"n","shape":{"transform":{"translate":[3,1],"rotate":[{"axis":"z","angle":1.5707963267948966}],
        "shape":{"intersection":[{"halfspace":{"normal":[1,0],"offset":-1}},{"box":[[-2,2],[-0.5,0.5]]}]}}},"dofs":[]}]})",
                               "t");
    const FrameDims f = FrameDims::world();
    const auto set = movingSet(s, s.movingBodies()[0], f);
    // Rotated 90°: the box spans x ∈ [2.5, 3.5], y ∈ [-1, 3]; the halfspace x ≤ 1 becomes y ≤ 2.
    auto at = [&](double x, double y) {
        return orienteer::kernel::evaluate(set, Point{{f.axes[0], x}, {f.axes[1], y}});
    };
    EXPECT_LT(at(3, 1.9), 0);
    EXPECT_GT(at(3, 2.1), 0);
    EXPECT_NEAR(at(3, 2.25), 0.25, 1e-12); // a flat's potential is the signed distance
    EXPECT_GT(at(3.6, 0), 0);
    EXPECT_LT(at(2.6, -0.9), 0);
    EXPECT_EQ(set.flatCount(), 5u);
}
