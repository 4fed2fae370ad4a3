// Capping planar holes (docs/scene-format.md "Meshes", repair step 5): a closed loop of boundary
// edges whose corners lie in one plane is the rim of a missing flat face (an open box, a floor
// slab without its underside). Filling it with its polygon closes the surface; the cap only adds
// material, so the solid it bounds holds the original surface. Loops that are not planar, not
// simple, or that share a corner with another loop are left open for the solid test to judge.
#include "mesh_repair.hpp"

#include <cmath>
#include <map>

namespace orienteer::mapmakers::mesh {

namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
    const double d1 = cross2(a, b, c), d2 = cross2(a, b, d), d3 = cross2(c, d, a),
                 d4 = cross2(c, d, b);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        return true;
    auto onSegment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                        const Eigen::Vector2d& r) { // r on pq, given collinear
        return r.x() >= std::min(p.x(), q.x()) && r.x() <= std::max(p.x(), q.x()) &&
               r.y() >= std::min(p.y(), q.y()) && r.y() <= std::max(p.y(), q.y());
    };
    return (d1 == 0 && onSegment(a, b, c)) || (d2 == 0 && onSegment(a, b, d)) ||
           (d3 == 0 && onSegment(c, d, a)) || (d4 == 0 && onSegment(c, d, b));
}

// Whether the closed polygon has no two non-adjacent edges that meet (O(n²); loops are short).
bool simplePolygon(const std::vector<Eigen::Vector2d>& p) {
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue; // adjacent across the closing edge
            if (segmentsCross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return false;
        }
    return true;
}

// Ear clipping of a simple polygon, counter-clockwise when `ccw`, else clockwise. Every
// triangle keeps the polygon's cyclic order of its corners. Empty when no ear can be found.
std::vector<std::array<int, 3>> earClip(const std::vector<Eigen::Vector2d>& p, bool ccw) {
    const double s = ccw ? 1 : -1;
    std::vector<int> left(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        left[i] = static_cast<int>(i);
    std::vector<std::array<int, 3>> out;
    while (left.size() > 3) {
        const std::size_t n = left.size();
        bool clipped = false;
        for (std::size_t k = 0; k < n && !clipped; ++k) {
            const int a = left[(k + n - 1) % n], b = left[k], c = left[(k + 1) % n];
            if (!(s * cross2(p[a], p[b], p[c]) > 0)) continue; // reflex or flat corner
            bool empty = true;
            for (int o : left) {
                if (o == a || o == b || o == c) continue;
                if (s * cross2(p[a], p[b], p[o]) >= 0 && s * cross2(p[b], p[c], p[o]) >= 0 &&
                    s * cross2(p[c], p[a], p[o]) >= 0) {
                    empty = false;
                    break;
                }
            }
            if (!empty) continue;
            out.push_back({a, b, c});
            left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
            clipped = true;
        }
        if (!clipped) return {};
    }
    if (!(s * cross2(p[left[0]], p[left[1]], p[left[2]]) > 0)) return {};
    out.push_back({left[0], left[1], left[2]});
    return out;
}

int faceDirection(const std::array<int, 3>& t, int a, int b) {
    for (int k = 0; k < 3; ++k) {
        if (t[k] == a && t[(k + 1) % 3] == b) return 1;
        if (t[k] == b && t[(k + 1) % 3] == a) return -1;
    }
    return 0;
}

} // namespace

CapResult capPlanarHoles(const std::vector<Eigen::Vector3d>& v,
                         std::vector<std::array<int, 3>>& tris, double eps) {
    CapResult result;
    std::map<std::pair<int, int>, std::vector<int>> edges;
    for (std::size_t f = 0; f < tris.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int a = tris[f][k], b = tris[f][(k + 1) % 3];
            edges[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(f));
        }
    std::map<int, std::vector<int>> rim; // vertex → its boundary neighbours
    std::map<std::pair<int, int>, int> faceOf;
    for (const auto& [e, faces] : edges)
        if (faces.size() == 1) {
            rim[e.first].push_back(e.second);
            rim[e.second].push_back(e.first);
            faceOf[e] = faces.front();
        }
    std::map<int, char> seen;
    std::vector<std::array<int, 3>> caps;
    for (const auto& [start, next] : rim) {
        if (seen[start]) continue;
        // Walk the loop through `start`; a corner of more than two boundary edges (two loops
        // touching) makes the walk ambiguous, and that loop is left open.
        std::vector<int> loop{start};
        seen[start] = 1;
        bool closed = false, ambiguous = next.size() != 2;
        int prev = start, at = next.front();
        while (!ambiguous) {
            if (at == start) {
                closed = true;
                break;
            }
            if (seen[at] || rim[at].size() != 2) {
                ambiguous = true;
                break;
            }
            seen[at] = 1;
            loop.push_back(at);
            const auto& nb = rim[at];
            const int step = nb[0] == prev ? nb[1] : nb[0];
            prev = at;
            at = step;
        }
        ++result.loops;
        if (!closed || loop.size() < 3) continue;
        // Newell's normal, then the largest distance of a corner from the mean plane.
        Eigen::Vector3d normal = Eigen::Vector3d::Zero(), mean = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const Eigen::Vector3d& p = v[loop[i]];
            const Eigen::Vector3d& q = v[loop[(i + 1) % loop.size()]];
            normal += Eigen::Vector3d((p.y() - q.y()) * (p.z() + q.z()),
                                      (p.z() - q.z()) * (p.x() + q.x()),
                                      (p.x() - q.x()) * (p.y() + q.y()));
            mean += p;
        }
        mean /= double(loop.size());
        if (!(normal.norm() > 0)) continue;
        const Eigen::Vector3d unit = normal.normalized();
        double off = 0;
        for (int i : loop)
            off = std::max(off, std::abs(unit.dot(v[i] - mean)));
        if (off > eps) continue;
        int drop = 0;
        unit.cwiseAbs().maxCoeff(&drop);
        const int u = (drop + 1) % 3, w = (drop + 2) % 3;
        std::vector<Eigen::Vector2d> flat;
        for (int i : loop)
            flat.emplace_back(v[i][u], v[i][w]);
        if (!simplePolygon(flat)) continue;
        const auto ears = earClip(flat, unit[drop] > 0);
        if (ears.empty()) continue;
        // The cap runs its loop edge against the face across it: the two then agree.
        const bool reverse =
            faceDirection(tris[faceOf.at({std::min(loop[0], loop[1]), std::max(loop[0], loop[1])})],
                          loop[0], loop[1]) > 0;
        for (const auto& e : ears) {
            std::array<int, 3> t{loop[e[0]], loop[e[1]], loop[e[2]]};
            if (reverse) std::swap(t[1], t[2]);
            caps.push_back(t);
        }
        ++result.capped;
        result.capEdges += loop.size();
    }
    tris.insert(tris.end(), caps.begin(), caps.end());
    return result;
}

} // namespace orienteer::mapmakers::mesh
