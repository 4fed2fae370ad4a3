#include "cli_map_support.hpp"

#include <algorithm>

namespace orienteer::cli {

LoadedMap loadMapArg(const std::string& path, const std::optional<std::string>& expectedSceneHash) {
    LoadedMap m;
    try {
        m.header = readMapHeader(path);
        m.map = loadMap(path, expectedSceneHash);
    } catch (const MapFileError& e) {
        throw CliError(e.what());
    }
    m.dofScene.name = path;
    m.dofScene.dofs = m.header.dofs;
    // Configuration parsing reads DOFs through the scene's owners; one stand-in nomad owns them.
    Nomad owner;
    owner.name = path;
    owner.dofs = m.header.dofs;
    for (std::size_t i = 0; i < m.header.dofs.size(); ++i) {
        const Dof& d = m.header.dofs[i];
        owner.initial.push_back(std::clamp(0.0, d.lo, d.hi));
        m.dofScene.dofRefs.push_back(DofRef{DofRef::Owner::Nomad, 0, i});
    }
    m.dofScene.nomads.push_back(std::move(owner));
    return m;
}

} // namespace orienteer::cli
