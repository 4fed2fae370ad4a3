// Exact 3-D geometry of mesh solids with CGAL (see mesh_cgal.hpp): every input coordinate is a
// double, converted exactly into the exact kernel; only the pieces' corners are rounded back.
#include "mesh_cgal.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_decomposition_3.h>

#include <map>

namespace orienteer::mapmakers::mesh {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Nef = CGAL::Nef_polyhedron_3<Kernel>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;

Point exact(const Eigen::Vector3d& p) {
    return {p.x(), p.y(), p.z()};
}

Mesh surfaceMesh(const Points& vertices, const Triangles& triangles) {
    Mesh m;
    std::map<int, Mesh::Vertex_index> index;
    auto vertex = [&](int i) {
        auto [it, fresh] = index.emplace(i, Mesh::Vertex_index());
        if (fresh) it->second = m.add_vertex(exact(vertices[i]));
        return it->second;
    };
    for (const auto& t : triangles) {
        const auto a = vertex(t[0]), b = vertex(t[1]), c = vertex(t[2]);
        // The repair leaves a manifold, consistently oriented surface; add_face refuses anything
        // else (null face), which the callers treat as "not a solid".
        if (m.add_face(a, b, c) == Mesh::null_face()) return Mesh();
    }
    return m;
}

} // namespace

bool selfIntersects(const Points& vertices, const Triangles& triangles) {
    const Mesh m = surfaceMesh(vertices, triangles);
    if (m.number_of_faces() != triangles.size()) return true;
    return CGAL::Polygon_mesh_processing::does_self_intersect(m);
}

bool isConvexSurface(const Points& vertices, const Triangles& triangles) {
    // For each edge, the far corner of the face across it lies on or below this face's plane.
    std::map<std::pair<int, int>, int> across; // directed edge → the corner opposite it
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k)
            across[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) {
            const auto it = across.find({t[(k + 1) % 3], t[k]});
            if (it == across.end()) return false;
            const auto o = CGAL::orientation(exact(vertices[t[0]]), exact(vertices[t[1]]),
                                             exact(vertices[t[2]]), exact(vertices[it->second]));
            // Outward triangle (a, b, c): sign of ((b − a) × (c − a))·(d − a), so a point inside,
            // below the plane, is NEGATIVE.
            if (o == CGAL::POSITIVE) return false;
        }
    return true;
}

std::vector<Points> convexDecomposition3d(const Points& vertices, const Triangles& triangles) {
    const Mesh m = surfaceMesh(vertices, triangles);
    Nef nef(m);
    CGAL::convex_decomposition_3(nef);
    std::vector<Points> pieces;
    // The first volume is the outer one; every marked volume after it is a convex piece.
    auto volume = nef.volumes_begin();
    for (++volume; volume != nef.volumes_end(); ++volume) {
        if (!volume->mark()) continue;
        Polyhedron p;
        nef.convert_inner_shell_to_polyhedron(volume->shells_begin(), p);
        Points corners;
        for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v)
            corners.emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()),
                                 CGAL::to_double(v->point().z()));
        if (corners.size() >= 4) pieces.push_back(std::move(corners));
    }
    return pieces;
}

} // namespace orienteer::mapmakers::mesh
