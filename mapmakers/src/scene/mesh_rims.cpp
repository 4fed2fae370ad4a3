#include "mesh_rims.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <optional>

namespace orienteer::mapmakers::mesh {

namespace {

// One open boundary loop, in the direction its faces run along it.
struct Rim {
    std::vector<int> loop;
    int component = -1;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero(); ///< unit, Newell's (right-hand rule)
    bool planar = false;
};

// Loops of boundary half-edges; none when a boundary vertex starts two of them (a pinch, whose
// loops are ambiguous).
std::vector<Rim> rims(const std::vector<std::array<int, 3>>& tris,
                      const std::vector<int>& component) {
    std::map<std::pair<int, int>, int> directed; // a → b of some face → that face
    for (std::size_t f = 0; f < tris.size(); ++f)
        for (int k = 0; k < 3; ++k)
            directed[{tris[f][k], tris[f][(k + 1) % 3]}] = static_cast<int>(f);
    std::map<int, std::pair<int, int>> next; // boundary a → (b, face)
    for (const auto& [e, f] : directed) {
        if (directed.count({e.second, e.first})) continue;
        if (!next.emplace(e.first, std::pair{e.second, f}).second) return {};
    }
    std::vector<Rim> out;
    std::map<int, bool> used;
    for (const auto& [start, unused] : next) {
        if (used[start]) continue;
        Rim r;
        r.component = component[next[start].second];
        int a = start;
        while (!used[a]) {
            used[a] = true;
            r.loop.push_back(a);
            auto it = next.find(a);
            if (it == next.end()) return {};
            if (component[it->second.second] != r.component) return {};
            a = it->second.first;
        }
        if (a != start || r.loop.size() < 3) return {};
        out.push_back(std::move(r));
    }
    return out;
}

void shape(Rim& r, const std::vector<Eigen::Vector3d>& v, double eps) {
    const std::size_t n = r.loop.size();
    Eigen::Vector3d newell = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d& p = v[r.loop[i]];
        const Eigen::Vector3d& q = v[r.loop[(i + 1) % n]];
        newell += p.cross(q);
        r.centroid += p;
    }
    r.centroid /= double(n);
    if (!(newell.norm() > 0)) return;
    r.normal = newell.normalized();
    r.planar = true;
    for (int i : r.loop)
        r.planar = r.planar && std::abs(r.normal.dot(v[i] - r.centroid)) <= eps;
}

// Whether p, projected along n, lies inside the rim's polygon (even–odd rule in the plane).
bool holds(const Rim& r, const std::vector<Eigen::Vector3d>& v, const Eigen::Vector3d& p) {
    const Eigen::Vector3d u = r.normal.unitOrthogonal(), w = r.normal.cross(u);
    const Eigen::Vector2d q((p - r.centroid).dot(u), (p - r.centroid).dot(w));
    bool inside = false;
    const std::size_t n = r.loop.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Eigen::Vector3d& a3 = v[r.loop[i]];
        const Eigen::Vector3d& b3 = v[r.loop[j]];
        const Eigen::Vector2d a((a3 - r.centroid).dot(u), (a3 - r.centroid).dot(w));
        const Eigen::Vector2d b((b3 - r.centroid).dot(u), (b3 - r.centroid).dot(w));
        if ((a.y() > q.y()) != (b.y() > q.y()) &&
            q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
            inside = !inside;
    }
    return inside;
}

bool partners(const Rim& a, const Rim& b, const std::vector<Eigen::Vector3d>& v, double eps) {
    if (a.component != b.component || !a.planar || !b.planar) return false;
    // Opposite turns: the two ends of a tube, seen along one axis, run opposite ways.
    if (!(a.normal.dot(b.normal) < -1 + 1e-9)) return false;
    if (!(std::abs(a.normal.dot(b.centroid - a.centroid)) > 10 * eps)) return false;
    return holds(a, v, b.centroid) && holds(b, v, a.centroid);
}

// Cumulative arc length along the loop, 0 at `start`, normalised to 1 once round.
std::vector<double> arcParameters(const std::vector<int>& loop, std::size_t start,
                                  const std::vector<Eigen::Vector3d>& v) {
    const std::size_t n = loop.size();
    std::vector<double> t(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        t[i + 1] = t[i] + (v[loop[(start + i + 1) % n]] - v[loop[(start + i) % n]]).norm();
    for (auto& x : t)
        x /= t[n];
    return t;
}

// The band between a (in its own direction) and c = b reversed. Each triangle runs its loop
// edge against that edge's face (a_{i+1} → a_i, c_k → c_{k+1} = b's edge reversed) and its two
// rungs so that consecutive triangles share each rung in opposite directions.
void band(const Rim& ra, const Rim& rb, const std::vector<Eigen::Vector3d>& v,
          std::vector<std::array<int, 3>>& tris) {
    const std::vector<int>& a = ra.loop;
    std::vector<int> c(rb.loop.rbegin(), rb.loop.rend());
    const std::size_t n = a.size(), m = c.size();
    std::size_t cs = 0;
    for (std::size_t k = 1; k < m; ++k)
        if ((v[c[k]] - v[a[0]]).squaredNorm() < (v[c[cs]] - v[a[0]]).squaredNorm()) cs = k;
    const std::vector<double> ta = arcParameters(a, 0, v), tc = arcParameters(c, cs, v);
    std::size_t i = 0, k = 0;
    while (i < n || k < m) {
        const int ai = a[i % n], ck = c[(cs + k) % m];
        const bool advanceA = k == m || (i < n && ta[i + 1] <= tc[k + 1]);
        if (advanceA) {
            tris.push_back({ai, ck, a[(i + 1) % n]});
            ++i;
        } else {
            tris.push_back({ai, ck, c[(cs + k + 1) % m]});
            ++k;
        }
    }
}

} // namespace

std::size_t bridgeRims(const std::vector<Eigen::Vector3d>& v, std::vector<std::array<int, 3>>& tris,
                       const std::vector<int>& component, double eps) {
    std::vector<Rim> open = rims(tris, component);
    for (auto& r : open)
        shape(r, v, eps);
    std::vector<std::optional<std::size_t>> partner(open.size());
    std::vector<int> candidates(open.size(), 0);
    for (std::size_t i = 0; i < open.size(); ++i)
        for (std::size_t j = 0; j < open.size(); ++j)
            if (i != j && partners(open[i], open[j], v, eps)) {
                ++candidates[i];
                partner[i] = j;
            }
    std::size_t bridged = 0;
    for (std::size_t i = 0; i < open.size(); ++i) {
        if (candidates[i] != 1) continue;
        const std::size_t j = *partner[i];
        if (j < i || candidates[j] != 1 || partner[j] != i) continue;
        band(open[i], open[j], v, tris);
        ++bridged;
    }
    return bridged;
}

} // namespace orienteer::mapmakers::mesh
