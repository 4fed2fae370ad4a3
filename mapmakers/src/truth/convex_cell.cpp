#include "orienteer/mapmakers/truth/convex_cell.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace orienteer::mapmakers::truth {

Plane Plane::moved(const Eigen::Isometry3d& t) const {
    const Eigen::Vector3d n = t.linear() * normal;
    return {n, offset - n.dot(t.translation())};
}

namespace {

double cross2(const Eigen::Vector3d& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// The length scale that relative tolerances refer to: planes far from the origin carry large
// offsets, and their intersection points the matching rounding error.
double scaleOf(const std::vector<Plane>& planes) {
    double s = 1;
    for (const auto& h : planes)
        s = std::max(s, std::abs(h.offset));
    return s;
}

// Smallest extent of the cell along its facet normals; a cell that is thinner than `tol` along
// one of them has no interior worth keeping (in 2-D the least width of a convex polygon is along
// an edge normal, so there this is the least width).
bool thick(const ConvexCell& c, double tol) {
    for (const auto& h : c.planes) {
        double w = 0;
        for (const auto& v : c.vertices)
            w = std::max(w, -h.eval(v));
        if (w <= tol) return false;
    }
    return true;
}

std::optional<ConvexCell> polygonCell(std::vector<Eigen::Vector3d> ring, double tol) {
    if (ring.size() < 3) return std::nullopt;
    ConvexCell c;
    c.vertices = std::move(ring);
    const std::size_t n = c.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d& a = c.vertices[i];
        const Eigen::Vector3d e = c.vertices[(i + 1) % n] - a;
        const Eigen::Vector3d normal = Eigen::Vector3d(e.y(), -e.x(), 0).normalized();
        c.planes.push_back({normal, -normal.dot(a)});
    }
    if (!thick(c, tol)) return std::nullopt;
    return c;
}

FILE* devNull() {
    static FILE* f = std::fopen("/dev/null", "w");
    return f;
}

// 3-D hull by qhull's reentrant C library; "Qt" triangulates non-simplicial facets, whose
// triangles then share the facet's plane exactly.
std::optional<ConvexCell> qhullCell(const std::vector<Eigen::Vector3d>& points, double tol) {
    if (points.size() < 4) return std::nullopt;
    std::vector<coordT> coords;
    coords.reserve(points.size() * 3);
    for (const auto& p : points)
        coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    qhT qhStruct;
    qhT* qh = &qhStruct;
    qh_zero(qh, devNull());
    char options[] = "qhull Qt";
    const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                  options, nullptr, devNull());
    std::optional<ConvexCell> out;
    if (code == 0) {
        ConvexCell c;
        std::vector<int> remap(points.size(), -1);
        vertexT* vertex;
        FORALLvertices {
            const int id = qh_pointid(qh, vertex->point);
            remap[id] = static_cast<int>(c.vertices.size());
            c.vertices.push_back(points[id]);
        }
        std::vector<int> planeOf; // per triangle, index into c.planes
        facetT* facet;
        FORALLfacets {
            const Plane h{{facet->normal[0], facet->normal[1], facet->normal[2]}, facet->offset};
            int k = -1;
            for (std::size_t i = 0; i < c.planes.size() && k < 0; ++i)
                if ((c.planes[i].normal - h.normal).norm() < 1e-12 &&
                    std::abs(c.planes[i].offset - h.offset) < 1e-12 * (1 + std::abs(h.offset)))
                    k = static_cast<int>(i);
            if (k < 0) {
                k = static_cast<int>(c.planes.size());
                c.planes.push_back(h);
            }
            std::array<int, 3> tri{};
            int m = 0;
            vertexT** vertexp;
            FOREACHvertex_(facet->vertices) {
                if (m < 3) tri[m] = remap[qh_pointid(qh, vertex->point)];
                ++m;
            }
            if (m != 3) continue;
            const Eigen::Vector3d& a = c.vertices[tri[0]];
            if ((c.vertices[tri[1]] - a).cross(c.vertices[tri[2]] - a).dot(h.normal) < 0)
                std::swap(tri[1], tri[2]);
            c.triangles.push_back(tri);
            planeOf.push_back(k);
        }
        // An edge is true when its two triangles lie in different planes.
        std::map<std::pair<int, int>, std::vector<int>> sides;
        for (std::size_t t = 0; t < c.triangles.size(); ++t)
            for (int e = 0; e < 3; ++e) {
                const int u = c.triangles[t][e], v = c.triangles[t][(e + 1) % 3];
                sides[{std::min(u, v), std::max(u, v)}].push_back(planeOf[t]);
            }
        for (const auto& [edge, planes] : sides)
            if (planes.size() != 2 || planes[0] != planes[1]) c.edges.push_back(edge);
        if (c.vertices.size() >= 4 && c.planes.size() >= 4 && thick(c, tol)) out = std::move(c);
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    return out;
}

} // namespace

std::vector<Eigen::Vector3d> hull2d(std::vector<Eigen::Vector3d> points) {
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    if (points.size() < 3) return points;
    std::vector<Eigen::Vector3d> hull(2 * points.size());
    std::size_t k = 0;
    for (const auto& p : points) { // lower chain
        while (k >= 2 && cross2(hull[k - 2], hull[k - 1], p) <= 0)
            --k;
        hull[k++] = p;
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) { // upper chain
        while (k >= lower && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0)
            --k;
        hull[k++] = points[i];
    }
    hull.resize(k - 1); // the last point repeats the first
    for (auto& p : hull)
        p.z() = 0;
    return hull;
}

std::optional<ConvexCell> cellFromPoints(const std::vector<Eigen::Vector3d>& points, int dims) {
    double scale = 1;
    for (const auto& p : points)
        scale = std::max(scale, p.head(dims).cwiseAbs().maxCoeff());
    const double tol = 1e-11 * scale;
    if (dims == 2) return polygonCell(hull2d(points), tol);
    return qhullCell(points, tol);
}

std::optional<ConvexCell> cellFromPlanes(const std::vector<Plane>& planes, int dims) {
    const double scale = scaleOf(planes);
    const double tol = 1e-10 * scale;
    auto feasible = [&](const Eigen::Vector3d& p) {
        for (const auto& h : planes)
            if (h.eval(p) > tol) return false;
        return true;
    };
    std::vector<Eigen::Vector3d> corners;
    auto keep = [&](const Eigen::Vector3d& p) {
        if (!feasible(p)) return;
        for (const auto& c : corners)
            if ((c - p).norm() <= 10 * tol) return;
        corners.push_back(p);
    };
    const std::size_t n = planes.size();
    if (dims == 2) {
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j) {
                const Eigen::Vector3d &a = planes[i].normal, &b = planes[j].normal;
                const double det = a.x() * b.y() - a.y() * b.x();
                if (std::abs(det) < 1e-12) continue;
                const double da = -planes[i].offset, db = -planes[j].offset;
                keep({(da * b.y() - db * a.y()) / det, (a.x() * db - b.x() * da) / det, 0});
            }
        return polygonCell(hull2d(corners), 0.1 * tol);
    }
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            const Eigen::Vector3d ij = planes[i].normal.cross(planes[j].normal);
            if (ij.norm() < 1e-12) continue;
            for (std::size_t k = j + 1; k < n; ++k) {
                const Eigen::Vector3d &a = planes[i].normal, &b = planes[j].normal,
                                      &c = planes[k].normal;
                const double det = a.dot(b.cross(c));
                if (std::abs(det) < 1e-12) continue;
                // Cramer's rule for a·p = −d_i, b·p = −d_j, c·p = −d_k.
                keep(-(planes[i].offset * b.cross(c) + planes[j].offset * c.cross(a) +
                       planes[k].offset * ij) /
                     det);
            }
        }
    return qhullCell(corners, 0.1 * tol);
}

std::optional<ConvexCell> erodedCell(const ConvexCell& cell, int dims, double depth) {
    if (cell.isBall) {
        if (cell.radius <= depth) return std::nullopt;
        ConvexCell e = cell;
        e.radius -= depth;
        return e;
    }
    std::vector<Plane> planes = cell.planes;
    for (auto& h : planes)
        h.offset += depth;
    return cellFromPlanes(planes, dims);
}

std::pair<Eigen::Vector3d, double> boundingSphere(const ConvexCell& cell) {
    if (cell.isBall) return {cell.center, cell.radius};
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& v : cell.vertices)
        c += v;
    c /= static_cast<double>(cell.vertices.size());
    double r = 0;
    for (const auto& v : cell.vertices)
        r = std::max(r, (v - c).norm());
    return {c, r};
}

} // namespace orienteer::mapmakers::truth
