#include "orienteer/mapmakers/io/cell_tree_file.hpp"

#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/periodic.hpp"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace orienteer::mapmakers {

bool isOmnimodelMethod(std::string_view method) {
    return projectionMethodFromName(method).has_value();
}

MapFileHeader cellTreeHeader(const Scene& scene, const std::string& method,
                             const std::vector<CellTree::DofRange>& dofs, const MapStats& stats) {
    if (!isOmnimodelMethod(method))
        throw std::invalid_argument("writeCellTreeMap: '" + method +
                                    "' is not an omnimodel method");
    if (dofs.size() != scene.dofs.size())
        throw std::invalid_argument("writeCellTreeMap: the map has " + std::to_string(dofs.size()) +
                                    " DOFs, the scene " + std::to_string(scene.dofs.size()));
    for (std::size_t k = 0; k < scene.dofs.size(); ++k)
        if (dofs[k].name != scene.dofs[k].fullName)
            throw std::invalid_argument("writeCellTreeMap: map DOF " + dofs[k].name +
                                        " is not the scene's " + scene.dofs[k].fullName);
    MapFileHeader h;
    h.sceneHash = scene.contentHash;
    h.method = method;
    for (const char* key : {"depth", "workspace_depth", "merged"}) {
        const auto it = stats.entries.find(key);
        if (it != stats.entries.end()) h.parameters.emplace_back(key, it->second);
    }
    h.dofs = scene.dofs;
    return h;
}

void writeCellTreeMap(const std::string& path, const Scene& scene, const CellTree& map) {
    writeMapFile(path, cellTreeHeader(scene, map.method(), map.dofs(), map.stats()),
                 map.serialize());
}

std::unique_ptr<CellTree> cellTreeFromContents(const MapFileContents& contents,
                                               const std::string& path) {
    const auto m = projectionMethodFromName(contents.header.method);
    if (!m)
        throw MapFileError(path + ": method '" + contents.header.method +
                           "' is not an omnimodel method");
    try {
        const auto& dofs = contents.header.dofs;
        std::vector<bool> periodic;
        for (const Dof& d : dofs)
            periodic.push_back(wraps(d));
        auto map = std::make_unique<CellTree>(
            CellTree::deserialize(contents.payload, contents.header.method,
                                  *m != ProjectionMethod::CollDetPoint, periodic));
        if (map->dofs().size() != dofs.size())
            throw std::runtime_error("payload has " + std::to_string(map->dofs().size()) +
                                     " DOFs, header " + std::to_string(dofs.size()));
        for (std::size_t k = 0; k < dofs.size(); ++k)
            if (map->dofs()[k].name != dofs[k].fullName || map->dofs()[k].lo != dofs[k].lo ||
                map->dofs()[k].hi != dofs[k].hi)
                throw std::runtime_error("payload DOF " + map->dofs()[k].name +
                                         " disagrees with header DOF " + dofs[k].fullName);
        return map;
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const MapFileError*>(&e)) throw;
        throw MapFileError(path + ": " + e.what());
    }
}

std::vector<std::string> describeCellTree(const CellTree& map) {
    std::vector<std::string> lines;
    const MapStats s = map.stats();
    for (const char* key : {"leaves", "contact_percent", "safe_percent", "prohibited_percent",
                            "time_s", "peak_memory_mb", "threads", "boxes_examined", "ranks"}) {
        const auto it = s.entries.find(key);
        if (it != s.entries.end()) lines.push_back(std::string(key) + ": " + it->second);
    }
    // A map built across MPI ranks (docs/cluster.md): each rank's share of the leaves,
    // recorded as "rank:leaves,..." (leaves decided above the split count for rank 0).
    const auto shares = s.entries.find("rank_leaves");
    if (shares != s.entries.end()) {
        std::vector<std::pair<std::string, double>> ranks;
        double total = 0;
        std::istringstream in(shares->second);
        std::string item;
        while (std::getline(in, item, ',')) {
            const auto colon = item.find(':');
            if (colon == std::string::npos) continue;
            const double n = std::strtod(item.c_str() + colon + 1, nullptr);
            ranks.emplace_back(item.substr(0, colon), n);
            total += n;
        }
        for (const auto& [rank, n] : ranks) {
            std::ostringstream line;
            line.precision(3);
            line << "rank " << rank << ": " << static_cast<std::uint64_t>(n) << " leaves ("
                 << (total > 0 ? 100 * n / total : 0) << "%)";
            lines.push_back(line.str());
        }
    }
    return lines;
}

} // namespace orienteer::mapmakers
