// Obstacle edits on the scene file's JSON (docs/scene-format.md "Shapes", "Design parameters").
#include "orienteer/mapmakers/io/scene_edit.hpp"

#include "orienteer/mapmakers/io/scene_file.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orienteer::mapmakers {

namespace {

using nlohmann::ordered_json;

ordered_json parseText(const std::string& text) {
    try {
        return ordered_json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw SceneWriteError(std::string("the scene is not valid JSON: ") + e.what());
    }
}

std::string dumpText(const ordered_json& root) {
    return root.dump(2) + "\n";
}

// The JSON of obstacle `i`'s shape ("obstacles[i].shape").
ordered_json& shapeOf(ordered_json& root, std::size_t i) {
    auto obstacles = root.find("obstacles");
    if (obstacles == root.end() || !obstacles->is_array() || i >= obstacles->size())
        throw SceneWriteError("the scene has no obstacles[" + std::to_string(i) + "]");
    ordered_json& o = (*obstacles)[i];
    if (!o.is_object() || !o.contains("shape") || !o["shape"].is_object() || o["shape"].size() != 1)
        throw SceneWriteError("obstacles[" + std::to_string(i) + "].shape is not a shape");
    return o["shape"];
}

// A number of a shape moved by d. An expression "e" (docs/scene-format.md "Design parameters")
// becomes "(e) + d", affine still.
void addTo(ordered_json& v, double d) {
    if (d == 0) return;
    if (v.is_number()) {
        v = v.get<double>() + d;
    } else if (v.is_string()) {
        const std::string magnitude = ordered_json(std::abs(d)).dump();
        v = "(" + v.get<std::string>() + ")" + (d < 0 ? " - " : " + ") + magnitude;
    } else {
        throw SceneWriteError("a shape coordinate is neither a number nor an expression");
    }
}

ordered_json vectorJson(const Eigen::Vector3d& v, int dims) {
    ordered_json a = ordered_json::array();
    for (int k = 0; k < dims; ++k)
        a.push_back(v[k]);
    return a;
}

// `node` placed by Trans(delta): wrapped in a transform (for solids without coordinates).
void wrap(ordered_json& node, const Eigen::Vector3d& delta, int dims) {
    ordered_json t = ordered_json::object();
    t["translate"] = vectorJson(delta, dims);
    t["shape"] = std::move(node);
    node = ordered_json::object();
    node["transform"] = std::move(t);
}

void shift(ordered_json& node, const Eigen::Vector3d& delta, int dims) {
    if (!node.is_object() || node.size() != 1) throw SceneWriteError("not a shape");
    const std::string key = node.begin().key();
    ordered_json& value = node.begin().value();
    if (key == "hull" || key == "polygon") {
        for (ordered_json& p : value)
            for (int k = 0; k < dims; ++k)
                addTo(p.at(k), delta[k]);
    } else if (key == "box") {
        for (int k = 0; k < dims; ++k) {
            addTo(value.at(k).at(0), delta[k]);
            addTo(value.at(k).at(1), delta[k]);
        }
    } else if (key == "ball") {
        for (int k = 0; k < dims; ++k)
            addTo(value.at("center").at(k), delta[k]);
    } else if (key == "halfspace") {
        // n·(p − δ) + d ≤ 0: the offset becomes d − n·δ with the file's (unnormalised) n.
        const ordered_json& n = value.at("normal");
        bool numeric = true;
        double along = 0;
        for (int k = 0; k < dims; ++k) {
            numeric = numeric && n.at(k).is_number();
            if (numeric) along += n.at(k).get<double>() * delta[k];
        }
        if (numeric)
            addTo(value.at("offset"), -along);
        else
            wrap(node, delta, dims);
    } else if (key == "union" || key == "intersection" || key == "difference") {
        for (ordered_json& child : value)
            shift(child, delta, dims);
    } else if (key == "transform") {
        // p ↦ t + R p moved by δ is p ↦ (t + δ) + R p.
        if (!value.contains("translate"))
            value["translate"] = vectorJson(Eigen::Vector3d::Zero(), dims);
        for (int k = 0; k < dims; ++k)
            addTo(value["translate"].at(k), delta[k]);
    } else {
        wrap(node, delta, dims); // mesh
    }
}

void collect(const Shape& s, const Eigen::Isometry3d& pose, std::vector<std::size_t>& path,
             std::vector<ShapeVertex>& out) {
    switch (s.kind) {
    case Shape::Kind::Hull:
    case Shape::Kind::Polygon:
        for (std::size_t i = 0; i < s.points.size(); ++i)
            out.push_back({path, i, pose * s.points[i], pose.linear()});
        break;
    case Shape::Kind::Transform:
        path.push_back(0);
        collect(s.children.at(0), pose * s.transform(), path, out);
        path.pop_back();
        break;
    case Shape::Kind::Union:
    case Shape::Kind::Intersection:
    case Shape::Kind::Difference:
        for (std::size_t c = 0; c < s.children.size(); ++c) {
            path.push_back(c);
            collect(s.children[c], pose, path, out);
            path.pop_back();
        }
        break;
    default:
        break;
    }
}

} // namespace

std::vector<ShapeVertex> obstacleVertices(const Scene& scene, std::size_t obstacle) {
    std::vector<ShapeVertex> out;
    std::vector<std::size_t> path;
    collect(scene.obstacles.at(obstacle).shape, Eigen::Isometry3d::Identity(), path, out);
    return out;
}

std::string translateObstacle(const std::string& sceneJson, int dims, std::size_t obstacle,
                              const Eigen::Vector3d& delta) {
    ordered_json root = parseText(sceneJson);
    try {
        shift(shapeOf(root, obstacle), delta, dims);
    } catch (const nlohmann::json::exception& e) {
        throw SceneWriteError("obstacles[" + std::to_string(obstacle) +
                              "].shape: cannot move it: " + e.what());
    }
    return dumpText(root);
}

std::string moveObstacleVertex(const std::string& sceneJson, int dims, std::size_t obstacle,
                               const ShapeVertex& vertex, const Eigen::Vector3d& delta) {
    ordered_json root = parseText(sceneJson);
    try {
        ordered_json* node = &shapeOf(root, obstacle);
        for (std::size_t c : vertex.path) {
            const std::string key = node->begin().key();
            ordered_json& value = node->begin().value();
            node = key == "transform" ? &value.at("shape") : &value.at(c);
        }
        const std::string key = node->begin().key();
        if (key != "hull" && key != "polygon") throw SceneWriteError("not a hull or polygon");
        // The corner moves by δ in the world: by Rᵀ δ in its node's frame.
        const Eigen::Vector3d local = vertex.toWorld.transpose() * delta;
        ordered_json& p = node->begin().value().at(vertex.point);
        for (int k = 0; k < dims; ++k)
            addTo(p.at(k), local[k]);
    } catch (const nlohmann::json::exception& e) {
        throw SceneWriteError("obstacles[" + std::to_string(obstacle) +
                              "].shape: no such corner: " + e.what());
    }
    return dumpText(root);
}

std::optional<Placement> obstaclePlacement(const std::string& sceneJson, int dims,
                                           std::size_t obstacle) {
    ordered_json root = parseText(sceneJson);
    const ordered_json& shape = shapeOf(root, obstacle);
    Placement placement;
    if (shape.begin().key() != "transform") return placement;
    const ordered_json& t = shape.begin().value();
    if (t.contains("translate"))
        for (int k = 0; k < dims; ++k) {
            if (!t["translate"].at(k).is_number()) return std::nullopt;
            placement.translate[k] = t["translate"][k].get<double>();
        }
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    int last = -1; // the axes so far, when they come in the order x, y, z
    bool inOrder = true;
    if (t.contains("rotate"))
        for (const ordered_json& step : t["rotate"]) {
            if (!step.at("angle").is_number()) return std::nullopt;
            const std::string name = step.at("axis").get<std::string>();
            const Axis axis = name == "x" ? Axis::X : name == "y" ? Axis::Y : Axis::Z;
            const int k = static_cast<int>(axis);
            const double angle = step["angle"].get<double>();
            r = r * axisRotation(axis, angle);
            inOrder = inOrder && k > last;
            last = k;
            if (inOrder) placement.angles[k] = angle; // as the file writes it
        }
    if (inOrder) return placement;
    if (dims == 2) {
        placement.angles.z() = std::atan2(r(1, 0), r(0, 0));
        return placement;
    }
    // The same rotation as R_x(a) R_y(b) R_z(c): r(0, 2) = sin b, b in [−π/2, π/2].
    const double b = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
    placement.angles = {std::atan2(-r(1, 2), r(2, 2)), b, std::atan2(-r(0, 1), r(0, 0))};
    return placement;
}

std::string placeObstacle(const std::string& sceneJson, int dims, std::size_t obstacle,
                          const Placement& placement) {
    ordered_json root = parseText(sceneJson);
    ordered_json& shape = shapeOf(root, obstacle);
    const bool identity = placement.translate.head(dims).isZero(0) && placement.angles.isZero(0);
    if (shape.begin().key() != "transform") {
        if (identity) return dumpText(root);
        wrap(shape, Eigen::Vector3d::Zero(), dims);
    }
    ordered_json& t = shape.begin().value();
    t["translate"] = vectorJson(placement.translate, dims);
    ordered_json rotate = ordered_json::array();
    static const char* kAxes[3] = {"x", "y", "z"};
    for (int k = dims == 2 ? 2 : 0; k < 3; ++k)
        if (placement.angles[k] != 0)
            rotate.push_back({{"axis", kAxes[k]}, {"angle", placement.angles[k]}});
    if (rotate.empty())
        t.erase("rotate");
    else
        t["rotate"] = std::move(rotate);
    return dumpText(root);
}

} // namespace orienteer::mapmakers
