#pragma once
// Omnimodel maps (CellTree) in map files (map_file.hpp, docs/maps.md "Map files"): the hook `cspace
// map`, loadMap() and describeMap() dispatch to for the methods collDetPoint, collDetBox,
// collDetBSD, isotropicBSD and L-collDetBSD. The payload is CellTree::serialize().
#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace orienteer::mapmakers {

/// True for the five omnimodel method names.
bool isOmnimodelMethod(std::string_view method);

/// Writes the map atomically with the scene's hash, the method, its parameters (depth,
/// workspace_depth, merged) and the scene's DOFs. Throws MapFileError, std::invalid_argument
/// when the map's DOFs are not the scene's.
void writeCellTreeMap(const std::string& path, const Scene& scene, const CellTree& map);
/// The header writeCellTreeMap writes for a map of these DOFs and statistics (the same checks).
MapFileHeader cellTreeHeader(const Scene& scene, const std::string& method,
                             const std::vector<CellTree::DofRange>& dofs, const MapStats& stats);

/// The map held by a file's contents (header method must be an omnimodel one). Throws
/// MapFileError naming `path` when the payload is malformed or disagrees with the header.
std::unique_ptr<CellTree> cellTreeFromContents(const MapFileContents& contents,
                                               const std::string& path);

/// Extra `cspace info` lines for an omnimodel map: leaves, contact/safe/prohibited % by volume,
/// build time, peak memory, boxes examined; for a map built across MPI ranks, the rank count
/// and each rank's share of the leaves.
std::vector<std::string> describeCellTree(const CellTree& map);

} // namespace orienteer::mapmakers
