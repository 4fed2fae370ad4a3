#pragma once
// Triangle-mesh shapes (docs/scene-format.md "Meshes"): a file read through Assimp, repaired, and
// turned into what every route needs: convex pieces for the mapmakers (exact decomposition in
// 3-D, the exact footprint union in 2-D) and the repaired triangles for the ground-truth
// checker, which must not use those pieces. This header carries no Assimp and no CGAL: they stay
// in src/scene/mesh_*.cpp.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

/// A mesh file that cannot be read, or a mesh that cannot be used as the scene asks. The message
/// names the defect; the loader prefixes the scene file, the JSON path and the mesh file.
class MeshError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// What to do with a connected component that, after repair, still bounds no solid.
enum class MeshDecompose {
    Exact, ///< refuse the mesh (the default: maps stay precise)
    Auto,  ///< that component's convex hull, exact pieces elsewhere
    Hull   ///< one convex hull per component throughout
};
const char* decomposeName(MeshDecompose mode);

/// Triangles as read: every node transform of the file applied (so Assimp's up-axis handling
/// is in), nothing repaired. Vertices are indices into `vertices`.
struct RawMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles;
};

/// Reads any format Assimp reads, with the post-processing OMPL.app uses (triangulate, join
/// identical vertices, sort by primitive type, optimise the graph); points and lines dropped.
/// Throws MeshError (missing file, unreadable or empty file, non-finite coordinates).
RawMesh readMeshFile(const std::string& path);

/// The mean of the vertices as read (OMPL.app moves a robot about it, docs/cspace.md "import").
Eigen::Vector3d vertexMean(const RawMesh& mesh);

/// A mesh shape, ready for every route. Shared (read-only) between the shape trees of one load.
struct MeshData {
    std::string file; ///< as written in the scene file
    MeshDecompose decompose = MeshDecompose::Exact;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();

    /// 3-D: the repaired surface, each component oriented outward where it bounds a solid.
    /// 2-D: the file's triangles projected along z (z = 0), those of zero projected area left
    /// out. In the mesh's own frame, scale applied.
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles;
    std::vector<int> componentOf;     ///< 3-D: connected component of each triangle
    std::vector<bool> componentSolid; ///< 3-D: whether each component bounds a solid

    /// Convex pieces for the mapmakers: each the convex hull of its points (2-D: z = 0). Their
    /// union is the solid (3-D) or the footprint (2-D), or contains it where hulls were used.
    std::vector<std::vector<Eigen::Vector3d>> pieces;
    /// True when a hull replaced a component that is not convex: the pieces then hold more than
    /// the mesh, and maps of it are conservative, not precise.
    bool conservative = false;
    /// One line per repair and decision, for `cspace info` and `cspace map`.
    std::vector<std::string> report;
    Eigen::AlignedBox3d bounds;
};

/// Repairs and decomposes a mesh for a `dims`-D scene (docs/scene-format.md "Meshes").
/// Throws MeshError naming the component and its defect when `decompose` is Exact and some
/// component bounds no solid, or when nothing with an area (2-D) / a volume (3-D) is left.
std::shared_ptr<const MeshData> buildMesh(const RawMesh& raw, const std::string& file,
                                          const Eigen::Vector3d& scale, MeshDecompose decompose,
                                          int dims);

} // namespace orienteer::mapmakers
