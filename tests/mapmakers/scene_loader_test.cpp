// Scene files (docs/scene-format.md): round trips of every construct and every error path, with the
// message text (file, JSON path, what was expected) asserted.
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "util/scene_error.hpp"
#include "util/spec_scene.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace orienteer::mapmakers;

namespace {

const char* kRectangles = orienteer::test::kSpecRectangles;

// A scene with `body` replacing the nomad's shape (2-D unless dims says otherwise).
std::string withShape(const std::string& shape, int dims = 2) {
    const std::string box = dims == 2 ? "[[-10,10],[-10,10]]" : "[[-10,10],[-10,10],[-10,10]]";
    return R"({"workspace":{"dims":)" + std::to_string(dims) + R"(,"box":)" + box +
           R"(},"nomads":[{"name":"n","shape":)" + shape +
           R"(,"dofs":[{"name":"x","type":"translate","axis":"x","range":[-1,1]}]}]})";
}

} // namespace

TEST(SceneLoader, SpecExampleRoundTrip) {
    const Scene s = parseScene(kRectangles, "rect.json");
    EXPECT_EQ(s.name, "rectangles");
    EXPECT_EQ(s.dims, 2);
    EXPECT_EQ(s.boxLo.head<2>(), Eigen::Vector2d(-10, -10));
    EXPECT_EQ(s.boxHi.head<2>(), Eigen::Vector2d(10, 10));
    ASSERT_EQ(s.obstacles.size(), 1u);
    EXPECT_EQ(s.obstacles[0].name, "block");
    EXPECT_EQ(s.obstacles[0].shape.kind, Shape::Kind::Box);
    EXPECT_EQ(s.obstacles[0].shape.lo.x(), 2);
    EXPECT_EQ(s.obstacles[0].shape.hi.y(), 1);
    ASSERT_EQ(s.nomads.size(), 1u);
    const Nomad& n = s.nomads[0];
    EXPECT_EQ(n.shape.kind, Shape::Kind::Hull);
    EXPECT_EQ(n.shape.points.size(), 4u);
    ASSERT_EQ(s.dofs.size(), 3u);
    EXPECT_EQ(s.dofs[0].fullName, "slider.x");
    EXPECT_EQ(s.dofs[2].fullName, "slider.theta");
    EXPECT_EQ(s.dofs[2].type, DofType::Rotate);
    EXPECT_EQ(s.dofs[2].axis, Axis::Z);
    EXPECT_DOUBLE_EQ(s.dofs[2].hi, 3.14159265);
    EXPECT_EQ(initialConfiguration(s).values, (std::vector<double>{-5, 0, 0}));
    EXPECT_EQ(s.mapmaker.method, "analytic");
    EXPECT_EQ(s.contentHash.size(), 16u);
}

TEST(SceneLoader, ContentHashIgnoresFormattingButNotContent) {
    const Scene a = parseScene(kRectangles, "a");
    std::string compact = nlohmann::json::parse(kRectangles).dump();
    EXPECT_EQ(parseScene(compact, "b").contentHash, a.contentHash);
    std::string changed = kRectangles;
    changed.replace(changed.find("[2, 4]"), 6, "[2, 5]");
    EXPECT_NE(parseScene(changed, "c").contentHash, a.contentHash);
}

TEST(SceneLoader, LoadsFromFileAndNamesItInErrors) {
    const auto dir = std::filesystem::temp_directory_path() / "orienteer_loader_test";
    std::filesystem::create_directories(dir);
    const auto good = dir / "good.json";
    std::ofstream(good) << kRectangles;
    EXPECT_EQ(loadScene(good.string()).path, good.string());
    try {
        loadScene((dir / "missing.json").string());
        FAIL();
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("missing.json: cannot open"), std::string::npos)
            << e.what();
    }
    const auto bad = dir / "bad.json";
    std::ofstream(bad) << "{\n  \"workspace\": {\n    \"dims\": 2,,\n";
    try {
        loadScene(bad.string());
        FAIL();
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.json:3:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
    }
}

TEST(SceneLoader, EveryShapeKindParses) {
    const Scene s = parseScene(withShape(R"({"union":[
        {"box":[[0,1],[0,1]]},
        {"polygon":[[0,0],[2,0],[2,2],[1,2],[1,1],[0,1]]},
        {"intersection":[{"halfspace":{"normal":[2,0],"offset":-2}},{"ball":{"center":[0,0],"radius":1.5}}]},
        {"difference":[{"box":[[0,3],[0,3]]},{"box":[[1,2],[1,2]]}]},
        {"transform":{"translate":[1,2],"rotate":[{"axis":"z","angle":0.5}],"shape":{"hull":[[0,0],[1,0],[0,1]]}}}
        ]})"),
                               "t");
    const Shape& u = s.nomads[0].shape;
    ASSERT_EQ(u.kind, Shape::Kind::Union);
    ASSERT_EQ(u.children.size(), 5u);
    EXPECT_EQ(u.children[1].kind, Shape::Kind::Polygon);
    const Shape& hs = u.children[2].children[0];
    EXPECT_EQ(hs.kind, Shape::Kind::Halfspace);
    EXPECT_DOUBLE_EQ(hs.normal.x(), 1); // normalised, offset scaled with it
    EXPECT_DOUBLE_EQ(hs.offset, -1);
    EXPECT_EQ(u.children[3].kind, Shape::Kind::Difference);
    const Shape& t = u.children[4];
    EXPECT_EQ(t.kind, Shape::Kind::Transform);
    const Eigen::Vector3d p = t.transform() * Eigen::Vector3d(1, 0, 0);
    EXPECT_NEAR(p.x(), 1 + std::cos(0.5), 1e-15);
    EXPECT_NEAR(p.y(), 2 + std::sin(0.5), 1e-15);
    EXPECT_TRUE(u.isCurved());
    EXPECT_TRUE(u.isBounded(2));
}

TEST(SceneLoader, ManipulatorParses) {
    const Scene s = parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "manipulators":[{"name":"arm","base":[1,0],"self_collision":"all","initial":{"l1":0.5},
        "links":[{"name":"l0","shape":{"box":[[0,4],[-0.2,0.2]]},"next":[4,0],
                  "joint":{"type":"revolute","axis":"z","range":[-3,3]}},
                 {"name":"l1","shape":{"box":[[0,3],[-0.2,0.2]]},"next":[3,0],
                  "joint":{"type":"prismatic","axis":"x","range":[0,2]}}]}]})",
                               "t");
    ASSERT_EQ(s.manipulators.size(), 1u);
    const Manipulator& m = s.manipulators[0];
    EXPECT_EQ(m.selfCollision, SelfCollision::All);
    EXPECT_EQ(m.base.x(), 1);
    EXPECT_EQ(m.links[1].joint.type, JointType::Prismatic);
    EXPECT_EQ(m.links[0].next.x(), 4);
    ASSERT_EQ(s.dofs.size(), 2u);
    EXPECT_EQ(s.dofs[1].fullName, "arm.l1");
    EXPECT_EQ(s.dofs[1].type, DofType::Translate);
    EXPECT_EQ(initialConfiguration(s).values, (std::vector<double>{0, 0.5}));
}

TEST(SceneLoader, InitialMissingValueIsZeroClamped) {
    const Scene s = parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "nomads":[{"name":"n","shape":{"box":[[0,1],[0,1]]},"dofs":[
        {"name":"a","type":"translate","axis":"x","range":[2,5]},
        {"name":"b","type":"translate","axis":"y","range":[-5,-1]},
        {"name":"c","type":"rotate","axis":"z","range":[-1,1]}]}]})",
                               "t");
    EXPECT_EQ(initialConfiguration(s).values, (std::vector<double>{2, -1, 0}));
}

TEST(SceneLoader, UnknownKeysAreRefusedWithTheirPath) {
    std::string t = kRectangles;
    t.replace(t.find("\"range\": [-9, 9] },"), 19, "\"range\": [-9, 9], \"rnage\": 1 },");
    EXPECT_ERROR(t, "t.json: nomads[0].dofs[0].rnage: unknown key 'rnage'", "expected one of");
    EXPECT_ERROR(R"({"workspace":{"dims":2,"box":[[0,1],[0,1]]},"obstacle":[]})",
                 "t.json: obstacle: unknown key 'obstacle'");
    EXPECT_ERROR(withShape(R"({"ball":{"center":[0,0],"radius":1,"r":2}})"),
                 "nomads[0].shape.ball.r: unknown key 'r'");
}

TEST(SceneLoader, StructuralErrorsNamePathAndExpectation) {
    EXPECT_ERROR("[1,2]", "t.json: (top level): expected an object");
    EXPECT_ERROR("{}", "t.json: (top level): missing required key 'workspace'");
    EXPECT_ERROR(R"({"workspace":{"dims":4,"box":[]}})", "workspace.dims: expected 2 or 3, got 4");
    EXPECT_ERROR(R"({"workspace":{"dims":2,"box":[[0,1]]}})",
                 "workspace.box: expected 2 intervals [lo, hi] (one per axis), got 1");
    EXPECT_ERROR(R"({"workspace":{"dims":2,"box":[[0,1],[3,2]]}})",
                 "workspace.box[1]: expected [lo, hi] with lo < hi");
    EXPECT_ERROR(R"({"workspace":{"dims":2,"box":[[0,1],[0,"a"]]}})",
                 "workspace.box[1][1]: expected a number, got \"a\"");
    EXPECT_ERROR(R"({"workspace":{"dims":2,"box":[[0,1],[0,1]]},"obstacles":{}})",
                 "obstacles: expected a list of obstacles");
    EXPECT_ERROR(R"({"workspace":{"dims":2,"box":[[0,1],[0,1]]},"obstacles":[{"name":"a"}]})",
                 "obstacles[0]: missing required key 'shape'");
    EXPECT_ERROR(
        R"({"workspace":{"dims":2,"box":[[0,1],[0,1]]},"obstacles":[{"name":"a.b","shape":{"box":[[0,1],[0,1]]}}]})",
        "obstacles[0].name: name 'a.b' may not contain '.'");
    EXPECT_ERROR(R"({"workspace":{"dims":2,"box":[[0,1],[0,1]]},"mapmaker":3})",
                 "mapmaker: expected an object");
    // A typo in the settings must not silently fall back to the default method.
    EXPECT_ERROR(R"({"workspace":{"dims":2,"box":[[0,1],[0,1]]},"mapmaker":{"methd":"analytic"}})",
                 "mapmaker.methd: unknown key 'methd' (expected one of: method)");
    EXPECT_ERROR(R"({"workspace":{"dims":2,"box":[[0,1],[0,1]]},"mapmaker":{"method":7}})",
                 "mapmaker.method: expected a method name string");
    EXPECT_ERROR(R"({"workspace":{"dims":2,"box":[[0,1],[0,1]]},"workspace":{}})",
                 "t.json: duplicate key 'workspace'");
    EXPECT_ERROR(R"({"workspace":{"dims":2,"box":[[0,1],[0,1]]},
                     "obstacles":[{"name":"a","shape":{"box":[[0,1],[0,1]]}},{"name":"a","shape":{"box":[[0,1],[0,1]]}}]})",
                 "obstacles[1].name: duplicate body name 'a'");
}

TEST(SceneLoader, DofErrors) {
    auto scene = [](const std::string& dofs, const std::string& extra = "", int dims = 2) {
        const std::string box = dims == 2 ? "[[-10,10],[-10,10]]" : "[[-10,10],[-10,10],[-10,10]]";
        const std::string shape =
            dims == 2 ? R"({"box":[[0,1],[0,1]]})" : R"({"box":[[0,1],[0,1],[0,1]]})";
        return R"({"workspace":{"dims":)" + std::to_string(dims) + R"(,"box":)" + box +
               R"(},"nomads":[{"name":"n","shape":)" + shape + R"(,"dofs":[)" + dofs + "]" + extra +
               "}]}";
    };
    const std::string x = R"({"name":"x","type":"translate","axis":"x","range":[-1,1]})";
    EXPECT_ERROR(scene(x + R"(,{"name":"t","type":"rotate","axis":"z","range":[1,1]})"),
                 "nomads[0].dofs[1].range: expected [lo, hi] with lo < hi, got [1,1]");
    EXPECT_ERROR(
        scene(x + "," + x + "," + R"({"name":"t","type":"rotate","axis":"z","range":[0]})"),
        "nomads[0].dofs[1].name: duplicate DOF name 'x'");
    EXPECT_ERROR(scene(x + R"(,{"name":"y","type":"rotate","axis":"z","range":[0]})"),
                 "nomads[0].dofs[1].range: expected [lo, hi] (2 numbers)");
    EXPECT_ERROR(scene(R"({"name":"t","type":"rotate","axis":"x","range":[0,1]})"),
                 "nomads[0].dofs[0].axis: a 2-D workspace rotates about z only");
    EXPECT_ERROR(scene(R"({"name":"t","type":"translate","axis":"z","range":[0,1]})"),
                 "nomads[0].dofs[0].axis: axis 'z' does not exist in a 2-D workspace");
    EXPECT_ERROR(scene(R"({"name":"t","type":"spin","axis":"z","range":[0,1]})"),
                 "nomads[0].dofs[0].type: expected \"translate\" or \"rotate\", got \"spin\"");
    EXPECT_ERROR(scene(R"({"name":"t","type":"rotate","axis":"w","range":[0,1]})", "", 3),
                 "nomads[0].dofs[0].axis: expected an axis \"x\", \"y\" or \"z\", got \"w\"");
    EXPECT_ERROR(scene(x, R"(,"initial":{"q":1})"),
                 "nomads[0].initial.q: unknown DOF 'q' in initial");
    EXPECT_ERROR(scene(x, R"(,"initial":{"x":2})"),
                 "nomads[0].initial.x: initial value 2 outside the range [-1, 1]");
    EXPECT_ERROR(scene(x, R"(,"initial":{"x":true})"),
                 "nomads[0].initial.x: expected a number, got true");
    // docs/scene-format.md "Pivots"
    EXPECT_ERROR(scene(R"({"name":"x","type":"translate","axis":"x","range":[0,1],"pivot":[1,0]})"),
                 "nomads[0].dofs[0].pivot: only a rotate DOF turns about a pivot");
    EXPECT_ERROR(scene(R"({"name":"t","type":"rotate","axis":"z","range":[0,1],"pivot":[1]})"),
                 "nomads[0].dofs[0].pivot: expected a list of 2 coordinates, got 1");
}

TEST(SceneLoader, ManipulatorErrors) {
    auto arm = [](const std::string& link, const std::string& extra = "") {
        return R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},"manipulators":[{"name":"arm")" +
               extra + R"(,"links":[)" + link + "]}]}";
    };
    const std::string shape = R"("shape":{"box":[[0,1],[0,1]]})";
    EXPECT_ERROR(arm(""), "manipulators[0].links: expected a non-empty list of links");
    EXPECT_ERROR(
        arm(R"({"name":"l",)" + shape + R"(,"joint":{"type":"ball","axis":"z","range":[0,1]}})"),
        "manipulators[0].links[0].joint.type: expected \"revolute\", \"continuous\" or "
        "\"prismatic\"");
    EXPECT_ERROR(arm(R"({"name":"l",)" + shape +
                     R"(,"joint":{"type":"revolute","axis":"y","range":[0,1]}})"),
                 "manipulators[0].links[0].joint.axis: a 2-D workspace rotates about z only");
    EXPECT_ERROR(arm(R"({"name":"l",)" + shape +
                     R"(,"next":[1],"joint":{"type":"revolute","axis":"z","range":[0,1]}})"),
                 "manipulators[0].links[0].next: expected a list of 2 coordinates, got 1");
    EXPECT_ERROR(
        arm(R"({"name":"l",)" + shape + R"(,"joint":{"type":"revolute","axis":"z","range":[0,1]}})",
            R"(,"self_collision":"some")"),
        "manipulators[0].self_collision: expected \"all\", \"non_adjacent\" or \"none\"");
    EXPECT_ERROR(
        arm(R"({"name":"l","shape":{"halfspace":{"normal":[1,0],"offset":0}},"joint":{"type":"revolute","axis":"z","range":[0,1]}})"),
        "manipulators[0].links[0].shape: unbounded moving body");
}

TEST(SceneLoader, DegenerateGeometryIsRefusedWithAReason) {
    EXPECT_ERROR(withShape(R"({"hull":[[0,0],[1,1],[2,2]]})"),
                 "nomads[0].shape.hull: degenerate hull: the points are collinear");
    EXPECT_ERROR(withShape(R"({"hull":[[0,0,0],[1,0,0],[0,1,0],[1,1,0]]})", 3),
                 "nomads[0].shape.hull: degenerate hull: the points are coplanar");
    EXPECT_ERROR(withShape(R"({"hull":[[0,0],[1,0]]})"),
                 "nomads[0].shape.hull: expected at least 3 points, got 2");
    EXPECT_ERROR(withShape(R"({"hull":[[0,0],[1,0,0],[0,1]]})"),
                 "nomads[0].shape.hull[1]: expected a list of 2 coordinates, got 3");
    EXPECT_ERROR(withShape(R"({"box":[[0,0],[0,1]]})"),
                 "nomads[0].shape.box[0]: empty box: lo = hi");
    EXPECT_ERROR(withShape(R"({"box":[[0,1],[2,1]]})"),
                 "nomads[0].shape.box[1]: inverted box: lo > hi");
    EXPECT_ERROR(withShape(R"({"box":[[0,1],[0,1]]})", 3),
                 "nomads[0].shape.box: expected 3 intervals [lo, hi] (one per axis), got 2");
    EXPECT_ERROR(withShape(R"({"polygon":[[0,0],[1,1],[1,0],[0,1]]})"),
                 "nomads[0].shape.polygon: self-intersecting polygon: edges 0 and 2 intersect");
    EXPECT_ERROR(withShape(R"({"polygon":[[0,0],[1,0],[1,1],[1,0]]})"),
                 "nomads[0].shape.polygon: self-intersecting polygon");
    EXPECT_ERROR(withShape(R"({"polygon":[[0,0],[1,0],[2,0]]})"),
                 "nomads[0].shape.polygon: degenerate polygon");
    EXPECT_ERROR(withShape(R"({"polygon":[[0,0,0],[1,0,0],[0,1,0]]})", 3),
                 "nomads[0].shape.polygon: polygon is a 2-D shape");
    EXPECT_ERROR(withShape(R"({"ball":{"center":[0,0],"radius":0}})"),
                 "nomads[0].shape.ball.radius: expected a positive radius, got 0");
    EXPECT_ERROR(withShape(R"({"ball":{"center":[0,0],"radius":-1}})"),
                 "nomads[0].shape.ball.radius: expected a positive radius");
    EXPECT_ERROR(withShape(R"({"halfspace":{"normal":[0,0],"offset":1}})"),
                 "nomads[0].shape.halfspace.normal: expected a non-zero normal");
    EXPECT_ERROR(
        withShape(R"({"difference":[{"box":[[0,1],[0,1]]}]})"),
        "nomads[0].shape.difference: expected [a, b] (two shapes: a minus b), got 1 shapes");
    EXPECT_ERROR(withShape(R"({"union":[]})"),
                 "nomads[0].shape.union: expected a non-empty list of shapes");
    EXPECT_ERROR(withShape(R"({"sphere":{}})"),
                 "nomads[0].shape.sphere: unknown shape kind 'sphere'");
    EXPECT_ERROR(withShape(R"({"box":[[0,1],[0,1]],"ball":{}})"),
                 "nomads[0].shape: expected a shape: an object with exactly one of");
    EXPECT_ERROR(
        withShape(
            R"({"transform":{"rotate":[{"axis":"x","angle":1}],"shape":{"box":[[0,1],[0,1]]}}})"),
        "nomads[0].shape.transform.rotate[0].axis: a 2-D workspace rotates about z only");
    EXPECT_ERROR(withShape(R"({"transform":{"translate":[1,2]}})"),
                 "nomads[0].shape.transform: missing required key 'shape'");
    EXPECT_ERROR(withShape(R"({"box":[[0,1e999],[0,1]]})"), "not valid JSON");
}

TEST(SceneLoader, BoundednessIsComputedNotGuessed) {
    // Four halfspaces bounding a square: bounded although no child is.
    EXPECT_NO_THROW(parseScene(withShape(R"({"intersection":[
        {"halfspace":{"normal":[1,0],"offset":-1}},{"halfspace":{"normal":[-1,0],"offset":-1}},
        {"halfspace":{"normal":[0,1],"offset":-1}},{"halfspace":{"normal":[0,-1],"offset":-1}}]})"),
                               "t"));
    // Three of them leave a strip open to -y... no: open towards +y is cut, -y is open.
    EXPECT_ERROR(withShape(R"({"intersection":[
        {"halfspace":{"normal":[1,0],"offset":-1}},{"halfspace":{"normal":[-1,0],"offset":-1}},
        {"halfspace":{"normal":[0,1],"offset":-1}}]})"),
                 "nomads[0].shape: unbounded moving body");
    // A wedge in 3-D bounded in x,y but open along z.
    EXPECT_ERROR(withShape(R"({"intersection":[
        {"halfspace":{"normal":[1,0,0],"offset":-1}},{"halfspace":{"normal":[-1,1,0],"offset":-1}},
        {"halfspace":{"normal":[-1,-1,0],"offset":-1}}]})",
                           3),
                 "unbounded moving body");
    // A halfspace intersected with a ball is bounded; a union with a halfspace is not.
    EXPECT_NO_THROW(parseScene(
        withShape(
            R"({"intersection":[{"halfspace":{"normal":[1,0],"offset":0}},{"ball":{"center":[0,0],"radius":1}}]})"),
        "t"));
    EXPECT_ERROR(
        withShape(
            R"({"union":[{"halfspace":{"normal":[1,0],"offset":0}},{"ball":{"center":[0,0],"radius":1}}]})"),
        "unbounded moving body");
    // A tetrahedron of halfspaces in 3-D, rotated by a transform, stays bounded.
    EXPECT_NO_THROW(parseScene(
        withShape(R"({"transform":{"rotate":[{"axis":"y","angle":0.7}],"shape":{"intersection":[
        {"halfspace":{"normal":[-1,0,0],"offset":0}},{"halfspace":{"normal":[0,-1,0],"offset":0}},
        {"halfspace":{"normal":[0,0,-1],"offset":0}},{"halfspace":{"normal":[1,1,1],"offset":-1}}]}}})",
                  3),
        "t"));
    // Obstacles may be unbounded (they are clipped to the workspace).
    EXPECT_NO_THROW(parseScene(R"({"workspace":{"dims":2,"box":[[0,1],[0,1]]},
        "obstacles":[{"name":"floor","shape":{"halfspace":{"normal":[0,1],"offset":0}}}]})",
                               "t"));
}

TEST(Configuration, ParsesFullAndBareNames) {
    const Scene s = parseScene(kRectangles, "t");
    const Configuration q = parseConfiguration(s, "slider.x=1.5, y=0,theta=-0.25");
    EXPECT_EQ(q.values, (std::vector<double>{1.5, 0, -0.25}));
    EXPECT_EQ(parseConfiguration(s, formatConfiguration(s, q)), q);
    EXPECT_EQ(parseConfiguration(s, "x=1", MissingDofs::UseInitial).values,
              (std::vector<double>{1, 0, 0}));
}

TEST(Configuration, ErrorsNameTheToken) {
    const Scene s = parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "nomads":[{"name":"a","shape":{"box":[[0,1],[0,1]]},"dofs":[{"name":"x","type":"translate","axis":"x","range":[-1,1]}]},
                {"name":"b","shape":{"box":[[0,1],[0,1]]},"dofs":[{"name":"x","type":"translate","axis":"x","range":[-1,1]},
                                                               {"name":"y","type":"translate","axis":"y","range":[-1,1]}]}]})",
                               "t");
    auto err = [&](const std::string& text) {
        try {
            parseConfiguration(s, text);
        } catch (const ConfigError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(err("x=0,b.x=0,y=0"), "ambiguous DOF name 'x' (did you mean a.x or b.x?)");
    EXPECT_EQ(err("a.x=0,b.x=0,z=0"), "unknown DOF 'z' (this scene has: a.x, b.x, b.y)");
    EXPECT_EQ(err("a.x=0,b.x=0,y=0.1.2"),
              "b.y: malformed number '0.1.2' (expected a finite number)");
    EXPECT_EQ(err("a.x=0,b.x=0,y="), "b.y: malformed number '' (expected a finite number)");
    EXPECT_EQ(err("a.x=0,b.x=2,y=0"), "b.x=2 is outside its range [-1, 1]");
    EXPECT_EQ(err("a.x=0,y=0"), "configuration lacks DOF b.x");
    EXPECT_EQ(err("a.x=0,a.x=0"), "DOF a.x is given twice");
    EXPECT_EQ(err("a.x"), "'a.x' is not NAME=VALUE");
    EXPECT_EQ(err("a.x=0,,b.x=0"),
              "empty item in configuration 'a.x=0,,b.x=0' (expected NAME=VALUE, ...)");
    EXPECT_EQ(err("a.x=1,b.x=-1,b.y=+0.5"), "(no error)");
}

TEST(SceneLoader, HostileNestingIsRefusedNotACrash) {
    std::string deep = R"({"box":[[0,1],[0,1]]})";
    for (int i = 0; i < 5000; ++i)
        deep = R"({"union":[)" + deep + "]}";
    EXPECT_ERROR(withShape(deep), "shape nested too deeply");
}
