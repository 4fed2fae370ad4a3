#include "orienteer/mapmakers/io/cell_tree_file.hpp"

#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/periodic.hpp"

#include <stdexcept>

namespace orienteer::mapmakers {

bool isOmnimodelMethod(std::string_view method) {
    return projectionMethodFromName(method).has_value();
}

void writeCellTreeMap(const std::string& path, const Scene& scene, const CellTree& map) {
    if (!isOmnimodelMethod(map.method()))
        throw std::invalid_argument("writeCellTreeMap: '" + map.method() +
                                    "' is not an omnimodel method");
    if (map.dofs().size() != scene.dofs.size())
        throw std::invalid_argument("writeCellTreeMap: the map has " +
                                    std::to_string(map.dofs().size()) + " DOFs, the scene " +
                                    std::to_string(scene.dofs.size()));
    for (std::size_t k = 0; k < scene.dofs.size(); ++k)
        if (map.dofs()[k].name != scene.dofs[k].fullName)
            throw std::invalid_argument("writeCellTreeMap: map DOF " + map.dofs()[k].name +
                                        " is not the scene's " + scene.dofs[k].fullName);
    MapFileHeader h;
    h.sceneHash = scene.contentHash;
    h.method = map.method();
    const MapStats s = map.stats();
    for (const char* key : {"depth", "workspace_depth", "merged"}) {
        const auto it = s.entries.find(key);
        if (it != s.entries.end()) h.parameters.emplace_back(key, it->second);
    }
    h.dofs = scene.dofs;
    writeMapFile(path, h, map.serialize());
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
                            "time_s", "peak_memory_mb", "threads", "boxes_examined"}) {
        const auto it = s.entries.find(key);
        if (it != s.entries.end()) lines.push_back(std::string(key) + ": " + it->second);
    }
    return lines;
}

} // namespace orienteer::mapmakers
