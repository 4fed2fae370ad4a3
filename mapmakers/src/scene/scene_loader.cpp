#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include "orienteer/mapmakers/scene/affine_expression.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/geometry_2d.hpp"
#include "orienteer/mapmakers/scene/mesh.hpp"
#include "orienteer/mapmakers/scene/urdf_reader.hpp"

#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <sstream>

namespace orienteer::mapmakers {

namespace {

using nlohmann::json;

std::string describe(const json& j) {
    std::string s = j.dump();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
}

constexpr long kMaxShapeDepth = 100;

class Loader {
  public:
    /// `fixed`: parameters given a value from outside (designAt()): the file's value is replaced
    /// and the parameter is no dimension of the scene.
    Loader(std::string file, std::map<std::string, double> fixed)
        : file_(std::move(file)), fixed_(std::move(fixed)) {
        baseDir_ = std::filesystem::path(file_).parent_path();
    }

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw SceneError(file_ + ": " + (path.empty() ? std::string("(top level)") : path) + ": " +
                         what);
    }

    // --- primitives -------------------------------------------------------------------------
    void keys(const json& obj, const std::string& path, std::initializer_list<const char*> allowed,
              std::initializer_list<const char*> required) const {
        if (!obj.is_object()) fail(path, "expected an object, got " + describe(obj));
        for (const auto& [key, value] : obj.items()) {
            bool ok = false;
            for (const char* a : allowed)
                ok = ok || key == a;
            if (!ok) {
                std::string list;
                for (const char* a : allowed)
                    list += std::string(list.empty() ? "" : ", ") + a;
                fail(join(path, key), "unknown key '" + key + "' (expected one of: " + list + ")");
            }
        }
        for (const char* r : required)
            if (!obj.contains(r)) fail(path, std::string("missing required key '") + r + "'");
    }

    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }
    static std::string index(const std::string& path, std::size_t i) {
        return path + "[" + std::to_string(i) + "]";
    }

    double number(const json& j, const std::string& path) const {
        if (j.is_string() && shapeDepth_ > 0) return expression(j.get<std::string>(), path);
        if (!j.is_number())
            fail(path, std::string("expected a number") +
                           (shapeDepth_ > 0 ? " or an expression of parameters (string)" : "") +
                           ", got " + describe(j));
        const double v = j.get<double>();
        if (!std::isfinite(v)) fail(path, "expected a finite number");
        return v;
    }

    std::string name(const json& j, const std::string& path) const {
        if (!j.is_string()) fail(path, "expected a name (string), got " + describe(j));
        const std::string s = j.get<std::string>();
        if (s.empty()) fail(path, "expected a non-empty name");
        for (char c : s)
            if (c == '.' || c == ',' || c == '=' || c == '"' ||
                std::isspace(static_cast<unsigned char>(c)) || static_cast<unsigned char>(c) < 32)
                fail(path, "name '" + s + "' may not contain '.', ',', '=', quotes or spaces");
        return s;
    }

    const json& array(const json& j, const std::string& path, const std::string& what) const {
        if (!j.is_array()) fail(path, "expected " + what + ", got " + describe(j));
        return j;
    }

    Eigen::Vector3d vec(const json& j, const std::string& path, int dims) const {
        const std::string what = "a list of " + std::to_string(dims) + " coordinates";
        array(j, path, what);
        if (static_cast<int>(j.size()) != dims)
            fail(path, "expected " + what + ", got " + std::to_string(j.size()));
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        for (int k = 0; k < dims; ++k)
            v[k] = number(j[k], index(path, k));
        return v;
    }

    std::pair<double, double> range(const json& j, const std::string& path) const {
        array(j, path, "[lo, hi]");
        if (j.size() != 2) fail(path, "expected [lo, hi] (2 numbers), got " + describe(j));
        const double lo = number(j[0], index(path, 0)), hi = number(j[1], index(path, 1));
        if (!(lo < hi)) fail(path, "expected [lo, hi] with lo < hi, got " + describe(j));
        return {lo, hi};
    }

    Axis axis(const json& j, const std::string& path, int dims) const {
        if (j == "x") return Axis::X;
        if (j == "y") return Axis::Y;
        if (j == "z" && dims == 3) return Axis::Z;
        if (j == "z") fail(path, "axis 'z' does not exist in a 2-D workspace (expected x or y)");
        fail(path, std::string("expected an axis ") +
                       (dims == 3 ? "\"x\", \"y\" or \"z\"" : "\"x\" or \"y\"") + ", got " +
                       describe(j));
    }

    Axis rotationAxis(const json& j, const std::string& path, int dims) const {
        if (dims == 2) {
            if (j == "z") return Axis::Z;
            fail(path, "a 2-D workspace rotates about z only, got " + describe(j));
        }
        return axis(j, path, 3);
    }

    // --- design parameters (docs/scene-format.md "Design parameters") ------------------------
    // A shape's number given as a string: an affine expression of the parameters, evaluated at
    // the design being loaded (each parameter's value, or the one designAt() fixed).
    double expression(const std::string& text, const std::string& path) const {
        AffineForm f;
        try {
            f = parseAffine(text);
        } catch (const ExpressionError& e) {
            fail(path, e.what());
        }
        for (const auto& [n, a] : f.coef) {
            if (!values_.contains(n)) {
                std::string known;
                for (const auto& [k, v] : values_)
                    known += (known.empty() ? "" : ", ") + k;
                fail(path, "unknown parameter '" + n + "' in \"" + text + "\" (" +
                               (known.empty() ? std::string("the scene has no \"parameters\"")
                                              : "parameters: " + known) +
                               ")");
            }
            used_.insert(n);
        }
        const double v = f.evaluate(values_);
        if (!std::isfinite(v)) fail(path, "\"" + text + "\" is not finite");
        return v;
    }

    void parameters(const json& list, Scene& sc) {
        array(list, "parameters", "a list of {\"name\", \"range\", \"value\"}");
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string p = index("parameters", i);
            const json& o = list[i];
            keys(o, p, {"name", "range", "value"}, {"name", "range"});
            Parameter par;
            par.name = name(o["name"], join(p, "name"));
            if (!std::isalpha(static_cast<unsigned char>(par.name[0])) && par.name[0] != '_')
                fail(join(p, "name"),
                     "a parameter name must start with a letter or '_', got '" + par.name + "'");
            for (char c : par.name)
                if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
                    fail(join(p, "name"), "a parameter name holds letters, digits and '_' only, "
                                          "got '" +
                                              par.name + "'");
            if (values_.contains(par.name))
                fail(join(p, "name"), "duplicate parameter name '" + par.name + "'");
            std::tie(par.lo, par.hi) = range(o["range"], join(p, "range"));
            par.value = std::clamp(0.0, par.lo, par.hi);
            if (o.contains("value")) {
                par.value = number(o["value"], join(p, "value"));
                if (par.value < par.lo || par.value > par.hi)
                    fail(join(p, "value"), "value " + fmt(par.value) + " is outside the range [" +
                                               fmt(par.lo) + ", " + fmt(par.hi) + "]");
            }
            if (auto it = fixed_.find(par.name); it != fixed_.end()) {
                if (it->second < par.lo || it->second > par.hi)
                    fail(join(p, "range"), "the fixed value param." + par.name + "=" +
                                               fmt(it->second) + " is outside the range [" +
                                               fmt(par.lo) + ", " + fmt(par.hi) + "]");
                values_[par.name] = it->second;
                sc.fixedParameters[par.name] = it->second;
            } else {
                values_[par.name] = par.value;
                sc.parameters.push_back(par);
            }
            paths_[par.name] = join(p, "name");
        }
        for (const auto& [n, v] : fixed_)
            if (!values_.contains(n)) fail("parameters", "no parameter '" + n + "' to fix");
    }

    void checkParametersUsed() const {
        for (const auto& [n, path] : paths_)
            if (!used_.contains(n))
                fail(path, "parameter '" + n +
                               "' is used by no shape (expected an expression naming it)");
    }

    // --- shapes -----------------------------------------------------------------------------
    Shape shape(const json& j, const std::string& path, int dims) const {
        ++shapeDepth_;
        struct Leave {
            int& depth;
            ~Leave() { --depth; }
        } leave{shapeDepth_};
        return shapeNode(j, path, dims);
    }

    Shape shapeNode(const json& j, const std::string& path, int dims) const {
        // Every later stage recurses over the tree; a bound keeps hostile files from exhausting
        // the stack.
        if (std::count(path.begin(), path.end(), '.') > kMaxShapeDepth)
            fail(path,
                 "shape nested too deeply (at most " + std::to_string(kMaxShapeDepth) + " levels)");
        if (!j.is_object() || j.size() != 1)
            fail(path, "expected a shape: an object with exactly one of hull, box, polygon, "
                       "halfspace, ball, union, intersection, difference, transform; got " +
                           describe(j));
        // j.begin() (not a structured binding of items().begin(), whose proxy is a temporary).
        const std::string key = j.begin().key();
        const json& value = j.begin().value();
        const std::string p = join(path, key);
        Shape s;
        if (key == "hull") {
            s.kind = Shape::Kind::Hull;
            s.points = points(value, p, dims, dims + 1);
            checkSpanning(s.points, p, dims);
        } else if (key == "box") {
            s.kind = Shape::Kind::Box;
            array(value, p, "one [lo, hi] per axis");
            if (static_cast<int>(value.size()) != dims)
                fail(p, "expected " + std::to_string(dims) +
                            " intervals [lo, hi] (one per axis), got " +
                            std::to_string(value.size()));
            for (int k = 0; k < dims; ++k) {
                const std::string pk = index(p, k);
                array(value[k], pk, "[lo, hi]");
                if (value[k].size() != 2) fail(pk, "expected [lo, hi], got " + describe(value[k]));
                s.lo[k] = number(value[k][0], index(pk, 0));
                s.hi[k] = number(value[k][1], index(pk, 1));
                if (s.lo[k] == s.hi[k]) fail(pk, "empty box: lo = hi (expected lo < hi)");
                if (s.lo[k] > s.hi[k]) fail(pk, "inverted box: lo > hi (expected lo < hi)");
            }
        } else if (key == "polygon") {
            s.kind = Shape::Kind::Polygon;
            if (dims != 2)
                fail(p, "polygon is a 2-D shape; use hull or a union in a 3-D workspace");
            s.points = points(value, p, dims, 3);
            if (const std::string why = simplePolygonProblem(s.points); !why.empty()) fail(p, why);
        } else if (key == "halfspace") {
            s.kind = Shape::Kind::Halfspace;
            keys(value, p, {"normal", "offset"}, {"normal", "offset"});
            const Eigen::Vector3d n = vec(value["normal"], join(p, "normal"), dims);
            const double d = number(value["offset"], join(p, "offset"));
            const double len = n.norm();
            if (!(len > 0) || !std::isfinite(len))
                fail(join(p, "normal"), "expected a non-zero normal");
            s.normal = n / len;
            s.offset = d / len;
        } else if (key == "ball") {
            s.kind = Shape::Kind::Ball;
            keys(value, p, {"center", "radius"}, {"center", "radius"});
            s.center = vec(value["center"], join(p, "center"), dims);
            s.radius = number(value["radius"], join(p, "radius"));
            if (!(s.radius > 0))
                fail(join(p, "radius"),
                     "expected a positive radius, got " + describe(value["radius"]));
        } else if (key == "union" || key == "intersection") {
            s.kind = key == "union" ? Shape::Kind::Union : Shape::Kind::Intersection;
            array(value, p, "a non-empty list of shapes");
            if (value.empty()) fail(p, "expected a non-empty list of shapes");
            for (std::size_t i = 0; i < value.size(); ++i)
                s.children.push_back(shape(value[i], index(p, i), dims));
        } else if (key == "difference") {
            s.kind = Shape::Kind::Difference;
            array(value, p, "[a, b] (two shapes: a minus b)");
            if (value.size() != 2)
                fail(p, "expected [a, b] (two shapes: a minus b), got " +
                            std::to_string(value.size()) + " shapes");
            for (std::size_t i = 0; i < 2; ++i)
                s.children.push_back(shape(value[i], index(p, i), dims));
        } else if (key == "transform") {
            s.kind = Shape::Kind::Transform;
            keys(value, p, {"translate", "rotate", "shape"}, {"shape"});
            if (value.contains("translate"))
                s.translate = vec(value["translate"], join(p, "translate"), dims);
            if (value.contains("rotate")) {
                const std::string pr = join(p, "rotate");
                array(value["rotate"], pr, "a list of {\"axis\", \"angle\"}");
                for (std::size_t i = 0; i < value["rotate"].size(); ++i) {
                    const std::string pi = index(pr, i);
                    const json& r = value["rotate"][i];
                    keys(r, pi, {"axis", "angle"}, {"axis", "angle"});
                    s.rotate.push_back({rotationAxis(r["axis"], join(pi, "axis"), dims),
                                        number(r["angle"], join(pi, "angle"))});
                }
            }
            s.children.push_back(shape(value["shape"], join(p, "shape"), dims));
        } else if (key == "mesh") {
            s.kind = Shape::Kind::Mesh;
            s.mesh = mesh(value, p, dims);
        } else {
            fail(p, "unknown shape kind '" + key +
                        "' (expected hull, box, polygon, halfspace, ball, "
                        "union, intersection, difference, transform or mesh)");
        }
        return s;
    }

    // A mesh file, relative to the scene file; read once per load however often it is named,
    // and repaired and decomposed once per scale and decompose mode (scene/mesh.hpp).
    std::shared_ptr<const MeshData> mesh(const json& j, const std::string& p, int dims) const {
        keys(j, p, {"file", "scale", "decompose"}, {"file"});
        const std::string pf = join(p, "file");
        if (!j["file"].is_string() || j["file"].get<std::string>().empty())
            fail(pf, "expected a mesh file name (non-empty string), got " + describe(j["file"]));
        const std::string file = j["file"].get<std::string>();
        Eigen::Vector3d scale = Eigen::Vector3d::Ones();
        if (j.contains("scale")) {
            const std::string ps = join(p, "scale");
            const json& sj = j["scale"];
            if (sj.is_number()) {
                scale.setConstant(number(sj, ps));
            } else if (sj.is_array() && sj.size() == 3) {
                for (int k = 0; k < 3; ++k)
                    scale[k] = number(sj[k], index(ps, k));
            } else {
                fail(ps, "expected a number or [sx, sy, sz], got " + describe(sj));
            }
            if (!(scale.minCoeff() > 0))
                fail(ps, "expected a positive scale (a mirror would turn the mesh inside out), "
                         "got " +
                             describe(sj));
        }
        MeshDecompose mode = MeshDecompose::Exact;
        if (j.contains("decompose")) {
            const json& d = j["decompose"];
            if (d == "exact")
                mode = MeshDecompose::Exact;
            else if (d == "auto")
                mode = MeshDecompose::Auto;
            else if (d == "hull")
                mode = MeshDecompose::Hull;
            else
                fail(join(p, "decompose"),
                     "expected \"exact\", \"auto\" or \"hull\", got " + describe(d));
        }
        const std::filesystem::path path = std::filesystem::path(file).is_absolute()
                                               ? std::filesystem::path(file)
                                               : baseDir_ / file;
        const std::string resolved = path.lexically_normal().string();
        try {
            auto& raw = rawMeshes_[resolved];
            if (!raw) raw = std::make_shared<const RawMesh>(readMeshFile(resolved));
            std::ostringstream key;
            key.precision(17);
            key << resolved << '|' << scale.transpose() << '|' << static_cast<int>(mode);
            auto& built = builtMeshes_[key.str()];
            if (!built) {
                built = buildMesh(*raw, file, scale, mode, dims);
                for (const auto& line : built->report)
                    notes_.push_back(p + " (" + file + "): " + line);
            }
            return built;
        } catch (const MeshError& e) {
            fail(p, file + ": " + e.what());
        }
    }

    std::vector<Eigen::Vector3d> points(const json& j, const std::string& path, int dims,
                                        std::size_t minCount) const {
        array(j, path, "a list of points");
        if (j.size() < minCount)
            fail(path, "expected at least " + std::to_string(minCount) + " points, got " +
                           std::to_string(j.size()));
        std::vector<Eigen::Vector3d> pts;
        for (std::size_t i = 0; i < j.size(); ++i)
            pts.push_back(vec(j[i], index(path, i), dims));
        return pts;
    }

    void checkSpanning(const std::vector<Eigen::Vector3d>& pts, const std::string& path,
                       int dims) const {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const auto& q : pts)
            mean += q;
        mean /= static_cast<double>(pts.size());
        Eigen::MatrixXd m(pts.size(), dims);
        for (std::size_t i = 0; i < pts.size(); ++i)
            m.row(i) = (pts[i] - mean).head(dims).transpose();
        const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
        if (!(sv[0] > 0) || sv[dims - 1] <= 1e-9 * sv[0])
            fail(
                path,
                dims == 2
                    ? "degenerate hull: the points are collinear (expected points spanning an area)"
                    : "degenerate hull: the points are coplanar (expected points spanning a "
                      "volume)");
    }

    // --- bodies -----------------------------------------------------------------------------
    void checkUnique(const std::string& n, const std::string& path) {
        if (!bodyNames_.insert(n).second) fail(path, "duplicate body name '" + n + "'");
    }

    Dof dof(const json& j, const std::string& path, int dims, const std::string& body) const {
        keys(j, path, {"name", "type", "axis", "range", "periodic", "pivot"},
             {"name", "type", "axis", "range"});
        Dof d;
        d.name = name(j["name"], join(path, "name"));
        d.fullName = body + "." + d.name;
        const json& type = j["type"];
        if (type == "translate") {
            d.type = DofType::Translate;
            d.axis = axis(j["axis"], join(path, "axis"), dims);
        } else if (type == "rotate") {
            d.type = DofType::Rotate;
            d.axis = rotationAxis(j["axis"], join(path, "axis"), dims);
        } else {
            fail(join(path, "type"), "expected \"translate\" or \"rotate\", got " + describe(type));
        }
        std::tie(d.lo, d.hi) = range(j["range"], join(path, "range"));
        // docs/scene-format.md "Periodic DOFs": a rotate DOF spanning a full turn wraps unless
        // the file opts out; asking for wrapping on a shorter range is an error.
        const bool fullTurn = d.type == DofType::Rotate && d.hi - d.lo >= 2 * std::numbers::pi;
        d.periodic = fullTurn;
        if (j.contains("periodic")) {
            const std::string pp = join(path, "periodic");
            if (!j["periodic"].is_boolean())
                fail(pp, "expected true or false, got " + describe(j["periodic"]));
            const bool want = j["periodic"].get<bool>();
            if (want && d.type != DofType::Rotate) fail(pp, "only a rotate DOF can be periodic");
            if (want && !fullTurn)
                fail(pp, "a periodic DOF's range must span a full turn (hi - lo >= 2 pi), got [" +
                             fmt(d.lo) + ", " + fmt(d.hi) + "]");
            d.periodic = want;
        }
        // docs/scene-format.md "Pivots": a rotation about a point of the body's frame.
        if (j.contains("pivot")) {
            const std::string pp = join(path, "pivot");
            if (d.type != DofType::Rotate) fail(pp, "only a rotate DOF turns about a pivot");
            d.pivot = vec(j["pivot"], pp, dims);
        }
        return d;
    }

    std::vector<double> initial(const json* j, const std::string& path,
                                const std::vector<Dof>& dofs, const char* what = "initial") const {
        std::vector<double> values;
        for (const auto& d : dofs)
            values.push_back(std::clamp(0.0, d.lo, d.hi));
        if (!j) return values;
        if (!j->is_object())
            fail(path, "expected an object of DOF name → value, got " + describe(*j));
        for (const auto& item : j->items()) {
            const std::string key = item.key();
            const json& value = item.value();
            const std::string pk = join(path, key);
            auto it =
                std::find_if(dofs.begin(), dofs.end(), [&](const Dof& d) { return d.name == key; });
            if (it == dofs.end()) fail(pk, "unknown DOF '" + key + "' in " + what);
            const double v = number(value, pk);
            if (!it->contains(v))
                fail(pk, std::string(what) + " value " + describe(value) + " outside the range [" +
                             fmt(it->lo) + ", " + fmt(it->hi) + "]");
            values[static_cast<std::size_t>(it - dofs.begin())] = v;
        }
        return values;
    }

    static std::string fmt(double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    }

    void checkBounded(const Shape& s, const std::string& path, int dims) const {
        if (!s.isBounded(dims))
            fail(path, "unbounded moving body: a halfspace not bounded by an intersection "
                       "(moving bodies must be bounded)");
    }

    // --- manipulators (docs/scene-format.md "Manipulators") ------------------------------
    static Dof linkDof(const Manipulator& m, const Link& l) {
        Dof d;
        d.name = l.name;
        d.fullName = m.name + "." + l.name;
        d.type = l.joint.type == JointType::Prismatic ? DofType::Translate : DofType::Rotate;
        const auto coordinate = l.joint.coordinateAxis();
        Eigen::Index nearest = 0;
        l.joint.axis.cwiseAbs().maxCoeff(&nearest);
        d.axis = coordinate ? *coordinate : static_cast<Axis>(nearest);
        d.lo = l.joint.lo;
        d.hi = l.joint.hi;
        d.periodic = l.joint.continuous; // docs/scene-format.md "Periodic DOFs"
        return d;
    }

    // A joint axis: a coordinate axis by name, or (3-D; 2-D prismatic in the plane) a vector,
    // normalised. 2-D revolute joints turn about z only.
    Eigen::Vector3d jointAxis(const json& j, const std::string& path, int dims,
                              bool revolute) const {
        if (j.is_string())
            return axisVector(revolute ? rotationAxis(j, path, dims) : axis(j, path, dims));
        if (dims == 2 && revolute)
            fail(path, "a 2-D workspace rotates about z only, got " + describe(j));
        if (!j.is_array())
            fail(path, std::string("expected an axis (") +
                           (dims == 3 ? "\"x\", \"y\", \"z\"" : "\"x\", \"y\"") +
                           " or a vector of " + std::to_string(dims) + " numbers), got " +
                           describe(j));
        const Eigen::Vector3d v = vec(j, path, dims);
        const double len = v.norm();
        if (!(len > 0) || !std::isfinite(len)) fail(path, "expected a non-zero axis vector");
        return v / len;
    }

    void links(const json& list, const std::string& pl, int dims, Manipulator& m) const {
        array(list, pl, "a non-empty list of links");
        if (list.empty()) fail(pl, "expected a non-empty list of links");
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string pk = index(pl, k);
            const json& l = list[k];
            keys(l, pk, {"name", "shape", "next", "origin", "joint"}, {"name", "shape", "joint"});
            Link link;
            link.name = name(l["name"], join(pk, "name"));
            for (const auto& e : m.links)
                if (e.name == link.name)
                    fail(join(pk, "name"), "duplicate link name '" + link.name + "'");
            link.shape = shape(l["shape"], join(pk, "shape"), dims);
            checkBounded(link.shape, join(pk, "shape"), dims);
            if (l.contains("next")) link.next = vec(l["next"], join(pk, "next"), dims);
            if (l.contains("origin")) {
                const std::string po = join(pk, "origin");
                const json& o = l["origin"];
                keys(o, po, {"translate", "rotate"}, {});
                if (o.contains("translate"))
                    link.originTranslate = vec(o["translate"], join(po, "translate"), dims);
                if (o.contains("rotate"))
                    link.originRotate = rotations(o["rotate"], join(po, "rotate"), dims);
            }
            const std::string pj = join(pk, "joint");
            const json& jt = l["joint"];
            const bool continuous =
                jt.is_object() && jt.contains("type") && jt["type"] == "continuous";
            keys(jt, pj, {"type", "axis", "range"},
                 continuous ? std::initializer_list<const char*>{"type", "axis"}
                            : std::initializer_list<const char*>{"type", "axis", "range"});
            if (jt["type"] == "revolute" || continuous) {
                link.joint.type = JointType::Revolute;
                link.joint.axis = jointAxis(jt["axis"], join(pj, "axis"), dims, true);
            } else if (jt["type"] == "prismatic") {
                link.joint.type = JointType::Prismatic;
                link.joint.axis = jointAxis(jt["axis"], join(pj, "axis"), dims, false);
            } else {
                fail(join(pj, "type"),
                     "expected \"revolute\", \"continuous\" or \"prismatic\", got " +
                         describe(jt["type"]));
            }
            if (continuous) {
                // No limits: one full turn, [−π, π] (docs/scene-format.md).
                if (jt.contains("range"))
                    fail(join(pj, "range"), "a continuous joint has no limits (its range is "
                                            "[-pi, pi]); use a revolute joint for a range");
                link.joint.continuous = true;
                link.joint.lo = -std::numbers::pi;
                link.joint.hi = std::numbers::pi;
            } else {
                std::tie(link.joint.lo, link.joint.hi) = range(jt["range"], join(pj, "range"));
            }
            m.links.push_back(std::move(link));
        }
    }

    std::vector<kernel::AxisRotation<double>> rotations(const json& list, const std::string& pr,
                                                        int dims) const {
        array(list, pr, "a list of {\"axis\", \"angle\"}");
        std::vector<kernel::AxisRotation<double>> out;
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string pi = index(pr, i);
            const json& r = list[i];
            keys(r, pi, {"axis", "angle"}, {"axis", "angle"});
            out.push_back({rotationAxis(r["axis"], join(pi, "axis"), dims),
                           number(r["angle"], join(pi, "angle"))});
        }
        return out;
    }

    // A URDF manipulator: the file is read by urdf_reader.cpp, relative paths against the scene
    // file's folder.
    void urdfLinks(const json& o, const std::string& p, int dims, Manipulator& m) const {
        if (dims != 3) fail(join(p, "urdf"), "a URDF manipulator needs a 3-D workspace");
        if (!o["urdf"].is_string() || o["urdf"].get<std::string>().empty())
            fail(join(p, "urdf"), "expected a file name (string), got " + describe(o["urdf"]));
        UrdfOptions u;
        u.file = relativeToScene(o["urdf"].get<std::string>());
        if (o.contains("package_path")) {
            const std::string pp = join(p, "package_path");
            array(o["package_path"], pp, "a list of folders");
            for (std::size_t i = 0; i < o["package_path"].size(); ++i) {
                const json& d = o["package_path"][i];
                if (!d.is_string() || d.get<std::string>().empty())
                    fail(index(pp, i), "expected a folder (string), got " + describe(d));
                u.packagePath.push_back(relativeToScene(d.get<std::string>()));
            }
        }
        if (o.contains("polygonise")) {
            const json& n = o["polygonise"];
            if (!n.is_number_integer() || n.get<long long>() < 3 || n.get<long long>() > 1024)
                fail(join(p, "polygonise"),
                     "expected a number of sides from 3 to 1024, got " + describe(n));
            u.polygonise = n.get<int>();
        }
        u.where = file_ + ": " + join(p, "urdf");
        u.parseShape = [this](const std::string& text, const std::string& path) {
            return shape(json::parse(text), path, 3);
        };
        m.urdf = u.file;
        m.polygonise = u.polygonise;
        m.links = readUrdfLinks(u);
        for (const Link& l : m.links) {
            try {
                name(l.name, join(p, "urdf"));
            } catch (const SceneError&) {
                fail(join(p, "urdf"), u.file + ": joint or link name '" + l.name +
                                          "' may not contain '.', ',', '=', quotes or spaces");
            }
        }
    }

    std::string relativeToScene(const std::string& file) const {
        const std::filesystem::path f(file);
        if (f.is_absolute()) return file;
        return (std::filesystem::path(file_).parent_path() / f).lexically_normal().string();
    }

    Scene scene(const json& root) {
        keys(root, "",
             {"name", "description", "workspace", "parameters", "obstacles", "nomads",
              "manipulators", "mapmaker"},
             {"workspace"});
        Scene sc;
        if (root.contains("name")) {
            if (!root["name"].is_string() || root["name"].get<std::string>().empty())
                fail("name", "expected a non-empty string, got " + describe(root["name"]));
            sc.name = root["name"].get<std::string>();
        }
        if (root.contains("description") && !root["description"].is_string())
            fail("description", "expected a string");

        const json& ws = root["workspace"];
        keys(ws, "workspace", {"dims", "box"}, {"dims", "box"});
        if (!ws["dims"].is_number_integer() || (ws["dims"] != 2 && ws["dims"] != 3))
            fail("workspace.dims", "expected 2 or 3, got " + describe(ws["dims"]));
        const int dims = sc.dims = ws["dims"].get<int>();
        array(ws["box"], "workspace.box", "one [lo, hi] per axis");
        if (static_cast<int>(ws["box"].size()) != dims)
            fail("workspace.box", "expected " + std::to_string(dims) +
                                      " intervals [lo, hi] (one per axis), got " +
                                      std::to_string(ws["box"].size()));
        for (int k = 0; k < dims; ++k)
            std::tie(sc.boxLo[k], sc.boxHi[k]) = range(ws["box"][k], index("workspace.box", k));

        if (root.contains("parameters")) parameters(root["parameters"], sc);
        if (!fixed_.empty() && !root.contains("parameters"))
            fail("parameters", "the scene has no parameters to fix");
        if (root.contains("obstacles")) {
            array(root["obstacles"], "obstacles", "a list of obstacles");
            for (std::size_t i = 0; i < root["obstacles"].size(); ++i) {
                const std::string p = index("obstacles", i);
                const json& o = root["obstacles"][i];
                keys(o, p, {"name", "shape"}, {"name", "shape"});
                Body b{name(o["name"], join(p, "name")), shape(o["shape"], join(p, "shape"), dims)};
                checkUnique(b.name, join(p, "name"));
                sc.obstacles.push_back(std::move(b));
            }
        }
        if (root.contains("nomads")) {
            array(root["nomads"], "nomads", "a list of nomads");
            for (std::size_t i = 0; i < root["nomads"].size(); ++i) {
                const std::string p = index("nomads", i);
                const json& o = root["nomads"][i];
                keys(o, p, {"name", "shape", "dofs", "initial", "goal"}, {"name", "shape", "dofs"});
                Nomad n;
                n.name = name(o["name"], join(p, "name"));
                checkUnique(n.name, join(p, "name"));
                n.shape = shape(o["shape"], join(p, "shape"), dims);
                checkBounded(n.shape, join(p, "shape"), dims);
                array(o["dofs"], join(p, "dofs"), "a list of DOFs");
                for (std::size_t k = 0; k < o["dofs"].size(); ++k) {
                    const std::string pk = index(join(p, "dofs"), k);
                    Dof d = dof(o["dofs"][k], pk, dims, n.name);
                    for (const auto& e : n.dofs)
                        if (e.name == d.name)
                            fail(join(pk, "name"), "duplicate DOF name '" + d.name + "'");
                    n.dofs.push_back(std::move(d));
                }
                n.initial = initial(o.contains("initial") ? &o["initial"] : nullptr,
                                    join(p, "initial"), n.dofs);
                if (o.contains("goal"))
                    n.goal = initial(&o["goal"], join(p, "goal"), n.dofs, "goal");
                sc.nomads.push_back(std::move(n));
            }
        }
        if (root.contains("manipulators")) {
            array(root["manipulators"], "manipulators", "a list of manipulators");
            for (std::size_t i = 0; i < root["manipulators"].size(); ++i) {
                const std::string p = index("manipulators", i);
                const json& o = root["manipulators"][i];
                const bool urdf = o.is_object() && o.contains("urdf");
                if (urdf)
                    keys(o, p,
                         {"name", "urdf", "base", "package_path", "polygonise", "self_collision",
                          "initial", "goal"},
                         {"name", "urdf"});
                else
                    keys(o, p, {"name", "base", "links", "self_collision", "initial", "goal"},
                         {"name", "links"});
                Manipulator m;
                m.name = name(o["name"], join(p, "name"));
                checkUnique(m.name, join(p, "name"));
                if (o.contains("base")) m.base = vec(o["base"], join(p, "base"), dims);
                if (o.contains("self_collision")) {
                    const json& sc2 = o["self_collision"];
                    if (sc2 == "all")
                        m.selfCollision = SelfCollision::All;
                    else if (sc2 == "non_adjacent")
                        m.selfCollision = SelfCollision::NonAdjacent;
                    else if (sc2 == "none")
                        m.selfCollision = SelfCollision::None;
                    else
                        fail(join(p, "self_collision"),
                             "expected \"all\", \"non_adjacent\" or \"none\", got " +
                                 describe(sc2));
                }
                if (urdf)
                    urdfLinks(o, p, dims, m);
                else
                    links(o["links"], join(p, "links"), dims, m);
                std::vector<Dof> linkDofs;
                for (const Link& l : m.links)
                    if (l.joint.type != JointType::Fixed) linkDofs.push_back(linkDof(m, l));
                m.initial = initial(o.contains("initial") ? &o["initial"] : nullptr,
                                    join(p, "initial"), linkDofs);
                if (o.contains("goal"))
                    m.goal = initial(&o["goal"], join(p, "goal"), linkDofs, "goal");
                sc.manipulators.push_back(std::move(m));
            }
        }
        if (root.contains("mapmaker")) {
            if (!root["mapmaker"].is_object())
                fail("mapmaker",
                     "expected an object of settings, got " + describe(root["mapmaker"]));
            const json& settings = root["mapmaker"];
            keys(settings, "mapmaker", {"method"}, {});
            sc.mapmaker.json = settings.dump();
            if (settings.contains("method")) {
                if (!settings["method"].is_string())
                    fail("mapmaker.method",
                         "expected a method name string, got " + describe(settings["method"]));
                sc.mapmaker.method = settings["method"].get<std::string>();
            }
        }
        for (std::size_t i = 0; i < sc.nomads.size(); ++i)
            for (std::size_t k = 0; k < sc.nomads[i].dofs.size(); ++k) {
                sc.dofs.push_back(sc.nomads[i].dofs[k]);
                sc.dofRefs.push_back({DofRef::Owner::Nomad, i, k});
            }
        for (std::size_t i = 0; i < sc.manipulators.size(); ++i) {
            const auto& m = sc.manipulators[i];
            std::size_t k = 0;
            for (const auto& l : m.links) {
                if (l.joint.type == JointType::Fixed) continue;
                sc.dofs.push_back(linkDof(m, l));
                sc.dofRefs.push_back({DofRef::Owner::Manipulator, i, k++});
            }
        }
        checkParametersUsed();
        for (std::size_t i = 0; i < sc.parameters.size(); ++i) {
            const Parameter& par = sc.parameters[i];
            Dof d;
            d.name = par.name;
            d.fullName = "param." + par.name;
            d.type = DofType::Parameter;
            d.lo = par.lo;
            d.hi = par.hi;
            sc.dofs.push_back(d);
            sc.dofRefs.push_back({DofRef::Owner::Parameter, i, 0});
        }
        sc.notes = notes_;
        return sc;
    }

  private:
    std::string file_;
    std::map<std::string, double> fixed_;
    std::map<std::string, double> values_;     // every parameter's value in this design
    std::map<std::string, std::string> paths_; // parameter → JSON path of its name
    mutable std::set<std::string> used_;       // parameters some shape's expression names
    mutable int shapeDepth_ = 0;               // > 0 while reading a shape
    std::filesystem::path baseDir_;
    std::set<std::string> bodyNames_;
    mutable std::map<std::string, std::shared_ptr<const RawMesh>> rawMeshes_;
    mutable std::map<std::string, std::shared_ptr<const MeshData>> builtMeshes_;
    mutable std::vector<std::string> notes_;
};

std::string fnv1a64(const std::string& s) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : s) {
        h ^= c;
        h *= 0x100000001b3ull;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t byte) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
    return {line, col};
}

// Round-trip text of a parameter value (hash and messages).
std::string formatNumber(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

Scene parseDesign(const std::string& jsonText, const std::string& sourceName,
                  const std::map<std::string, double>& fixed) {
    json root;
    // Duplicate keys would silently keep the last value; refuse them like unknown keys.
    std::vector<std::set<std::string>> seen;
    std::vector<std::string> dupKey;
    auto callback = [&](int, json::parse_event_t event, json& parsed) {
        if (event == json::parse_event_t::object_start) {
            seen.emplace_back();
        } else if (event == json::parse_event_t::object_end) {
            if (!seen.empty()) seen.pop_back();
        } else if (event == json::parse_event_t::key && !seen.empty() && dupKey.empty()) {
            const std::string k = parsed.get<std::string>();
            if (!seen.back().insert(k).second) dupKey.push_back(k);
        }
        return true;
    };
    try {
        root = json::parse(jsonText, callback);
    } catch (const json::parse_error& e) {
        const auto [line, col] = lineColumn(jsonText, e.byte == 0 ? 0 : e.byte - 1);
        std::string what = e.what();
        if (auto pos = what.find("syntax error"); pos != std::string::npos) what = what.substr(pos);
        throw SceneError(sourceName + ":" + std::to_string(line) + ":" + std::to_string(col) +
                         ": not valid JSON: " + what);
    } catch (const json::exception& e) {
        std::string what = e.what();
        if (auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
        throw SceneError(sourceName + ": not valid JSON: " + what);
    }
    if (!dupKey.empty())
        throw SceneError(sourceName + ": duplicate key '" + dupKey.front() +
                         "' (each key may appear once per object)");
    Loader loader(sourceName, fixed);
    Scene scene = loader.scene(root);
    std::string canonical = root.dump();
    // A fixed design is another scene: its maps must not pass for maps of the family.
    for (const auto& [n, v] : scene.fixedParameters)
        canonical += "|param." + n + "=" + formatNumber(v);
    scene.contentHash = fnv1a64(canonical);
    if (!scene.parameters.empty() || !scene.fixedParameters.empty()) scene.sourceText = jsonText;
    if (scene.name.empty()) {
        std::string stem = sourceName;
        if (auto slash = stem.find_last_of('/'); slash != std::string::npos)
            stem = stem.substr(slash + 1);
        if (auto dot = stem.find_last_of('.'); dot != std::string::npos && dot > 0)
            stem = stem.substr(0, dot);
        scene.name = stem.empty() ? "scene" : stem;
    }
    return scene;
}

} // namespace

Scene parseScene(const std::string& jsonText, const std::string& sourceName) {
    Scene scene = parseDesign(jsonText, sourceName, {});
    // A shape valid at the parameters' values may not be at other designs (a box whose lo
    // passes its hi): every shape is affine in the parameters, so the corners of the parameter
    // box bound what the range can do (all of them up to 4 parameters, then each end alone).
    const std::size_t k = scene.parameters.size();
    std::vector<std::map<std::string, double>> corners;
    if (k > 0 && k <= 4) {
        for (std::size_t mask = 0; mask < (std::size_t{1} << k); ++mask) {
            std::map<std::string, double> c;
            for (std::size_t i = 0; i < k; ++i)
                c[scene.parameters[i].name] =
                    mask >> i & 1 ? scene.parameters[i].hi : scene.parameters[i].lo;
            corners.push_back(std::move(c));
        }
    } else {
        for (const Parameter& p : scene.parameters)
            for (double v : {p.lo, p.hi})
                corners.push_back({{p.name, v}});
    }
    for (const auto& c : corners) {
        try {
            parseDesign(jsonText, sourceName, c);
        } catch (const SceneError& e) {
            std::string at;
            for (const auto& [n, v] : c)
                at += (at.empty() ? "" : ",") + ("param." + n + "=" + formatNumber(v));
            throw SceneError(std::string(e.what()) + " (in the design " + at +
                             ", at the ends of the parameter ranges)");
        }
    }
    return scene;
}

Scene designAt(const Scene& scene, const std::map<std::string, double>& fixed) {
    if (fixed.empty()) return scene;
    std::map<std::string, double> all = scene.fixedParameters;
    for (const auto& [n, v] : fixed)
        all[n] = v;
    Scene out = parseDesign(scene.sourceText, scene.path.empty() ? "scene" : scene.path, all);
    out.path = scene.path;
    out.name = scene.name;
    return out;
}

Scene designAt(const Scene& scene, const std::vector<double>& parameterValues) {
    if (parameterValues.size() != scene.parameters.size())
        throw std::invalid_argument(
            "designAt: expected " + std::to_string(scene.parameters.size()) +
            " parameter values, got " + std::to_string(parameterValues.size()));
    std::map<std::string, double> fixed;
    for (std::size_t i = 0; i < parameterValues.size(); ++i)
        fixed[scene.parameters[i].name] = parameterValues[i];
    return designAt(scene, fixed);
}

Scene loadScene(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path + ": cannot open the scene file");
    std::ostringstream buf;
    buf << in.rdbuf();
    if (in.bad()) throw SceneError(path + ": cannot read the scene file");
    Scene scene = parseScene(buf.str(), path);
    scene.path = path;
    return scene;
}

} // namespace orienteer::mapmakers
