// URDF manipulators (docs/scene-format.md "URDF manipulators", urdf_reader.hpp): joint types,
// limits, origins and rpy read as URDF means them, fixed joints folded exactly, package://
// resolution, clear errors for bad files, polygonised round solids that contain the true ones,
// and an analytic map of a URDF box arm in agreement with the independent ground truth.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/body_sets.hpp"
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/pose.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/scene/urdf_reader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/mapmakers/truth/map_validation.hpp"
#include "util/sample_budget.hpp"

#include "orienteer/kernel/evaluate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

using namespace orienteer::mapmakers;
namespace fs = std::filesystem;

namespace {

// A folder of its own per test, with the URDF (and any package files) written into it.
class UrdfFiles {
  public:
    explicit UrdfFiles(const std::string& name)
        : dir_(fs::temp_directory_path() / ("orienteer_urdf_" + name)) {
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    ~UrdfFiles() { fs::remove_all(dir_); }
    std::string write(const std::string& relative, const std::string& text) const {
        const fs::path p = dir_ / relative;
        fs::create_directories(p.parent_path());
        std::ofstream(p) << text;
        return p.string();
    }
    // A scene whose arm reads `urdf` (a path relative to the scene's folder).
    Scene scene(const std::string& urdf, const std::string& extra = "") const {
        const std::string scene =
            write("scene.json", R"({"workspace":{"dims":3,"box":[[-4,4],[-4,4],[-4,4]]},
          "obstacles":[{"name":"block","shape":{"box":[[1,2],[-0.5,0.5],[0,3]]}}],
          "manipulators":[{"name":"bot","urdf":")" +
                                    urdf + "\"" + extra + "}]}");
        return loadScene(scene);
    }
    std::string error(const std::string& urdf, const std::string& extra = "") const {
        try {
            scene(urdf, extra);
        } catch (const SceneError& e) {
            return e.what();
        }
        return "(accepted)";
    }
    const fs::path& dir() const { return dir_; }

  private:
    fs::path dir_;
};

void expectHas(const std::string& msg, const std::string& part) {
    EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg << "\nlacks: " << part;
}

std::string robot(const std::string& body) {
    return "<?xml version=\"1.0\"?><robot name=\"r\">" + body + "</robot>";
}

std::string boxLink(const std::string& name, const std::string& size = "0.2 0.2 0.2",
                    const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0") {
    return "<link name=\"" + name + "\"><collision><origin xyz=\"" + xyz + "\" rpy=\"" + rpy +
           "\"/><geometry><box size=\"" + size + "\"/></geometry></collision></link>";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& xyz, const std::string& rpy,
                  const std::string& extra) {
    return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/>" +
           extra + "</joint>";
}

// Fixed-axis roll, pitch, yaw: Rz(yaw) Ry(pitch) Rx(roll), written out.
Eigen::Matrix3d rpy(double r, double p, double y) {
    Eigen::Matrix3d rx, ry, rz;
    rx << 1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r);
    ry << std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p);
    rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
    return rz * ry * rx;
}

// base (box) → j1 revolute about z → l1 → j2 fixed → l2 (box) → j3 prismatic → l3 → j4
// continuous about an oblique axis → l4 (cylinder and sphere).
const std::string kChain = robot(
    boxLink("base", "0.4 0.4 0.2", "0 0 0.1") + boxLink("l1", "0.2 0.2 1", "0 0 0.5") +
    boxLink("l2", "0.1 0.3 0.1", "0.1 0 0", "0.3 0 0") + boxLink("l3", "0.1 0.1 0.6", "0 0 0.3") +
    "<link name=\"l4\"><collision><origin xyz=\"0 0 0.2\"/><geometry><cylinder radius=\"0.1\" "
    "length=\"0.4\"/></geometry></collision><collision><origin xyz=\"0 0 0.5\"/><geometry><sphere "
    "radius=\"0.12\"/></geometry></collision></link>" +
    joint("j1", "revolute", "base", "l1", "0 0 0.2", "0 0 0",
          "<axis xyz=\"0 0 1\"/><limit lower=\"-1.5\" upper=\"2\" effort=\"1\" velocity=\"1\"/>") +
    joint("j2", "fixed", "l1", "l2", "0 0 1", "0.2 -0.3 0.5", "") +
    joint("j3", "prismatic", "l2", "l3", "0.1 0.2 0.3", "0.1 0.4 -0.6",
          "<axis xyz=\"0 0 2\"/><limit lower=\"0\" upper=\"0.5\" effort=\"1\" velocity=\"1\"/>") +
    joint("j4", "continuous", "l3", "l4", "0 0 0.6", "0 0 0", "<axis xyz=\"1 1 0\"/>"));

} // namespace

TEST(UrdfManipulator, JointTypesLimitsOriginsAndRpyAreReadAsUrdfMeansThem) {
    const UrdfFiles f("chain");
    f.write("r.urdf", kChain);
    const Scene s = f.scene("r.urdf");
    const Manipulator& arm = s.manipulators.front();
    ASSERT_EQ(arm.links.size(), 4u); // base (fixed), j1, j3, j4; l2 joined l1
    EXPECT_EQ(arm.links[0].name, "base");
    EXPECT_EQ(arm.links[0].joint.type, JointType::Fixed);
    ASSERT_EQ(s.dofs.size(), 3u);
    EXPECT_EQ(s.dofs[0].fullName, "bot.j1");
    EXPECT_EQ(s.dofs[1].fullName, "bot.j3");
    EXPECT_EQ(s.dofs[2].fullName, "bot.j4");
    EXPECT_EQ(arm.links[1].joint.type, JointType::Revolute);
    EXPECT_DOUBLE_EQ(s.dofs[0].lo, -1.5);
    EXPECT_DOUBLE_EQ(s.dofs[0].hi, 2);
    EXPECT_EQ(arm.links[2].joint.type, JointType::Prismatic);
    EXPECT_EQ(arm.links[2].joint.axis, Eigen::Vector3d::UnitZ()); // (0, 0, 2) normalised
    EXPECT_DOUBLE_EQ(s.dofs[1].hi, 0.5);
    EXPECT_TRUE(arm.links[3].joint.continuous);
    EXPECT_DOUBLE_EQ(s.dofs[2].lo, -std::numbers::pi);
    EXPECT_LT((arm.links[3].joint.axis - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 1e-15);

    // The frames are URDF's: child = parent · Trans(xyz) rpy(r, p, y) · J(q), the fixed joint's
    // origin composed into the next moving joint's.
    const std::vector<double> q{0.7, 0.3, -1.1};
    const auto poses = movingPoses(s, Configuration{q});
    Eigen::Isometry3d f1 = Eigen::Isometry3d::Identity();
    f1.translate(Eigen::Vector3d(0, 0, 0.2));
    f1.rotate(rpy(0, 0, 0.7));
    EXPECT_LT((poses[1].matrix() - f1.matrix()).norm(), 1e-12);
    Eigen::Isometry3d fl2 = f1; // l2, fixed to l1
    fl2.translate(Eigen::Vector3d(0, 0, 1));
    fl2.rotate(rpy(0.2, -0.3, 0.5));
    Eigen::Isometry3d f3 = fl2;
    f3.translate(Eigen::Vector3d(0.1, 0.2, 0.3));
    f3.rotate(rpy(0.1, 0.4, -0.6));
    f3.translate(Eigen::Vector3d(0, 0, 0.3));
    EXPECT_LT((poses[2].matrix() - f3.matrix()).norm(), 1e-12);
    Eigen::Isometry3d f4 = f3;
    f4.translate(Eigen::Vector3d(0, 0, 0.6));
    f4.rotate(Eigen::AngleAxisd(-1.1, Eigen::Vector3d(1, 1, 0).normalized()));
    EXPECT_LT((poses[3].matrix() - f4.matrix()).norm(), 1e-12);

    // l2's box joined l1 where URDF puts it: its centre (0.1, 0, 0) of l2's frame.
    const Eigen::Vector3d centre = fl2 * Eigen::Vector3d(0.1, 0, 0);
    const auto pieces = movingPieces(s, {MovingRef::Owner::Manipulator, 0, 1});
    ASSERT_EQ(pieces.size(), 2u);
    const Eigen::Vector3d local = poses[1].inverse() * centre;
    EXPECT_TRUE(pieces[1].contains(local, 1e-12));
    EXPECT_FALSE(pieces[0].contains(local, 1e-12));
}

TEST(UrdfManipulator, RoundSolidsArePolygonisedToContainTheTrueSolid) {
    const UrdfFiles f("round");
    f.write("r.urdf", kChain);
    const Scene s = f.scene("r.urdf", R"(, "polygonise": 8)");
    EXPECT_EQ(s.manipulators[0].polygonise, 8);
    const MovingRef l4{MovingRef::Owner::Manipulator, 0, 3};
    const Shape& shape = s.movingShape(l4);
    EXPECT_TRUE(shape.hasRoundSolid());
    EXPECT_FALSE(shape.isCurved()); // the analytic mapmaker takes it, polygonised
    const auto pieces = movingPieces(s, l4);
    ASSERT_EQ(pieces.size(), 2u);
    // The omnimodel's set is the exact solid; every point of it lies in a polygonised piece.
    const orienteer::kernel::Set exact = movingSet(s, l4, FrameDims::world());
    const FrameDims w = FrameDims::world();
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-0.3, 0.3), z(-0.1, 0.8);
    int inside = 0, outsideButCovered = 0;
    for (int i = 0; i < 20000; ++i) {
        const Eigen::Vector3d p(u(rng), u(rng), z(rng));
        orienteer::kernel::Point pt;
        for (int k = 0; k < 3; ++k)
            pt.set(w.axes[k], p[k]);
        const bool inCylinder = std::hypot(p.x(), p.y()) <= 0.1 && p.z() >= 0 && p.z() <= 0.4;
        const bool inSphere = (p - Eigen::Vector3d(0, 0, 0.5)).norm() <= 0.12;
        const bool covered = pieces[0].contains(p) || pieces[1].contains(p);
        EXPECT_EQ(orienteer::kernel::evaluate(exact, pt) <= 0, inCylinder || inSphere)
            << p.transpose();
        if (inCylinder || inSphere) {
            ++inside;
            EXPECT_TRUE(covered) << "polygon misses a point of the solid: " << p.transpose();
        } else if (covered) {
            ++outsideButCovered;
        }
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outsideButCovered, 0); // circumscribed: a little more than the solid
}

TEST(UrdfManipulator, PackageUrisResolveAgainstThePackagePathOrSayWhereTheyLooked) {
    const UrdfFiles f("package");
    const std::string mesh = robot(
        "<link name=\"b\"/><link name=\"m\"><collision><geometry><mesh "
        "filename=\"package://parts/meshes/arm.stl\" scale=\"1 1 "
        "1\"/></geometry></collision></link>" +
        joint(
            "j", "revolute", "b", "m", "0 0 0", "0 0 0",
            "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"));
    f.write("r.urdf", mesh);
    // Not found: every place tried is listed.
    std::string e = f.error("r.urdf", R"(, "package_path": ["pkgs", "more"])");
    expectHas(e, "scene.json: manipulators[0].urdf: ");
    expectHas(e, "'package://parts/meshes/arm.stl' not found (tried ");
    expectHas(e, (f.dir() / "pkgs/parts/meshes/arm.stl").string());
    expectHas(e, (f.dir() / "more/parts/meshes/arm.stl").string());
    expectHas(f.error("r.urdf"), "no package_path given to resolve it against");
    // Found in the second folder: resolution succeeds, and the mesh reader reads that file (an
    // empty one here, refused naming it).
    f.write("more/parts/meshes/arm.stl", "solid a\nendsolid a\n");
    e = f.error("r.urdf", R"(, "package_path": ["pkgs", "more"])");
    expectHas(e, "link 'm' collision 0");
    expectHas(e, (f.dir() / "more/parts/meshes/arm.stl").string());
    UrdfOptions o;
    o.file = (f.dir() / "r.urdf").string();
    o.packagePath = {(f.dir() / "pkgs").string(), (f.dir() / "more").string()};
    EXPECT_EQ(resolveUrdfReference("package://parts/meshes/arm.stl", o),
              (f.dir() / "more/parts/meshes/arm.stl").string());
}

TEST(UrdfManipulator, BadUrdfsAreRefusedWithAClearError) {
    const UrdfFiles f("bad");
    const std::string limit =
        "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
    f.write("xml.urdf", "<robot name=\"r\"><link name=\"a\"></robot>");
    expectHas(f.error("xml.urdf"), "xml.urdf: not a valid URDF robot description: ");
    expectHas(f.error("none.urdf"), "none.urdf: cannot open the URDF file");
    f.write("floating.urdf", robot(boxLink("a") + boxLink("b") +
                                   joint("free", "floating", "a", "b", "0 0 0", "0 0 0", "")));
    expectHas(f.error("floating.urdf"), "joint 'free' is floating: only revolute, continuous, "
                                        "prismatic and fixed joints can be read");
    f.write("planar.urdf",
            robot(boxLink("a") + boxLink("b") +
                  joint("slide", "planar", "a", "b", "0 0 0", "0 0 0", "<axis xyz=\"0 0 1\"/>")));
    expectHas(f.error("planar.urdf"), "joint 'slide' is planar");
    f.write("tree.urdf", robot(boxLink("a") + boxLink("b") + boxLink("c") +
                               joint("ab", "revolute", "a", "b", "0 0 0", "0 0 0", limit) +
                               joint("ac", "revolute", "a", "c", "0 0 0", "0 0 0", limit)));
    expectHas(
        f.error("tree.urdf"),
        "link 'a' has two children (joints 'ab' and 'ac'): only a chain of links can be read");
    f.write("mesh.urdf", robot("<link name=\"a\"/><link name=\"b\"><collision><geometry><mesh "
                               "filename=\"meshes/gone.stl\"/></geometry></collision></link>" +
                               joint("j", "revolute", "a", "b", "0 0 0", "0 0 0", limit)));
    expectHas(f.error("mesh.urdf"),
              "'meshes/gone.stl' not found (tried " + (f.dir() / "meshes/gone.stl").string() + ")");
    f.write("still.urdf", robot(boxLink("a") + boxLink("b") +
                                joint("weld", "fixed", "a", "b", "0 0 0", "0 0 0", "")));
    expectHas(f.error("still.urdf"), "nothing moves");
    f.write("ok.urdf", robot(boxLink("a") + boxLink("b") +
                             joint("j", "revolute", "a", "b", "0 0 0", "0 0 0", limit)));
    expectHas(f.error("ok.urdf", R"(, "polygonise": 2)"),
              "manipulators[0].polygonise: expected a number of sides from 3 to 1024");
    expectHas(f.error("ok.urdf", R"(, "links": [])"), "manipulators[0].links: unknown key 'links'");
    expectHas(f.error("ok.urdf", R"(, "initial": {"nope": 1})"),
              "manipulators[0].initial.nope: unknown DOF 'nope'");
    EXPECT_EQ(f.error("ok.urdf", R"(, "initial": {"j": 0.5})"), "(accepted)");
}

TEST(UrdfManipulator, AnalyticMapOfAUrdfBoxArmAgreesWithGroundTruth) {
    const UrdfFiles f("boxarm");
    const std::string limit = "<limit lower=\"-2.5\" upper=\"2.5\" effort=\"1\" velocity=\"1\"/>";
    f.write("arm.urdf", robot(boxLink("base", "0.6 0.6 0.4", "0 0 0.2") +
                              boxLink("upper", "0.3 0.3 2", "0 0 1") +
                              boxLink("fore", "0.25 0.25 1.6", "0 0 0.8") +
                              joint("pan", "revolute", "base", "upper", "0 0 0.4", "0 0 0",
                                    "<axis xyz=\"0 0 1\"/>" + limit) +
                              joint("lift", "revolute", "upper", "fore", "0 0 2", "0.3 0 0.2",
                                    "<axis xyz=\"0 1 0\"/>" + limit)));
    const Scene s = f.scene("arm.urdf");
    const PreciseMap map = PreciseMap::build(s);
    ValidationOptions o;
    o.samples = orienteer::test::sampleBudget(30000);
    o.seed = 9;
    const ValidationReport r = validateMap(s, map, InterferenceChecker(s), o);
    EXPECT_GT(r.prohibited, r.samples / 50);
    EXPECT_LT(r.prohibited, r.samples - r.samples / 50);
    EXPECT_EQ(r.wrong(), 0u);
    EXPECT_LE(r.largestGap, o.band);
    EXPECT_LE(r.disagreements(), r.samples / 1000);
    EXPECT_LE(r.contactAnswers, r.samples / 1000);
}
