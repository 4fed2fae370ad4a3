#pragma once
// An omnimodel map file written node by node, for a map assembled from subtrees that never sits
// whole in memory (docs/cluster.md). The file is byte for byte what writeCellTreeMap writes for
// the same nodes and statistics, and as atomic: the bytes go to a temporary file beside the
// target — unnamed where the filesystem allows (Linux O_TMPFILE), so even a process killed
// mid-write leaves nothing behind — which is named and renamed over the target only by commit().
// The payload checksum is kept as the nodes go by and written into the header, whose length
// does not depend on it, at commit.
#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

class CellTreeMapStream {
  public:
    /// Starts the file for a map of `nodeCount` nodes; `stats` are the builder's statistics
    /// (what CellTree::extraStats() holds, stored in the payload). Throws MapFileError naming
    /// `path`, std::invalid_argument as cellTreeHeader.
    CellTreeMapStream(const std::string& path, const Scene& scene, const std::string& method,
                      const std::vector<CellTree::DofRange>& dofs, const MapStats& stats,
                      std::uint64_t nodeCount);
    /// Discards the file unless committed.
    ~CellTreeMapStream();
    CellTreeMapStream(const CellTreeMapStream&) = delete;
    CellTreeMapStream& operator=(const CellTreeMapStream&) = delete;

    void node(const CellTree::Node& n);
    /// `count` node records (CellTree::kNodeRecordBytes each) of a subtree placed at index
    /// `base`: each split's `upper` is moved by `base`.
    void records(const char* bytes, std::size_t count, std::uint64_t base);
    /// Writes the statistics, the checksum, flushes and moves the file into place. Throws
    /// MapFileError, std::logic_error when the node count differs from the one announced.
    void commit();

  private:
    void append(const char* bytes, std::size_t n);
    void flush();
    [[noreturn]] void fail(const std::string& what) const;

    std::string path_, dir_, named_; ///< named_: the temporary's name, empty while unnamed
    int fd_ = -1;
    MapFileHeader header_;
    std::string tail_;
    std::uint64_t payloadBytes_ = 0, expectedNodes_ = 0, nodes_ = 0, hash_ = kFnv1a64Basis;
    std::string buffer_;
    bool committed_ = false;
};

} // namespace orienteer::mapmakers
