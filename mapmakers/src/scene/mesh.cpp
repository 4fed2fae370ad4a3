// A mesh shape made ready for every route (mesh.hpp): repair, then per component the exact
// convex pieces or, where the scene allows it, a hull; in 2-D the exact footprint.
#include "orienteer/mapmakers/scene/mesh.hpp"

#include "mesh_cgal.hpp"
#include "mesh_repair.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <sstream>

namespace orienteer::mapmakers {

namespace {

std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// Whether the points span a volume (3-D hulls of flat components have none).
bool spansVolume(const std::vector<Eigen::Vector3d>& pts) {
    if (pts.size() < 4) return false;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts)
        mean += p;
    mean /= double(pts.size());
    Eigen::MatrixXd m(pts.size(), 3);
    for (std::size_t i = 0; i < pts.size(); ++i)
        m.row(static_cast<Eigen::Index>(i)) = (pts[i] - mean).transpose();
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
    return sv[0] > 0 && sv[2] > 1e-9 * sv[0];
}

void build2d(const RawMesh& raw, const Eigen::Vector3d& scale, MeshData& out) {
    std::vector<std::array<Eigen::Vector2d, 3>> projected;
    std::size_t flat = 0;
    for (const auto& t : raw.triangles) {
        std::array<Eigen::Vector2d, 3> q;
        for (int k = 0; k < 3; ++k)
            q[k] = raw.vertices[t[k]].cwiseProduct(scale).head<2>();
        const double area2 =
            (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x();
        if (area2 == 0) {
            ++flat;
            continue;
        }
        const int base = static_cast<int>(out.vertices.size());
        for (const auto& p : q)
            out.vertices.emplace_back(p.x(), p.y(), 0);
        out.triangles.push_back({base, base + 1, base + 2});
        projected.push_back(q);
    }
    if (projected.empty())
        throw MeshError("the footprint has no area (every face is edge-on to the xy plane)");
    const mesh::Footprint fp = mesh::footprint(projected);
    if (fp.pieces.empty()) throw MeshError("the footprint has no area");
    out.pieces = fp.pieces;
    out.report.push_back("footprint: " + std::to_string(projected.size()) +
                         " faces projected along z (" + std::to_string(flat) +
                         " edge-on faces left out), union of " + std::to_string(fp.polygons) +
                         " polygons with " + std::to_string(fp.holes) + " holes, area " +
                         fmt(fp.area) + ", " + std::to_string(fp.pieces.size()) + " convex pieces");
}

void build3d(const RawMesh& raw, const Eigen::Vector3d& scale, MeshDecompose mode, MeshData& out) {
    std::vector<Eigen::Vector3d> scaled;
    scaled.reserve(raw.vertices.size());
    for (const auto& v : raw.vertices)
        scaled.push_back(v.cwiseProduct(scale));
    mesh::Repaired r = mesh::repair(std::move(scaled), raw.triangles);
    out.report = mesh::describe(r.counts);
    if (r.triangles.empty())
        throw MeshError("no faces left after repair (" + std::to_string(r.counts.degenerate) +
                        " degenerate faces dropped): the mesh has no area");
    const std::size_t nc = r.components.size();
    std::vector<std::vector<std::array<int, 3>>> faces(nc);
    for (std::size_t f = 0; f < r.triangles.size(); ++f)
        faces[r.componentOf[f]].push_back(r.triangles[f]);
    Eigen::AlignedBox3d box;
    for (const auto& v : r.vertices)
        box.extend(v);
    const double size = box.sizes().maxCoeff();
    std::size_t exactPieces = 0, convexComponents = 0, hulled = 0, hulledNonConvex = 0, dropped = 0;
    std::vector<std::string> hullNotes;
    out.componentSolid.assign(nc, false);
    for (std::size_t c = 0; c < nc; ++c) {
        mesh::ComponentDefects& d = r.components[c];
        std::string defect = d.describe();
        if (defect.empty() && !(d.volume > 1e-12 * size * size * size)) defect = "no volume";
        if (defect.empty() && mesh::selfIntersects(r.vertices, faces[c]))
            defect = "self-intersecting faces";
        const bool solid = defect.empty();
        out.componentSolid[c] = solid;
        std::vector<Eigen::Vector3d> corners;
        for (const auto& t : faces[c])
            for (int i : t)
                corners.push_back(r.vertices[i]);
        std::sort(corners.begin(), corners.end(), [](const auto& a, const auto& b) {
            return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
        });
        corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
        const std::string name = "component " + std::to_string(c + 1) + " of " +
                                 std::to_string(nc) + " (" + std::to_string(faces[c].size()) +
                                 " faces)";
        if (solid && mesh::isConvexSurface(r.vertices, faces[c])) {
            ++convexComponents;
            out.pieces.push_back(std::move(corners));
            continue;
        }
        if (mode == MeshDecompose::Exact && !solid)
            throw MeshError(name + " bounds no solid: " + defect +
                            " (repair could not close it; \"decompose\": \"auto\" or \"hull\" "
                            "uses its convex hull instead)");
        if (mode == MeshDecompose::Hull || !solid) {
            if (!spansVolume(corners)) {
                ++dropped; // flat: no interior, so it can never overlap anything
                hullNotes.push_back(name + " is flat (" + (defect.empty() ? "no volume" : defect) +
                                    "): left out, it has no interior");
                continue;
            }
            ++hulled;
            ++hulledNonConvex;
            hullNotes.push_back(name + ": convex hull (" +
                                (solid ? std::string("not convex") : "bounds no solid: " + defect) +
                                ")");
            out.pieces.push_back(std::move(corners));
            continue;
        }
        auto pieces = mesh::convexDecomposition3d(r.vertices, faces[c]);
        exactPieces += pieces.size();
        for (auto& p : pieces)
            out.pieces.push_back(std::move(p));
    }
    if (out.pieces.empty())
        throw MeshError("nothing with a volume is left (" + std::to_string(dropped) +
                        " flat components)");
    out.conservative = hulledNonConvex > 0;
    std::ostringstream s;
    s << "solid: " << nc << (nc == 1 ? " component" : " components") << ", " << convexComponents
      << " convex, " << exactPieces << " exact convex pieces of the others, " << hulled
      << " replaced by their convex hull, " << dropped << " flat left out; " << out.pieces.size()
      << " pieces in all";
    out.report.push_back(s.str());
    const std::size_t shown = std::min<std::size_t>(hullNotes.size(), 10);
    for (std::size_t i = 0; i < shown; ++i)
        out.report.push_back(hullNotes[i]);
    if (hullNotes.size() > shown)
        out.report.push_back("... and " + std::to_string(hullNotes.size() - shown) +
                             " more components replaced or left out alike");
    if (out.conservative)
        out.report.push_back("conservative: hulls hold more than the mesh, so maps of this scene "
                             "are conservative, not precise");
    out.vertices = std::move(r.vertices);
    out.triangles = std::move(r.triangles);
    out.componentOf = std::move(r.componentOf);
}

} // namespace

std::shared_ptr<const MeshData> buildMesh(const RawMesh& raw, const std::string& file,
                                          const Eigen::Vector3d& scale, MeshDecompose decompose,
                                          int dims) {
    auto out = std::make_shared<MeshData>();
    out->file = file;
    out->scale = scale;
    out->decompose = decompose;
    if (dims == 2)
        build2d(raw, scale, *out);
    else
        build3d(raw, scale, decompose, *out);
    for (const auto& piece : out->pieces)
        for (const auto& p : piece)
            out->bounds.extend(p);
    return out;
}

} // namespace orienteer::mapmakers
