// The footprint of a mesh in a 2-D scene (see mesh_cgal.hpp): the exact Boolean union of its
// projected triangles, then convex pieces. The union may have holes (a maze's corridors), which
// the existing simple-polygon decomposition (geometry_2d.hpp) cannot take, so each polygon with
// holes is triangulated with its boundary as constraints and the triangles are merged across
// unconstrained edges while the merged piece stays convex (Hertel–Mehlhorn).
#include "mesh_cgal.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <algorithm>
#include <list>
#include <numeric>

namespace orienteer::mapmakers::mesh {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

struct FaceInfo {
    int nesting = -1;
    int piece = -1;
    bool inDomain() const { return nesting % 2 == 1; }
};
using Vb = CGAL::Triangulation_vertex_base_2<Kernel>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

// Nesting level of each face: 0 outside, 1 inside the outer boundary, 2 in a hole, ...; the
// domain is the odd levels.
void markDomains(Cdt& cdt) {
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
        f->info().nesting = -1;
    std::list<Cdt::Edge> border;
    auto flood = [&](Cdt::Face_handle start, int level) {
        std::list<Cdt::Face_handle> queue{start};
        while (!queue.empty()) {
            auto f = queue.front();
            queue.pop_front();
            if (f->info().nesting != -1) continue;
            f->info().nesting = level;
            for (int i = 0; i < 3; ++i) {
                auto n = f->neighbor(i);
                if (n->info().nesting != -1) continue;
                if (cdt.is_constrained({f, i}))
                    border.push_back({f, i});
                else
                    queue.push_back(n);
            }
        }
    };
    flood(cdt.infinite_face(), 0);
    while (!border.empty()) {
        const Cdt::Edge e = border.front();
        border.pop_front();
        auto n = e.first->neighbor(e.second);
        if (n->info().nesting == -1) flood(n, e.first->info().nesting + 1);
    }
}

bool convexRing(const std::vector<Point>& ring) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i)
        if (CGAL::orientation(ring[i], ring[(i + 1) % n], ring[(i + 2) % n]) == CGAL::RIGHT_TURN)
            return false;
    return true;
}

// Merges ring b into ring a across their shared edge u → v of a (v → u in b); empty when the
// edge is not shared.
std::vector<Point> merged(const std::vector<Point>& a, const std::vector<Point>& b, const Point& u,
                          const Point& v) {
    const auto ia = std::find(a.begin(), a.end(), u) - a.begin();
    const auto ib = std::find(b.begin(), b.end(), v) - b.begin();
    const auto na = static_cast<std::ptrdiff_t>(a.size()),
               nb = static_cast<std::ptrdiff_t>(b.size());
    if (ia == na || ib == nb || a[(ia + 1) % na] != v || b[(ib + 1) % nb] != u) return {};
    std::vector<Point> out;
    for (std::ptrdiff_t k = 0; k < na; ++k) // v, …, u along a
        out.push_back(a[(ia + 1 + k) % na]);
    for (std::ptrdiff_t k = 2; k < nb; ++k) // after u along b, up to before v
        out.push_back(b[(ib + k) % nb]);
    return out;
}

void decompose(const PolygonWithHoles& pwh, std::vector<Points>& out) {
    Cdt cdt;
    auto insertRing = [&](const Polygon& ring) {
        for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e)
            cdt.insert_constraint(e->source(), e->target());
    };
    insertRing(pwh.outer_boundary());
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h)
        insertRing(*h);
    markDomains(cdt);
    std::vector<std::vector<Point>> rings;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!f->info().inDomain()) continue;
        f->info().piece = static_cast<int>(rings.size());
        rings.push_back({f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()});
    }
    std::vector<int> owner(rings.size());
    std::iota(owner.begin(), owner.end(), 0);
    auto root = [&](int i) {
        while (owner[i] != i)
            i = owner[i] = owner[owner[i]];
        return i;
    };
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!f->info().inDomain()) continue;
        for (int i = 0; i < 3; ++i) {
            auto g = f->neighbor(i);
            if (cdt.is_infinite(g) || !g->info().inDomain() || cdt.is_constrained({f, i})) continue;
            const int a = root(f->info().piece), b = root(g->info().piece);
            if (a == b) continue;
            // The edge opposite corner i runs ccw(i) → cw(i) in f, counter-clockwise.
            const Point& u = f->vertex(Cdt::ccw(i))->point();
            const Point& v = f->vertex(Cdt::cw(i))->point();
            std::vector<Point> m = merged(rings[a], rings[b], u, v);
            if (m.empty() || !convexRing(m)) continue;
            rings[a] = std::move(m);
            rings[b].clear();
            owner[b] = a;
        }
    }
    for (std::size_t i = 0; i < rings.size(); ++i) {
        if (root(static_cast<int>(i)) != static_cast<int>(i) || rings[i].size() < 3) continue;
        Points piece;
        for (const auto& p : rings[i])
            piece.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), 0);
        out.push_back(std::move(piece));
    }
}

} // namespace

Footprint footprint(const std::vector<std::array<Eigen::Vector2d, 3>>& triangles) {
    std::vector<Polygon> polys;
    polys.reserve(triangles.size());
    for (const auto& t : triangles) {
        Polygon p;
        for (const auto& q : t)
            p.push_back(Point(q.x(), q.y()));
        if (p.orientation() == CGAL::ZERO) continue;
        if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
        polys.push_back(std::move(p));
    }
    Footprint out;
    if (polys.empty()) return out;
    PolygonSet set;
    set.join(polys.begin(), polys.end());
    std::vector<PolygonWithHoles> parts;
    set.polygons_with_holes(std::back_inserter(parts));
    for (const auto& pwh : parts) {
        ++out.polygons;
        out.holes += pwh.number_of_holes();
        double area = CGAL::to_double(pwh.outer_boundary().area());
        for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h)
            area -= std::abs(CGAL::to_double(h->area()));
        out.area += area;
        decompose(pwh, out.pieces);
    }
    return out;
}

} // namespace orienteer::mapmakers::mesh
