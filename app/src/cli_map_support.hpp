#pragma once
// Private helpers of the map-reading sub-commands (classify, trace, validate): loading a map
// named on the command line and reading configurations against the map's own DOF list.
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <memory>
#include <optional>
#include <string>

namespace orienteer::cli {

struct LoadedMap {
    MapFileHeader header;
    std::unique_ptr<CSpaceMap> map;
    /// A scene holding only the map's DOFs (Dof::periodic as the header says), for
    /// configuration parsing.
    Scene dofScene;
};

/// Loads MAP; MapFileError → CliError (exit 2) naming the file.
LoadedMap loadMapArg(const std::string& path,
                     const std::optional<std::string>& expectedSceneHash = std::nullopt);

} // namespace orienteer::cli
