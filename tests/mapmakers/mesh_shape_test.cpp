// Mesh shapes (docs/scene-format.md "Meshes"): one solid written as STL, OBJ, PLY and COLLADA
// gives the same pieces and the same analytic map, which agrees with the ground-truth checker's
// own surface route; repairs are reported; bad meshes give a clear error that names the file
// and the defect, or work, and none crashes.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/mesh.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace orienteer::mapmakers;
namespace fs = std::filesystem;

namespace {

using Tri = std::array<int, 3>;
struct Solid {
    std::vector<Eigen::Vector3d> v;
    std::vector<Tri> f;
};

// An L-shaped prism (non-convex): the L of (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), z in [0, 1],
// outward triangles.
Solid lPrism() {
    const double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    Solid s;
    for (int z = 0; z < 2; ++z)
        for (const auto& p : xy)
            s.v.emplace_back(p[0], p[1], z);
    const Tri fan[4] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}};
    for (const auto& t : fan) {
        s.f.push_back({t[0], t[2], t[1]});             // bottom, facing −z
        s.f.push_back({t[0] + 6, t[1] + 6, t[2] + 6}); // top
    }
    for (int i = 0; i < 6; ++i) {
        const int j = (i + 1) % 6;
        s.f.push_back({i, j, j + 6});
        s.f.push_back({i, j + 6, i + 6});
    }
    return s;
}

fs::path dir() {
    const fs::path d = fs::temp_directory_path() / ("orienteer_mesh_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

std::string stl(const Solid& s) {
    std::ostringstream o;
    o.precision(17);
    o << "solid l\n";
    for (const auto& t : s.f) {
        o << "facet normal 0 0 0\nouter loop\n";
        for (int i : t)
            o << "vertex " << s.v[i].x() << " " << s.v[i].y() << " " << s.v[i].z() << "\n";
        o << "endloop\nendfacet\n";
    }
    o << "endsolid l\n";
    return o.str();
}

std::string obj(const Solid& s) {
    std::ostringstream o;
    o.precision(17);
    for (const auto& p : s.v)
        o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (const auto& t : s.f)
        o << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
    return o.str();
}

std::string ply(const Solid& s) {
    std::ostringstream o;
    o.precision(17);
    o << "ply\nformat ascii 1.0\nelement vertex " << s.v.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << s.f.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& p : s.v)
        o << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (const auto& t : s.f)
        o << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    return o.str();
}

std::string dae(const Solid& s) {
    std::ostringstream pos, idx;
    for (const auto& p : s.v)
        pos << p.x() << " " << p.y() << " " << p.z() << " ";
    for (const auto& t : s.f)
        idx << t[0] << " " << t[1] << " " << t[2] << " ";
    std::ostringstream o;
    o << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
<library_geometries><geometry id="g"><mesh>
<source id="p"><float_array id="pa" count=")"
      << 3 * s.v.size() << "\">" << pos.str() << R"(</float_array>
<technique_common><accessor source="#pa" count=")"
      << s.v.size()
      << R"(" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles count=")"
      << s.f.size() << R"("><input semantic="VERTEX" source="#v" offset="0"/><p>)" << idx.str()
      << R"(</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
    return o.str();
}

// A 3-D scene: the mesh as obstacle, a small cube nomad translating in x, y, z.
std::string sceneText(const std::string& meshShape) {
    return R"({"workspace": {"dims": 3, "box": [[-4, 4], [-4, 4], [-4, 4]]},
      "obstacles": [{"name": "l", "shape": )" +
           meshShape + R"(}],
      "nomads": [{"name": "cube", "shape": {"box": [[-0.3, 0.3], [-0.3, 0.3], [-0.3, 0.3]]},
        "dofs": [{"name": "x", "type": "translate", "axis": "x", "range": [-3, 3]},
                 {"name": "y", "type": "translate", "axis": "y", "range": [-3, 3]},
                 {"name": "z", "type": "translate", "axis": "z", "range": [-3, 3]}],
        "initial": {"x": -3, "y": -3, "z": -3}}]})";
}

Scene meshScene(const std::string& file, const std::string& extra = "") {
    const std::string path =
        write("scene_" + fs::path(file).filename().string() + ".json",
              sceneText(R"({"mesh": {"file": ")" + file + "\"" + extra + "}}"));
    return loadScene(path);
}

std::string loadError(const std::string& file, const std::string& extra = "") {
    try {
        meshScene(file, extra);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

std::vector<std::array<double, 3>> samples(std::size_t n) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-3, 3);
    std::vector<std::array<double, 3>> out(n);
    for (auto& q : out)
        q = {u(rng), u(rng), u(rng)};
    return out;
}

} // namespace

TEST(MeshShape, OneSolidInFourFormatsGivesTheSameMap) {
    const Solid l = lPrism();
    const std::vector<std::string> files = {write("l.stl", stl(l)), write("l.obj", obj(l)),
                                            write("l.ply", ply(l)), write("l.dae", dae(l))};
    // The reference: the same L as a union of two boxes.
    const Scene boxes = parseScene(
        sceneText(
            R"({"union": [{"box": [[0, 2], [0, 1], [0, 1]]}, {"box": [[0, 1], [1, 2], [0, 1]]}]})"),
        "boxes.json");
    const PreciseMap reference = PreciseMap::build(boxes);
    const auto qs = samples(orienteer::test::sampleBudget(4000));
    for (const auto& file : files) {
        const Scene scene = meshScene(file);
        EXPECT_FALSE(scene.hasConservativeGeometry()) << file;
        const auto pieces = obstaclePieces(scene, 0);
        EXPECT_GE(pieces.size(), 2u) << file << ": an L is not convex";
        const PreciseMap map = PreciseMap::build(scene);
        const InterferenceChecker truth(scene);
        std::size_t compared = 0;
        for (const auto& q : qs) {
            const Classification want = reference.classify(q);
            EXPECT_EQ(map.classify(q), want)
                << file << " at " << q[0] << "," << q[1] << "," << q[2];
            const Configuration c{{q[0], q[1], q[2]}};
            if (want != Classification::Contact) {
                EXPECT_EQ(truth.classify(c), want)
                    << file << " (checker) at " << q[0] << "," << q[1] << "," << q[2];
                ++compared;
            }
        }
        EXPECT_GT(compared, qs.size() / 2);
    }
}

TEST(MeshShape, DuplicatedAndDoubleSidedFacesAreRemovedAndReported) {
    Solid l = lPrism();
    const auto faces = l.f;
    for (const auto& t : faces) {
        l.f.push_back(t);                  // duplicate
        l.f.push_back({t[0], t[2], t[1]}); // the reversed, second side
    }
    const Scene scene = meshScene(write("l_doubled.stl", stl(l)));
    std::string notes;
    for (const auto& n : scene.notes)
        notes += n + "\n";
    EXPECT_NE(notes.find("duplicate faces removed: 20"), std::string::npos) << notes;
    EXPECT_NE(notes.find("double-sided faces removed"), std::string::npos) << notes;
    EXPECT_FALSE(scene.hasConservativeGeometry());
}

TEST(MeshShape, AnInvertedSolidIsTurnedOutward) {
    Solid l = lPrism();
    for (auto& t : l.f)
        std::swap(t[1], t[2]);
    const Scene scene = meshScene(write("l_inverted.obj", obj(l)));
    std::string notes;
    for (const auto& n : scene.notes)
        notes += n;
    EXPECT_NE(notes.find("closed components turned outward: 1"), std::string::npos) << notes;
    const PreciseMap map = PreciseMap::build(scene);
    EXPECT_EQ(map.classify(std::array<double, 3>{0.5, 0.5, 0.5}), Classification::Prohibited);
    EXPECT_EQ(map.classify(std::array<double, 3>{1.5, 1.5, 0.5}), Classification::Safe);
}

TEST(MeshShape, AnOpenMeshIsRefusedUnlessAHullIsAllowed) {
    Solid l = lPrism();
    l.f.pop_back();
    const std::string file = write("l_open.stl", stl(l));
    const std::string e = loadError(file);
    EXPECT_NE(e.find("obstacles[0].shape.mesh: " + file), std::string::npos) << e;
    EXPECT_NE(e.find("component 1 of 1"), std::string::npos) << e;
    EXPECT_NE(e.find("3 boundary edges"), std::string::npos) << e;
    const Scene autoScene = meshScene(file, R"(, "decompose": "auto")");
    EXPECT_TRUE(autoScene.hasConservativeGeometry());
    const PreciseMap map = PreciseMap::build(autoScene);
    // The hull fills the L's notch: conservative there, never safe inside the L.
    EXPECT_EQ(map.classify(std::array<double, 3>{1.5, 1.5, 0.5}), Classification::Prohibited);
    EXPECT_EQ(map.classify(std::array<double, 3>{0.5, 0.5, 0.5}), Classification::Prohibited);
}

TEST(MeshShape, HullModeHullsEveryComponent) {
    const Scene scene = meshScene(write("l_hull.ply", ply(lPrism())), R"(, "decompose": "hull")");
    EXPECT_TRUE(scene.hasConservativeGeometry());
    EXPECT_EQ(obstaclePieces(scene, 0).size(), 1u);
}

TEST(MeshShape, BadMeshesGiveClearErrors) {
    Solid folded = lPrism();
    folded.v[8] = Eigen::Vector3d(0.5, 1.5, -1); // a top corner pushed through the bottom
    const std::string e1 = loadError(write("folded.stl", stl(folded)));
    EXPECT_NE(e1.find("folded.stl"), std::string::npos) << e1;
    EXPECT_NE(e1.find("bounds no solid"), std::string::npos) << e1;

    const std::string e2 = loadError(write("empty.stl", ""));
    EXPECT_NE(e2.find("empty.stl"), std::string::npos) << e2;

    Solid flat = lPrism();
    for (auto& p : flat.v)
        p.z() = 0;
    const std::string e3 = loadError(write("flat.obj", obj(flat)));
    EXPECT_NE(e3.find("flat.obj"), std::string::npos) << e3;

    std::string nan = obj(lPrism());
    nan.replace(nan.find("v 0 0 0"), 7, "v nan 0 0");
    const std::string e4 = loadError(write("nan.obj", nan));
    EXPECT_NE(e4.find("nan.obj"), std::string::npos) << e4;

    std::string garbage(4096, '\0');
    std::mt19937 rng(3);
    for (auto& c : garbage)
        c = static_cast<char>(rng());
    for (const char* ext : {".stl", ".ply", ".dae", ".obj", ".glb"}) {
        const std::string file = write(std::string("garbage") + ext, garbage);
        EXPECT_NO_THROW({
            try {
                meshScene(file);
            } catch (const SceneError& e) {
                EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
            }
        });
    }
    const std::string truncated = stl(lPrism()).substr(0, 300);
    const std::string e5 = loadError(write("truncated.stl", truncated));
    EXPECT_NE(e5.find("truncated.stl"), std::string::npos) << e5;

    const std::string e6 = loadError(write("missing_dir/none.stl", ""));
    EXPECT_NE(e6.find("none.stl"), std::string::npos);
    const std::string e7 = loadError("nowhere.stl");
    EXPECT_NE(e7.find("nowhere.stl: cannot open the mesh file"), std::string::npos) << e7;
}

TEST(MeshShape, UnknownKeysAndBadValuesNameTheJsonPath) {
    const std::string file = write("l_keys.stl", stl(lPrism()));
    EXPECT_NE(loadError(file, R"(, "scal": 2)").find("obstacles[0].shape.mesh.scal: unknown key"),
              std::string::npos);
    EXPECT_NE(loadError(file, R"(, "scale": -1)")
                  .find("obstacles[0].shape.mesh.scale: expected a positive scale"),
              std::string::npos);
    EXPECT_NE(loadError(file, R"(, "decompose": "best")").find("obstacles[0].shape.mesh.decompose"),
              std::string::npos);
}

TEST(MeshShape, ScaleAppliesPerAxisAndAFileNamedTwiceIsOneMesh) {
    const std::string file = write("l_scaled.stl", stl(lPrism()));
    const std::string text = R"({"workspace": {"dims": 3, "box": [[-9, 9], [-9, 9], [-9, 9]]},
      "obstacles": [{"name": "a", "shape": {"mesh": {"file": "l_scaled.stl", "scale": [2, 1, 3]}}},
                    {"name": "b", "shape": {"mesh": {"file": "l_scaled.stl", "scale": [2, 1, 3]}}}]})";
    const Scene scene = loadScene(write("scaled.json", text));
    EXPECT_EQ(scene.obstacles[0].shape.mesh, scene.obstacles[1].shape.mesh);
    const Eigen::AlignedBox3d b = scene.obstacles[0].shape.bounds(3);
    EXPECT_DOUBLE_EQ(b.max().x(), 4);
    EXPECT_DOUBLE_EQ(b.max().y(), 2);
    EXPECT_DOUBLE_EQ(b.max().z(), 3);
}

TEST(MeshShape, InTwoDimensionsAMeshIsItsFootprint) {
    const std::string file = write("l_2d.obj", obj(lPrism()));
    const std::string text = R"({"workspace": {"dims": 2, "box": [[-4, 4], [-4, 4]]},
      "obstacles": [{"name": "l", "shape": {"mesh": {"file": "l_2d.obj"}}}],
      "nomads": [{"name": "d", "shape": {"box": [[-0.1, 0.1], [-0.1, 0.1]]},
        "dofs": [{"name": "x", "type": "translate", "axis": "x", "range": [-3, 3]},
                 {"name": "y", "type": "translate", "axis": "y", "range": [-3, 3]}]}]})";
    const Scene scene = loadScene(write("l2d.json", text));
    const PreciseMap map = PreciseMap::build(scene);
    EXPECT_EQ(map.classify(std::array<double, 2>{0.5, 1.5}), Classification::Prohibited);
    EXPECT_EQ(map.classify(std::array<double, 2>{1.5, 1.5}), Classification::Safe);
    EXPECT_EQ(map.classify(std::array<double, 2>{1.5, 0.5}), Classification::Prohibited);
}

TEST(MeshShape, AMillionTrianglesLoad) {
    // A cube's surface, each face a grid of n × n squares: 12 n² ≈ 10⁶ triangles, binary STL.
    const int n = orienteer::test::kSanitized ? 60 : 289;
    std::string bytes(80, ' ');
    const std::uint32_t count = 12u * n * n;
    bytes.append(reinterpret_cast<const char*>(&count), 4);
    auto emit = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
        float rec[12] = {0, 0, 0};
        const Eigen::Vector3d p[3] = {a, b, c};
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < 3; ++i)
                rec[3 + 3 * k + i] = static_cast<float>(p[k][i]);
        bytes.append(reinterpret_cast<const char*>(rec), sizeof rec);
        bytes.append(2, '\0');
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            auto at = [&](int i, int j) {
                Eigen::Vector3d p;
                p[axis] = side;
                p[u] = double(i) / n;
                p[w] = double(j) / n;
                return p;
            };
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    if (side == 1) {
                        emit(at(i, j), at(i + 1, j), at(i + 1, j + 1));
                        emit(at(i, j), at(i + 1, j + 1), at(i, j + 1));
                    } else {
                        emit(at(i, j), at(i + 1, j + 1), at(i + 1, j));
                        emit(at(i, j), at(i, j + 1), at(i + 1, j + 1));
                    }
                }
        }
    const Scene scene = meshScene(write("million.stl", bytes));
    const auto pieces = obstaclePieces(scene, 0);
    ASSERT_EQ(pieces.size(), 1u); // a cube is convex: one piece
    EXPECT_EQ(pieces.front().vertices.size(), 8u);
}

namespace {
// A slab z in [0, 1] of outer square [-2, 2]^2 with a hole through it, modelled as modellers
// sometimes do: top and bottom faces with the hole cut out, but no side walls in the hole. The
// hole is [-1, 1]^2 in the top face and [-1.2, 1.2]^2 in the bottom one.
Solid slabWithoutHoleWalls() {
    Solid s;
    const double outer = 2, inner[2] = {1.2, 1}; // bottom, top
    const int sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
    for (int z = 0; z < 2; ++z) {
        for (int i = 0; i < 4; ++i)
            s.v.emplace_back(outer * sx[i], outer * sy[i], z); // O: 8z + i
        for (int i = 0; i < 4; ++i)
            s.v.emplace_back(inner[z] * sx[i], inner[z] * sy[i], z); // I: 8z + 4 + i
    }
    for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) % 4;
        // top (+z): O_i O_j I_j, O_i I_j I_i; bottom the same reversed
        s.f.push_back({8 + i, 8 + j, 12 + j});
        s.f.push_back({8 + i, 12 + j, 12 + i});
        s.f.push_back({i, 4 + j, j});
        s.f.push_back({i, 4 + i, 4 + j});
        // outer walls
        s.f.push_back({i, j, 8 + j});
        s.f.push_back({i, 8 + j, 8 + i});
    }
    return s;
}
} // namespace

TEST(MeshShape, AHoleWithoutSideWallsIsClosedByBridgingItsRims) {
    const std::string file = write("slab_open_hole.obj", obj(slabWithoutHoleWalls()));
    const Scene scene = meshScene(file);
    std::string notes;
    for (const auto& n : scene.notes)
        notes += n + "\n";
    EXPECT_NE(notes.find("open rims bridged"), std::string::npos) << notes;
    EXPECT_NE(notes.find(": 1 pairs, 8 faces added"), std::string::npos) << notes;
    EXPECT_FALSE(scene.hasConservativeGeometry()) << notes;
    // The reference: the slab less the frustum between the two rims, as four convex wedges
    // (the +x one is x >= |y|, x >= 1.2 - 0.2 z, x <= 2), each turned by a quarter turn.
    std::string wedges;
    for (int k = 0; k < 4; ++k) {
        const double c = std::round(std::cos(k * M_PI / 2)), s = std::round(std::sin(k * M_PI / 2));
        const double pts[8][3] = {{1.2, -1.2, 0}, {1.2, 1.2, 0}, {2, -2, 0}, {2, 2, 0},
                                  {1, -1, 1},     {1, 1, 1},     {2, -2, 1}, {2, 2, 1}};
        std::ostringstream w;
        w << (k ? ", " : "") << "{\"hull\": [";
        for (int p = 0; p < 8; ++p)
            w << (p ? ", " : "") << "[" << c * pts[p][0] - s * pts[p][1] << ", "
              << s * pts[p][0] + c * pts[p][1] << ", " << pts[p][2] << "]";
        w << "]}";
        wedges += w.str();
    }
    const Scene reference = parseScene(sceneText("{\"union\": [" + wedges + "]}"), "wedges.json");
    const PreciseMap refMap = PreciseMap::build(reference);
    const PreciseMap map = PreciseMap::build(scene);
    const InterferenceChecker truth(scene);
    // Through the hole, the cube (half-width 0.3) is free; beside it, in the slab, it is not.
    EXPECT_EQ(map.classify(std::array<double, 3>{0, 0, 0.5}), Classification::Safe);
    EXPECT_EQ(map.classify(std::array<double, 3>{1.6, 0, 0.5}), Classification::Prohibited);
    EXPECT_EQ(map.classify(std::array<double, 3>{0.9, 0, 0.5}), Classification::Prohibited);
    std::size_t safe = 0, prohibited = 0;
    for (const auto& q : samples(orienteer::test::sampleBudget(4000))) {
        const Classification want = refMap.classify(q);
        EXPECT_EQ(map.classify(q), want) << q[0] << "," << q[1] << "," << q[2];
        if (want == Classification::Contact) continue;
        EXPECT_EQ(truth.classify(Configuration{{q[0], q[1], q[2]}}), want)
            << "(checker) " << q[0] << "," << q[1] << "," << q[2];
        (want == Classification::Safe ? safe : prohibited)++;
    }
    EXPECT_GT(prohibited, 20u);
    EXPECT_GT(safe, 20u);
}

TEST(MeshShape, ARimWithoutAPartnerIsLeftOpen) {
    // The L prism without its top: one open rim, with nothing to pair it with.
    Solid l = lPrism();
    l.f.erase(std::remove_if(l.f.begin(), l.f.end(),
                             [](const Tri& t) { return t[0] >= 6 && t[1] >= 6 && t[2] >= 6; }),
              l.f.end());
    const std::string file = write("l_no_top.obj", obj(l));
    const std::string e = loadError(file);
    EXPECT_NE(e.find("6 boundary edges"), std::string::npos) << e;
    const Scene autoScene = meshScene(file, R"(, "decompose": "auto")");
    for (const auto& n : autoScene.notes)
        EXPECT_EQ(n.find("bridged"), std::string::npos) << n;
    EXPECT_TRUE(autoScene.hasConservativeGeometry());
}
