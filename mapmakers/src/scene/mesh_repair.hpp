#pragma once
// Mesh repair (docs/scene-format.md "Meshes"), in the order it runs: weld vertices closer than
// 1e-9 × the mesh's size, drop degenerate faces, remove duplicate and double-sided faces, split
// T-junctions, find the connected components and orient each consistently, bridge the open rims
// of holes whose side walls are missing (mesh_rims.hpp), and turn closed components outward. Plain
// double arithmetic; what each step did is counted for the report.
#include "orienteer/mapmakers/scene/mesh.hpp"

#include <string>
#include <vector>

namespace orienteer::mapmakers::mesh {

struct ComponentDefects {
    std::size_t boundaryEdges = 0;     ///< edges of one face only
    std::size_t nonManifoldEdges = 0;  ///< edges of three or more faces
    std::size_t inconsistentEdges = 0; ///< left inconsistent by orientation (non-orientable)
    double volume = 0;                 ///< signed volume after orientation (> 0 outward)
    bool bounds() const {
        return boundaryEdges == 0 && nonManifoldEdges == 0 && inconsistentEdges == 0;
    }
    std::string describe() const; ///< "12 boundary edges, 3 non-manifold edges", "" when none
};

struct RepairCounts {
    std::size_t welded = 0, degenerate = 0, duplicate = 0, doubleSided = 0, tJunctionSplits = 0;
    std::size_t boundaryBeforeSplit = 0; ///< boundary edges before T-junction splitting
    std::size_t inconsistentBefore = 0;  ///< edges whose two faces disagreed before orienting
    std::size_t flipped = 0;             ///< faces turned to agree with their component
    std::size_t componentsInverted = 0;  ///< closed components turned outward
    std::size_t rimsBridged = 0;         ///< pairs of open rims joined by a band (mesh_rims.hpp)
    std::size_t bandFaces = 0;           ///< faces those bands added
};

struct Repaired {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles;
    std::vector<int> componentOf; ///< per triangle
    std::vector<ComponentDefects> components;
    RepairCounts counts;
};

/// Repairs `vertices`/`triangles` (already scaled). Never throws for bad geometry: defects are
/// counted per component; only an empty result is left to the caller to refuse.
Repaired repair(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles);

/// The repair counts as report lines (only the steps that changed something).
std::vector<std::string> describe(const RepairCounts& counts);

} // namespace orienteer::mapmakers::mesh
