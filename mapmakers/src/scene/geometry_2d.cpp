#include "orienteer/mapmakers/scene/geometry_2d.hpp"

#include <algorithm>
#include <cmath>
#include <list>

namespace orienteer::mapmakers {

namespace {

double cross(const Eigen::Vector3d& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool onSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

int sign(double v) {
    return (v > 0) - (v < 0);
}

// Closed segments ab and cd share a point.
bool segmentsMeet(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d) {
    const int d1 = sign(cross(c, d, a)), d2 = sign(cross(c, d, b));
    const int d3 = sign(cross(a, b, c)), d4 = sign(cross(a, b, d));
    if (d1 * d2 < 0 && d3 * d4 < 0) return true;
    return (d1 == 0 && onSegment(a, c, d)) || (d2 == 0 && onSegment(b, c, d)) ||
           (d3 == 0 && onSegment(c, a, b)) || (d4 == 0 && onSegment(d, a, b));
}

// p in the closed triangle abc (counter-clockwise).
bool inTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                const Eigen::Vector3d& c) {
    return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

} // namespace

double signedArea2(const std::vector<Eigen::Vector3d>& polygon) {
    double a = 0;
    for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
        const auto& p = polygon[i];
        const auto& q = polygon[(i + 1) % n];
        a += p.x() * q.y() - q.x() * p.y();
    }
    return a;
}

std::string simplePolygonProblem(const std::vector<Eigen::Vector3d>& poly) {
    const std::size_t n = poly.size();
    if (n < 3) return "degenerate polygon: expected at least 3 vertices";
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
            if (poly[i] == poly[j])
                return "self-intersecting polygon: vertices " + std::to_string(i) + " and " +
                       std::to_string(j) + " coincide (expected a simple polygon)";
    for (std::size_t i = 0; i < n; ++i) {
        const auto& a = poly[i];
        const auto& b = poly[(i + 1) % n];
        const auto& c = poly[(i + 2) % n];
        // Adjacent edges a-b, b-c fold back onto each other.
        if (n > 3 && cross(a, b, c) == 0 && (b - a).dot(c - b) < 0)
            return "self-intersecting polygon: edges " + std::to_string(i) + " and " +
                   std::to_string((i + 1) % n) + " overlap (expected a simple polygon)";
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue; // adjacent through the closing edge
            if (segmentsMeet(a, b, poly[j], poly[(j + 1) % n]))
                return "self-intersecting polygon: edges " + std::to_string(i) + " and " +
                       std::to_string(j) + " intersect (expected a simple polygon)";
        }
    }
    double scale = 0;
    for (const auto& p : poly)
        scale = std::max(scale, p.head<2>().cwiseAbs().maxCoeff());
    if (std::abs(signedArea2(poly)) <= 1e-12 * scale * scale)
        return "degenerate polygon: the vertices are collinear (expected non-zero area)";
    return "";
}

std::vector<Eigen::Vector3d> convexHull2d(std::vector<Eigen::Vector3d> pts) {
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3) return pts;
    std::vector<Eigen::Vector3d> h(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0)
            --k;
        h[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0)
            --k;
        h[k++] = pts[i - 1];
    }
    h.resize(k - 1);
    return h;
}

std::vector<std::vector<Eigen::Vector3d>>
convexDecomposition(const std::vector<Eigen::Vector3d>& input) {
    std::vector<Eigen::Vector3d> poly = input;
    if (signedArea2(poly) < 0) std::reverse(poly.begin(), poly.end());
    const int n = static_cast<int>(poly.size());

    // Ear clipping on vertex indices.
    std::vector<std::vector<int>> pieces;
    std::vector<int> ring(n);
    for (int i = 0; i < n; ++i)
        ring[i] = i;
    while (ring.size() > 3) {
        const int m = static_cast<int>(ring.size());
        bool clipped = false;
        for (int k = 0; k < m && !clipped; ++k) {
            const int ia = ring[(k + m - 1) % m], ib = ring[k], ic = ring[(k + 1) % m];
            const double c = cross(poly[ia], poly[ib], poly[ic]);
            if (c < 0) continue;
            if (c == 0) { // a straight vertex: drop it, no triangle
                ring.erase(ring.begin() + k);
                clipped = true;
                break;
            }
            bool empty = true;
            for (int r : ring) {
                if (r == ia || r == ib || r == ic) continue;
                if (inTriangle(poly[r], poly[ia], poly[ib], poly[ic])) {
                    empty = false;
                    break;
                }
            }
            if (!empty) continue;
            pieces.push_back({ia, ib, ic});
            ring.erase(ring.begin() + k);
            clipped = true;
        }
        if (!clipped) break; // numerically stuck: keep the rest as one piece (hull below)
    }
    if (ring.size() >= 3 && std::abs(signedArea2([&] {
                                std::vector<Eigen::Vector3d> r;
                                for (int i : ring)
                                    r.push_back(poly[i]);
                                return r;
                            }())) > 0)
        pieces.push_back(ring);

    // Hertel–Mehlhorn: merge two pieces across a shared diagonal while the result stays convex.
    auto convex = [&](const std::vector<int>& p) {
        const std::size_t m = p.size();
        for (std::size_t i = 0; i < m; ++i)
            if (cross(poly[p[i]], poly[p[(i + 1) % m]], poly[p[(i + 2) % m]]) < 0) return false;
        return true;
    };
    bool merged = true;
    while (merged) {
        merged = false;
        for (std::size_t a = 0; a < pieces.size() && !merged; ++a) {
            for (std::size_t b = a + 1; b < pieces.size() && !merged; ++b) {
                const auto& A = pieces[a];
                const auto& B = pieces[b];
                for (std::size_t s = 0; s < A.size() && !merged; ++s) {
                    const int i = A[s], j = A[(s + 1) % A.size()];
                    for (std::size_t t = 0; t < B.size(); ++t) {
                        if (B[t] != j || B[(t + 1) % B.size()] != i) continue;
                        std::vector<int> m;
                        for (std::size_t k = 0; k < A.size(); ++k)
                            m.push_back(A[(s + 1 + k) % A.size()]);
                        for (std::size_t k = 2; k < B.size(); ++k)
                            m.push_back(B[(t + k) % B.size()]);
                        if (convex(m)) {
                            pieces[a] = std::move(m);
                            pieces.erase(pieces.begin() + static_cast<long>(b));
                            merged = true;
                        }
                        break;
                    }
                }
            }
        }
    }
    std::vector<std::vector<Eigen::Vector3d>> out;
    for (const auto& p : pieces) {
        std::vector<Eigen::Vector3d> pts;
        for (int i : p)
            pts.push_back(poly[i]);
        pts = convexHull2d(pts);
        if (pts.size() >= 3) out.push_back(std::move(pts));
    }
    return out;
}

} // namespace orienteer::mapmakers
