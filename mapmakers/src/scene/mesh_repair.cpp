#include "mesh_repair.hpp"

#include "mesh_rims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <queue>
#include <unordered_map>

namespace orienteer::mapmakers::mesh {

namespace {

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int i) {
        while (parent[i] != i)
            i = parent[i] = parent[parent[i]];
        return i;
    }
    void unite(int a, int b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
};

// A uniform grid of points, cell side `cell`, keys relative to `origin` so that they stay small.
class PointGrid {
  public:
    PointGrid(const Eigen::Vector3d& origin, double cell) : origin_(origin), cell_(cell) {}
    std::array<std::int64_t, 3> key(const Eigen::Vector3d& p) const {
        std::array<std::int64_t, 3> k{};
        for (int i = 0; i < 3; ++i)
            k[i] = static_cast<std::int64_t>(std::floor((p[i] - origin_[i]) / cell_));
        return k;
    }
    void insert(const Eigen::Vector3d& p, int id) { cells_[hash(key(p))].push_back(id); }
    /// Ids in the cells that a box [lo, hi] touches (a superset of the points in it).
    template <typename F>
    void visit(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, F f) const {
        const auto a = key(lo), b = key(hi);
        for (auto x = a[0]; x <= b[0]; ++x)
            for (auto y = a[1]; y <= b[1]; ++y)
                for (auto z = a[2]; z <= b[2]; ++z) {
                    auto it = cells_.find(hash({x, y, z}));
                    if (it == cells_.end()) continue;
                    for (int id : it->second)
                        f(id);
                }
    }

  private:
    static std::uint64_t hash(const std::array<std::int64_t, 3>& k) {
        std::uint64_t h = 1469598103934665603ull;
        for (auto v : k)
            h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
        return h;
    }
    Eigen::Vector3d origin_;
    double cell_;
    std::unordered_map<std::uint64_t, std::vector<int>> cells_; // hash collisions only add ids
};

using Edge = std::pair<int, int>; // undirected: first < second

Edge undirected(int a, int b) {
    return a < b ? Edge{a, b} : Edge{b, a};
}

// Faces of each undirected edge.
std::map<Edge, std::vector<int>> edgeFaces(const std::vector<std::array<int, 3>>& tris) {
    std::map<Edge, std::vector<int>> out;
    for (std::size_t f = 0; f < tris.size(); ++f)
        for (int k = 0; k < 3; ++k)
            out[undirected(tris[f][k], tris[f][(k + 1) % 3])].push_back(static_cast<int>(f));
    return out;
}

// +1 when face f runs a → b, −1 when b → a, 0 when the edge is not f's.
int direction(const std::array<int, 3>& t, int a, int b) {
    for (int k = 0; k < 3; ++k) {
        if (t[k] == a && t[(k + 1) % 3] == b) return 1;
        if (t[k] == b && t[(k + 1) % 3] == a) return -1;
    }
    return 0;
}

void flip(std::array<int, 3>& t) {
    std::swap(t[1], t[2]);
}

// Splits each face along the boundary edges that other vertices lie on; returns the splits.
std::size_t splitTJunctions(const std::vector<Eigen::Vector3d>& v,
                            std::vector<std::array<int, 3>>& tris, double eps) {
    std::size_t splits = 0;
    for (int pass = 0; pass < 8; ++pass) {
        const auto edges = edgeFaces(tris);
        std::vector<Edge> boundary;
        double lengthSum = 0;
        for (const auto& [e, faces] : edges)
            if (faces.size() == 1) {
                boundary.push_back(e);
                lengthSum += (v[e.first] - v[e.second]).norm();
            }
        if (boundary.empty()) break;
        std::vector<int> corners;
        for (const auto& e : boundary)
            corners.insert(corners.end(), {e.first, e.second});
        std::sort(corners.begin(), corners.end());
        corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
        const double cell = std::max(lengthSum / double(boundary.size()), 4 * eps);
        PointGrid grid(v[corners.front()], cell);
        for (int c : corners)
            grid.insert(v[c], c);
        std::vector<char> touched(tris.size(), 0);
        std::vector<std::array<int, 3>> added;
        std::size_t passSplits = 0;
        for (const auto& e : boundary) {
            const int f = edges.at(e).front();
            if (touched[f]) continue; // one edge a face a pass; the next pass takes the rest
            const Eigen::Vector3d a = v[e.first], b = v[e.second];
            const Eigen::Vector3d ab = b - a;
            const double len2 = ab.squaredNorm();
            if (!(len2 > 0)) continue;
            std::vector<std::pair<double, int>> on;
            grid.visit(a.cwiseMin(b).array() - eps, a.cwiseMax(b).array() + eps, [&](int id) {
                if (id == e.first || id == e.second) return;
                const double t = (v[id] - a).dot(ab) / len2;
                if (t <= 0 || t >= 1) return;
                if ((a + t * ab - v[id]).norm() > eps) return;
                on.emplace_back(t, id);
            });
            if (on.empty()) continue;
            std::sort(on.begin(), on.end());
            on.erase(std::unique(on.begin(), on.end(),
                                 [](const auto& x, const auto& y) { return x.second == y.second; }),
                     on.end());
            std::array<int, 3> t = tris[f];
            int from = e.first, to = e.second;
            if (direction(t, from, to) < 0) {
                std::swap(from, to);
                std::reverse(on.begin(), on.end());
            }
            int apex = t[0] + t[1] + t[2] - from - to;
            std::vector<int> chain{from};
            for (const auto& [_, id] : on)
                chain.push_back(id);
            chain.push_back(to);
            tris[f] = {chain[0], chain[1], apex};
            for (std::size_t i = 1; i + 1 < chain.size(); ++i)
                added.push_back({chain[i], chain[i + 1], apex});
            touched[f] = 1;
            passSplits += on.size();
        }
        tris.insert(tris.end(), added.begin(), added.end());
        splits += passSplits;
        if (passSplits == 0) break;
    }
    return splits;
}

} // namespace

std::string ComponentDefects::describe() const {
    std::string s;
    auto add = [&s](std::size_t n, const char* what) {
        if (n == 0) return;
        s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + what;
    };
    add(boundaryEdges, "boundary edges");
    add(nonManifoldEdges, "non-manifold edges");
    add(inconsistentEdges, "inconsistently oriented edges");
    return s;
}

Repaired repair(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles) {
    Repaired out;
    RepairCounts& counts = out.counts;
    Eigen::AlignedBox3d box;
    for (const auto& p : vertices)
        box.extend(p);
    const double size = vertices.empty() ? 0 : box.sizes().maxCoeff();
    const double eps = 1e-9 * size;

    // Weld: every vertex joins the first one within eps of it.
    std::vector<int> remap(vertices.size());
    {
        UnionFind uf(vertices.size());
        if (eps > 0) {
            PointGrid grid(box.min(), 2 * eps);
            for (std::size_t i = 0; i < vertices.size(); ++i) {
                const Eigen::Vector3d& p = vertices[i];
                grid.visit(p.array() - eps, p.array() + eps, [&](int j) {
                    if ((vertices[j] - p).norm() <= eps) uf.unite(static_cast<int>(i), j);
                });
                grid.insert(p, static_cast<int>(i));
            }
        }
        std::vector<int> newIndex(vertices.size(), -1);
        for (std::size_t i = 0; i < vertices.size(); ++i) {
            const int root = uf.find(static_cast<int>(i));
            if (newIndex[root] < 0) {
                newIndex[root] = static_cast<int>(out.vertices.size());
                out.vertices.push_back(vertices[root]);
            }
            remap[i] = newIndex[root];
        }
        counts.welded = vertices.size() - out.vertices.size();
    }
    const auto& v = out.vertices;

    // Degenerate faces: a repeated corner, or a height below eps (a sliver of no area).
    std::vector<std::array<int, 3>> tris;
    for (auto t : triangles) {
        for (auto& i : t)
            i = remap[i];
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
            ++counts.degenerate;
            continue;
        }
        const double area2 = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm();
        const double longest = std::max(
            {(v[t[1]] - v[t[0]]).norm(), (v[t[2]] - v[t[1]]).norm(), (v[t[0]] - v[t[2]]).norm()});
        if (!(area2 > eps * longest)) {
            ++counts.degenerate;
            continue;
        }
        tris.push_back(t);
    }

    // Duplicates: the same three corners again, in the same turn (duplicate) or the opposite
    // (double-sided). The first face listed is kept.
    {
        std::map<std::array<int, 3>, int> first; // sorted corners → kept face
        std::vector<std::array<int, 3>> kept;
        for (const auto& t : tris) {
            std::array<int, 3> key = t;
            std::sort(key.begin(), key.end());
            auto [it, fresh] = first.emplace(key, static_cast<int>(kept.size()));
            if (fresh) {
                kept.push_back(t);
                continue;
            }
            if (direction(kept[it->second], t[0], t[1]) > 0)
                ++counts.duplicate;
            else
                ++counts.doubleSided;
        }
        tris = std::move(kept);
    }

    for (const auto& [e, faces] : edgeFaces(tris))
        if (faces.size() == 1) ++counts.boundaryBeforeSplit;
    // A T-junction's vertex lies on the other edge only up to the file's own rounding: formats
    // such as COLLADA store single-precision text (about 1e-7 of each coordinate), far coarser
    // than the weld distance. 1e-6 × the mesh size stays far below any feature of a real body.
    counts.tJunctionSplits = splitTJunctions(v, tris, 1e-6 * size);

    // Components over shared edges, then orientation by breadth-first search across the edges
    // of exactly two faces.
    auto edges = edgeFaces(tris);
    UnionFind uf(tris.size());
    auto joinComponents = [&] {
        uf = UnionFind(tris.size());
        for (const auto& [e, faces] : edges)
            for (std::size_t i = 1; i < faces.size(); ++i)
                uf.unite(faces[0], faces[i]);
    };
    joinComponents();
    for (const auto& [e, faces] : edges)
        if (faces.size() == 2 && direction(tris[faces[0]], e.first, e.second) ==
                                     direction(tris[faces[1]], e.first, e.second))
            ++counts.inconsistentBefore;
    std::vector<std::vector<std::pair<int, Edge>>> neighbours(tris.size());
    for (const auto& [e, faces] : edges)
        if (faces.size() == 2) {
            neighbours[faces[0]].push_back({faces[1], e});
            neighbours[faces[1]].push_back({faces[0], e});
        }
    std::vector<int> state(tris.size(), -1); // 0 keep, 1 flip
    for (std::size_t seed = 0; seed < tris.size(); ++seed) {
        if (state[seed] >= 0) continue;
        state[seed] = 0;
        std::queue<int> todo;
        todo.push(static_cast<int>(seed));
        while (!todo.empty()) {
            const int f = todo.front();
            todo.pop();
            for (const auto& [g, e] : neighbours[f]) {
                if (state[g] >= 0) continue;
                const int df = direction(tris[f], e.first, e.second) * (state[f] ? -1 : 1);
                const int dg = direction(tris[g], e.first, e.second);
                state[g] = dg == df ? 1 : 0; // opposite directions agree
                todo.push(g);
            }
        }
    }
    for (std::size_t f = 0; f < tris.size(); ++f)
        if (state[f] == 1) {
            flip(tris[f]);
            ++counts.flipped;
        }

    // Open rims of a hole whose side walls are missing (mesh_rims.hpp): bridged once the faces
    // agree, so that the band's orientation follows theirs.
    {
        std::vector<int> component(tris.size());
        for (std::size_t f = 0; f < tris.size(); ++f)
            component[f] = uf.find(static_cast<int>(f));
        const std::size_t before = tris.size();
        counts.rimsBridged = bridgeRims(v, tris, component, 1e-6 * size);
        counts.bandFaces = tris.size() - before;
        if (counts.rimsBridged > 0) {
            edges = edgeFaces(tris);
            joinComponents();
        }
    }

    std::map<int, int> componentIndex;
    out.componentOf.resize(tris.size());
    for (std::size_t f = 0; f < tris.size(); ++f) {
        const int root = uf.find(static_cast<int>(f));
        auto [it, fresh] = componentIndex.emplace(root, static_cast<int>(componentIndex.size()));
        out.componentOf[f] = it->second;
    }
    out.components.resize(componentIndex.size());
    for (const auto& [e, faces] : edges) {
        ComponentDefects& c = out.components[out.componentOf[faces[0]]];
        if (faces.size() == 1) ++c.boundaryEdges;
        if (faces.size() > 2) ++c.nonManifoldEdges;
        if (faces.size() == 2 && direction(tris[faces[0]], e.first, e.second) ==
                                     direction(tris[faces[1]], e.first, e.second))
            ++c.inconsistentEdges;
    }
    // Signed volume about the box centre (the divergence theorem), then closed components
    // turned outward.
    const Eigen::Vector3d centre = box.center();
    for (std::size_t f = 0; f < tris.size(); ++f) {
        const auto& t = tris[f];
        out.components[out.componentOf[f]].volume +=
            (v[t[0]] - centre).dot((v[t[1]] - centre).cross(v[t[2]] - centre)) / 6;
    }
    for (std::size_t c = 0; c < out.components.size(); ++c) {
        auto& comp = out.components[c];
        if (!comp.bounds() || comp.volume >= 0) continue;
        comp.volume = -comp.volume;
        ++counts.componentsInverted;
        for (std::size_t f = 0; f < tris.size(); ++f)
            if (out.componentOf[f] == static_cast<int>(c)) flip(tris[f]);
    }
    out.triangles = std::move(tris);
    return out;
}

std::vector<std::string> describe(const RepairCounts& c) {
    std::vector<std::string> lines;
    auto add = [&lines](std::size_t n, const std::string& what) {
        if (n > 0) lines.push_back("repair: " + what + ": " + std::to_string(n));
    };
    add(c.duplicate, "duplicate faces removed");
    add(c.doubleSided, "double-sided faces removed (the second, reversed copy)");
    add(c.welded, "vertices welded (closer than 1e-9 x the mesh size)");
    add(c.degenerate, "degenerate faces dropped");
    if (c.tJunctionSplits > 0)
        lines.push_back("repair: T-junctions split: " + std::to_string(c.tJunctionSplits) + " (" +
                        std::to_string(c.boundaryBeforeSplit) + " boundary edges before)");
    if (c.flipped > 0 || c.inconsistentBefore > 0)
        lines.push_back("repair: faces flipped to orient their component consistently: " +
                        std::to_string(c.flipped) + " (" + std::to_string(c.inconsistentBefore) +
                        " inconsistently oriented edges before)");
    if (c.rimsBridged > 0)
        lines.push_back("repair: open rims bridged (a hole's missing side walls put back as a "
                        "ruled band): " +
                        std::to_string(c.rimsBridged) + " pairs, " + std::to_string(c.bandFaces) +
                        " faces added");
    add(c.componentsInverted, "closed components turned outward");
    return lines;
}

} // namespace orienteer::mapmakers::mesh
