// URDF manipulators (urdf_reader.hpp, docs/scene-format.md "URDF manipulators").
#include "orienteer/mapmakers/scene/urdf_reader.hpp"

#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numbers>
#include <set>
#include <sstream>

namespace orienteer::mapmakers {

namespace {

[[noreturn]] void fail(const UrdfOptions& o, const std::string& what) {
    throw SceneError(o.where + ": " + o.file + ": " + what);
}

// urdfdom reports why it refused a file through console_bridge; this collects the messages so
// that the error can say them instead of printing them to the terminal. console_bridge's
// handler is process-wide, hence the lock.
class CollectedLog : public console_bridge::OutputHandler {
  public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
        if (!errors.empty()) errors += "; ";
        errors += text;
    }
    std::string errors;
};

std::mutex& logLock() {
    static std::mutex m;
    return m;
}

urdf::ModelInterfaceSharedPtr parseFile(const UrdfOptions& o) {
    std::ifstream in(o.file, std::ios::binary);
    if (!in) fail(o, "cannot open the URDF file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) fail(o, "cannot read the URDF file");
    CollectedLog log;
    urdf::ModelInterfaceSharedPtr model;
    {
        const std::lock_guard<std::mutex> lock(logLock());
        console_bridge::useOutputHandler(&log);
        try {
            model = urdf::parseURDF(text.str());
        } catch (const std::exception& e) {
            log.errors += (log.errors.empty() ? "" : "; ") + std::string(e.what());
        }
        console_bridge::restorePreviousOutputHandler();
    }
    if (!model)
        fail(o, "not a valid URDF robot description: " +
                    (log.errors.empty() ? std::string("urdfdom refused it") : log.errors));
    return model;
}

// A fixed rigid placement p ↦ t + R_1 … R_k p, kept as axis rotations (Link::originRotate).
struct Placement {
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    std::vector<kernel::AxisRotation<double>> r;

    Eigen::Matrix3d rotation() const {
        Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
        for (const auto& step : r)
            m = m * axisRotation(step.axis, step.angle);
        return m;
    }
    /// this · other
    Placement then(const Placement& other) const {
        Placement out{t + rotation() * other.t, r};
        out.r.insert(out.r.end(), other.r.begin(), other.r.end());
        return out;
    }
    bool isIdentity() const { return t.isZero(0) && r.empty(); }
};

// URDF origin: Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll), fixed-axis roll, pitch, yaw (urdfdom keeps
// it as a quaternion; getRPY gives the angles back).
Placement placementOf(const urdf::Pose& pose) {
    Placement p;
    p.t = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    double roll = 0, pitch = 0, yaw = 0;
    pose.rotation.getRPY(roll, pitch, yaw);
    if (yaw != 0) p.r.push_back({Axis::Z, yaw});
    if (pitch != 0) p.r.push_back({Axis::Y, pitch});
    if (roll != 0) p.r.push_back({Axis::X, roll});
    return p;
}

Shape placed(const Placement& p, Shape s) {
    if (p.isIdentity()) return s;
    Shape t;
    t.kind = Shape::Kind::Transform;
    t.translate = p.t;
    t.rotate = p.r;
    t.children.push_back(std::move(s));
    return t;
}

std::string number(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

Shape geometryShape(const urdf::Geometry& g, const std::string& link, std::size_t index,
                    const UrdfOptions& o) {
    const std::string what = "link '" + link + "' collision " + std::to_string(index);
    auto positive = [&](double v, const char* name) {
        if (!(v > 0) || !std::isfinite(v))
            fail(o, what + ": expected a positive " + name + ", got " + number(v));
    };
    Shape s;
    switch (g.type) {
    case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        const Eigen::Vector3d d(b.dim.x, b.dim.y, b.dim.z);
        for (int k = 0; k < 3; ++k)
            positive(d[k], "box size");
        s.kind = Shape::Kind::Box;
        s.lo = -d / 2;
        s.hi = d / 2;
        return s;
    }
    case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        positive(c.radius, "cylinder radius");
        positive(c.length, "cylinder length");
        s.kind = Shape::Kind::Cylinder;
        s.radius = c.radius;
        s.length = c.length;
        s.sides = o.polygonise;
        return s;
    }
    case urdf::Geometry::SPHERE: {
        const auto& b = static_cast<const urdf::Sphere&>(g);
        positive(b.radius, "sphere radius");
        s.kind = Shape::Kind::Ball;
        s.radius = b.radius;
        s.sides = o.polygonise;
        return s;
    }
    case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        // Absolute, so that the mesh node means the same file wherever the scene loader
        // resolves a relative "file" from.
        const std::string file =
            std::filesystem::absolute(resolveUrdfReference(m.filename, o)).string();
        if (!o.parseShape)
            fail(o, what + ": mesh collision geometry needs the scene loader (" + m.filename + ")");
        // A scene `mesh` node, read by the loader's own shape parser. "auto": robot meshes are
        // often surfaces rather than solids (as OMPL.app's); a component that bounds no solid
        // becomes its convex hull, reported, and the map says it is conservative
        // (docs/scene-format.md "Meshes").
        std::ostringstream json;
        json << "{\"mesh\": {\"file\": \"";
        for (char ch : file) {
            if (ch == '"' || ch == '\\') json << '\\';
            json << ch;
        }
        json << "\", \"scale\": [" << number(m.scale.x) << ", " << number(m.scale.y) << ", "
             << number(m.scale.z) << "], \"decompose\": \"auto\"}}";
        return o.parseShape(json.str(), o.where + "(" + what + ")");
    }
    }
    fail(o, what + ": unknown geometry type");
}

Shape unionOf(std::vector<Shape> parts) {
    if (parts.size() == 1) return std::move(parts.front());
    Shape u; // no parts: a link without collision geometry, the empty set
    u.kind = Shape::Kind::Union;
    u.children = std::move(parts);
    return u;
}

const char* typeName(int type) {
    switch (type) {
    case urdf::Joint::REVOLUTE:
        return "revolute";
    case urdf::Joint::CONTINUOUS:
        return "continuous";
    case urdf::Joint::PRISMATIC:
        return "prismatic";
    case urdf::Joint::FLOATING:
        return "floating";
    case urdf::Joint::PLANAR:
        return "planar";
    case urdf::Joint::FIXED:
        return "fixed";
    default:
        return "unknown";
    }
}

// Whether a branch changes anything: collision geometry or a joint that moves somewhere in it.
// A branch of only fixed, geometry-less frames (a tool flange, a sensor mount) does not, and is
// no reason to refuse a chain.
bool matters(const urdf::Joint& joint, const urdf::ModelInterface& model) {
    if (joint.type != urdf::Joint::FIXED) return true;
    const urdf::LinkConstSharedPtr child = model.getLink(joint.child_link_name);
    if (!child) return false;
    if (!child->collision_array.empty()) return true;
    for (const auto& j : child->child_joints)
        if (matters(*j, model)) return true;
    return false;
}

} // namespace

std::string resolveUrdfReference(const std::string& reference, const UrdfOptions& o) {
    namespace fs = std::filesystem;
    const std::string package = "package://", fileScheme = "file://";
    std::vector<std::string> tried;
    if (reference.rfind(package, 0) == 0) {
        const std::string rest = reference.substr(package.size());
        if (rest.empty() || rest.find('/') == 0)
            fail(o, "'" + reference + "': expected package://NAME/PATH");
        for (const std::string& dir : o.packagePath) {
            const fs::path candidate = fs::path(dir) / rest;
            if (fs::is_regular_file(candidate)) return candidate.lexically_normal().string();
            tried.push_back(candidate.string());
        }
        fail(o, "'" + reference + "' not found" +
                    (tried.empty() ? std::string(": no package_path given to resolve it against")
                                   : " (tried " +
                                         [&] {
                                             std::string list;
                                             for (const auto& t : tried)
                                                 list += (list.empty() ? "" : ", ") + t;
                                             return list;
                                         }() +
                                         ")"));
    }
    std::string path =
        reference.rfind(fileScheme, 0) == 0 ? reference.substr(fileScheme.size()) : reference;
    fs::path p(path);
    if (p.is_relative()) p = fs::path(o.file).parent_path() / p;
    if (!fs::is_regular_file(p))
        fail(o, "'" + reference + "' not found (tried " + p.string() + ")");
    return p.lexically_normal().string();
}

std::vector<Link> readUrdfLinks(const UrdfOptions& o) {
    const urdf::ModelInterfaceSharedPtr model = parseFile(o);
    urdf::LinkConstSharedPtr link = model->getRoot();
    if (!link) fail(o, "the robot has no root link");

    std::vector<Link> out;
    Link current; // the root link: no DOF
    current.name = link->name;
    current.joint.type = JointType::Fixed;
    std::vector<Shape> geometry;
    Placement fixedSince; // from `current`'s frame to the frame of the URDF link being read
    const auto finish = [&] {
        const bool empty = geometry.empty();
        current.shape = unionOf(std::move(geometry));
        geometry.clear();
        // A root without geometry is nothing but the base frame: leave it out.
        if (!(empty && current.joint.type == JointType::Fixed)) out.push_back(std::move(current));
    };
    std::set<std::string> names;
    for (;;) {
        for (std::size_t i = 0; i < link->collision_array.size(); ++i) {
            const urdf::Collision& c = *link->collision_array[i];
            if (!c.geometry)
                fail(o, "link '" + link->name + "' collision " + std::to_string(i) +
                            " has no geometry");
            geometry.push_back(placed(fixedSince.then(placementOf(c.origin)),
                                      geometryShape(*c.geometry, link->name, i, o)));
        }
        std::vector<urdf::JointSharedPtr> next;
        for (const auto& j : link->child_joints)
            if (matters(*j, *model)) next.push_back(j);
        if (next.empty()) break;
        if (next.size() > 1)
            fail(o, "link '" + link->name + "' has two children (joints '" + next[0]->name +
                        "' and '" + next[1]->name + "'): only a chain of links can be read");
        const urdf::Joint& j = *next.front();
        const std::string jw = "joint '" + j.name + "'";
        if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS &&
            j.type != urdf::Joint::PRISMATIC && j.type != urdf::Joint::FIXED)
            fail(o, jw + " is " + typeName(j.type) +
                        ": only revolute, continuous, prismatic and fixed joints can be read");
        if (j.mimic)
            fail(o, jw + " mimics joint '" + j.mimic->joint_name +
                        "': a mimic joint is not an independent DOF and is not supported");
        link = model->getLink(j.child_link_name);
        if (!link) fail(o, jw + ": its child link '" + j.child_link_name + "' does not exist");
        if (j.type == urdf::Joint::FIXED) {
            fixedSince = fixedSince.then(placementOf(j.parent_to_joint_origin_transform));
            continue;
        }
        finish();
        current = Link{};
        current.name = j.name;
        if (!names.insert(j.name).second) fail(o, "two joints are named '" + j.name + "'");
        const Placement origin = fixedSince.then(placementOf(j.parent_to_joint_origin_transform));
        current.originTranslate = origin.t;
        current.originRotate = origin.r;
        fixedSince = Placement{};
        const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
        if (!(axis.norm() > 0) || !axis.allFinite()) fail(o, jw + " has a zero axis");
        current.joint.axis = axis.normalized();
        current.joint.type =
            j.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
        if (j.type == urdf::Joint::CONTINUOUS) {
            current.joint.continuous = true; // no limits: one full turn
            current.joint.lo = -std::numbers::pi;
            current.joint.hi = std::numbers::pi;
        } else {
            if (!j.limits) fail(o, jw + " has no <limit>");
            if (!(j.limits->lower < j.limits->upper))
                fail(o, jw + ": expected limits lower < upper, got " + number(j.limits->lower) +
                            " and " + number(j.limits->upper));
            current.joint.lo = j.limits->lower;
            current.joint.hi = j.limits->upper;
        }
    }
    finish();
    if (out.empty() || (out.size() == 1 && out.front().joint.type == JointType::Fixed))
        fail(o, "the robot has no revolute, continuous or prismatic joint: nothing moves");
    if (out.front().joint.type == JointType::Fixed && names.contains(out.front().name))
        fail(o, "the root link '" + out.front().name + "' has the name of a joint");
    return out;
}

} // namespace orienteer::mapmakers
