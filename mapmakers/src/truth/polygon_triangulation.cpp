#include "orienteer/mapmakers/truth/polygon_triangulation.hpp"

#include <algorithm>
#include <stdexcept>

namespace orienteer::mapmakers::truth {

namespace {

double cross2(const Eigen::Vector3d& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// p in the closed counter-clockwise triangle abc.
bool inClosedTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c) {
    return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

bool convexRing(const std::vector<Eigen::Vector3d>& pts, const std::vector<int>& ring) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i)
        if (cross2(pts[ring[i]], pts[ring[(i + 1) % n]], pts[ring[(i + 2) % n]]) < 0) return false;
    return true;
}

// The ring of p and q joined across their shared edge, when they share one (p has u→v, q has
// v→u); empty otherwise.
std::vector<int> joined(const std::vector<int>& p, const std::vector<int>& q) {
    const std::size_t np = p.size(), nq = q.size();
    for (std::size_t i = 0; i < np; ++i) {
        const int u = p[i], v = p[(i + 1) % np];
        for (std::size_t j = 0; j < nq; ++j) {
            if (q[j] != v || q[(j + 1) % nq] != u) continue;
            std::vector<int> ring;
            for (std::size_t k = 1; k <= np; ++k) // v … u along p
                ring.push_back(p[(i + k) % np]);
            for (std::size_t k = 2; k < nq; ++k) // after u, before v along q
                ring.push_back(q[(j + k) % nq]);
            return ring;
        }
    }
    return {};
}

} // namespace

double signedArea2(const std::vector<Eigen::Vector3d>& polygon) {
    double a = 0;
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d &p = polygon[i], &q = polygon[(i + 1) % n];
        a += p.x() * q.y() - q.x() * p.y();
    }
    return a;
}

std::vector<std::array<int, 3>> earClip(const std::vector<Eigen::Vector3d>& polygon) {
    std::vector<int> ring(polygon.size());
    for (std::size_t i = 0; i < ring.size(); ++i)
        ring[i] = static_cast<int>(i);
    if (signedArea2(polygon) < 0) std::reverse(ring.begin(), ring.end());
    std::vector<std::array<int, 3>> out;
    auto at = [&](std::size_t k) -> const Eigen::Vector3d& { return polygon[ring[k]]; };
    while (ring.size() >= 3) {
        const std::size_t m = ring.size();
        bool clipped = false;
        for (std::size_t k = 0; k < m && !clipped; ++k) {
            const std::size_t prev = (k + m - 1) % m, next = (k + 1) % m;
            const double turn = cross2(at(prev), at(k), at(next));
            // Straight within rounding (e.g. a midpoint of an edge): no triangle, just drop it.
            const double straight = 1e-12 * (at(prev) - at(k)).norm() * (at(next) - at(k)).norm();
            if (turn < -straight) continue; // reflex corner
            if (turn <= straight) {
                ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
                clipped = true;
                break;
            }
            // An ear when no other corner lies in the closed triangle (a corner on the diagonal
            // would make the cut leave the polygon).
            bool ear = true;
            for (std::size_t j = 0; j < m && ear; ++j) {
                if (j == prev || j == k || j == next) continue;
                const Eigen::Vector3d& p = at(j);
                if (p == at(prev) || p == at(k) || p == at(next)) continue;
                ear = !inClosedTriangle(p, at(prev), at(k), at(next));
            }
            if (!ear) continue;
            out.push_back({ring[prev], ring[k], ring[next]});
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
            clipped = true;
        }
        if (ring.size() < 3) break;
        if (!clipped)
            throw std::invalid_argument("polygon has no ear (it is not simple): " +
                                        std::to_string(ring.size()) + " corners left");
    }
    return out;
}

std::vector<std::vector<int>> convexPolygonPieces(const std::vector<Eigen::Vector3d>& polygon) {
    std::vector<std::vector<int>> pieces;
    for (const auto& t : earClip(polygon))
        pieces.push_back({t[0], t[1], t[2]});
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t a = 0; a < pieces.size() && !merged; ++a)
            for (std::size_t b = a + 1; b < pieces.size() && !merged; ++b) {
                std::vector<int> ring = joined(pieces[a], pieces[b]);
                if (ring.empty() || !convexRing(polygon, ring)) continue;
                pieces[a] = std::move(ring);
                pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(b));
                merged = true;
            }
    }
    return pieces;
}

} // namespace orienteer::mapmakers::truth
