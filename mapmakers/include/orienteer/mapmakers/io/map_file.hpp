#pragma once
// Map files (docs/maps.md "Map files"), shared by every map kind: a self-describing text header,
// then a method-specific binary payload.
//
//   orienteer-map <format version>\n
//   scene-hash <16 hex digits>\n          (Scene::contentHash of the scene it maps)
//   method <name>\n                       ("analytic", "collDetBox", ...)
//   param <key>=<value>\n ...             (method parameters, e.g. tolerance)
//   dof <full name> <translate|rotate> <x|y|z> <lo> <hi> [periodic|bounded]\n ...
//                                         (C-space order; the last word on rotate DOFs only,
//                                          since version 2: without it, the scene files' rule —
//                                          a rotation spanning a full turn is periodic)
//   payload <byte count> <FNV-1a 64 of the payload, 16 hex digits>\n
//   <payload bytes>
//
// Numbers are written with 17 significant digits (round trip). Writing is atomic: a temporary
// file in the same directory, flushed and fsync'ed, then renamed over the target, so a reader
// never sees a half-written map. Reading refuses, with a MapFileError naming the file: a file
// that is not a map, a newer format version, a truncated header or payload, trailing bytes, a
// payload whose checksum differs (corruption), and — when the caller gives the scene's hash —
// a map of another scene.
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace orienteer::mapmakers {

class MapFileError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// 2: rotate DOFs say periodic or bounded. Version 1 files (no such word) still load.
inline constexpr int kMapFormatVersion = 2;

struct MapFileHeader {
    int version = kMapFormatVersion; ///< as read; writeMapFile always writes kMapFormatVersion
    std::string sceneHash;
    std::string method;
    std::vector<std::pair<std::string, std::string>> parameters; ///< in file order
    /// name/fullName (bare name = text after the last '.'), type, axis, range, periodic
    std::vector<Dof> dofs;
    std::optional<std::string> parameter(const std::string& key) const;
};

struct MapFileContents {
    MapFileHeader header;
    std::string payload;
};

/// FNV-1a 64-bit hash of the bytes.
std::uint64_t fnv1a64(const std::string& bytes);
inline constexpr std::uint64_t kFnv1a64Basis = 0xcbf29ce484222325ULL;
/// The hash continued over more bytes: fnv1a64(a + b) = fnv1a64(b..., fnv1a64(a)).
std::uint64_t fnv1a64(const char* bytes, std::size_t n, std::uint64_t hash = kFnv1a64Basis);

/// The header text of a map file whose payload has this size and checksum (its length does not
/// depend on the checksum, so a writer streaming the payload may rewrite it in place).
std::string mapFileHeaderText(const MapFileHeader& header, std::uint64_t payloadBytes,
                              std::uint64_t payloadChecksum);

/// Writes atomically (see above). Throws MapFileError naming the file on I/O failure.
void writeMapFile(const std::string& path, const MapFileHeader& header, const std::string& payload);

/// Reads and checks a map file. `expectedSceneHash`, when given, must match the header's.
MapFileContents readMapFile(const std::string& path,
                            const std::optional<std::string>& expectedSceneHash = std::nullopt);
/// Only the header (payload length and checksum still verified).
MapFileHeader readMapHeader(const std::string& path);

/// Loads any map kind this build knows, by the header's method ("analytic" → PreciseMap).
/// Throws MapFileError (unknown method included).
std::unique_ptr<CSpaceMap>
loadMap(const std::string& path,
        const std::optional<std::string>& expectedSceneHash = std::nullopt);

/// loadMap of a map file's bytes (`name` stands for the file in messages): what the other ranks
/// of an MPI run load from the bytes rank 0 sends them (docs/cluster.md).
std::unique_ptr<CSpaceMap> loadMapFromBytes(const std::string& bytes, const std::string& name);
/// The map held by checked contents (loadMap's dispatch by method).
std::unique_ptr<CSpaceMap> mapFromContents(const MapFileContents& contents,
                                           const std::string& path);

/// The lines `cspace info MAP` prints: method, DOFs, dimension, parameters and the map kind's
/// own statistics (for analytic maps: set-tree nodes, flats, build time).
std::vector<std::string> describeMap(const std::string& path);

/// Copies the map file `from` to `to` (atomically, as writeMapFile) with `extra` parameters
/// appended to its header, then removes `from`. `cspace map` records so that a map of a scene
/// whose meshes were partly replaced by hulls is conservative (`geometry=conservative`,
/// docs/maps.md "Precise maps"), without the mapmaker knowing.
void copyMapWithParameters(const std::string& from, const std::string& to,
                           const std::vector<std::pair<std::string, std::string>>& extra);

} // namespace orienteer::mapmakers
