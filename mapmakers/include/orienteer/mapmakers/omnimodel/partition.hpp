#pragma once
// An omnimodel projection cut into independent subtrees, for builds shared between processes
// (docs/cluster.md). The C-space division is the same binary division whatever runs it: every
// C-box at C depth s (the split depth) roots a subtree of the map that depends on nothing
// outside it but the tape and box its parent hands down, so
//
//   1. every process runs the levels above s (cheap: few, large boxes) and parks each region
//      reached at depth s under its *slot*, the path of lower / upper halves from the root;
//   2. slots are built anywhere, in any order (buildSlot), each as a standalone subtree;
//   3. one process assembles them in slot order under the levels above (SubtreeAssembly),
//      merging sibling leaves across slot boundaries as the one-process build does (§5.5.2).
//
// The assembled map is project()'s map, cell for cell, for every method and any split depth
// (tests/mapmakers/partition_test.cpp). isotropicBSD meets one C-cell once per workspace box
// above it (§5.9.1, the known map refined box after box); a slot keeps those meetings in order
// and replays them, its known map carried from one to the next. A slot whose cell the levels
// above already proved prohibited is not listed: there is nothing left to build.
//
// Nothing here knows how processes talk; app/src/cluster/ hands slots out over MPI.
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace orienteer::mapmakers {

namespace detail {
class Engine;
struct CellNode;
} // namespace detail

/// One slot's nodes in preorder, each split's `upper` counted from the subtree's own root.
using Subtree = std::vector<CellTree::Node>;

class PartitionedProjection {
  public:
    /// Resolves the resolution (std::invalid_argument for bad depths, as project()) and builds
    /// the levels above `splitDepth`, which must be 1..maxSplitDepth(). `options.progress` is
    /// not called; `options.cancel` is polled throughout.
    PartitionedProjection(const Omnimodel& om, ProjectionOptions options, int splitDepth);
    ~PartitionedProjection();
    PartitionedProjection(const PartitionedProjection&) = delete;
    PartitionedProjection& operator=(const PartitionedProjection&) = delete;

    /// The deepest usable split: the number of C-space halvings down to the resolution.
    static int maxSplitDepth(const Resolution& res);

    const Resolution& resolution() const { return res_; }
    int splitDepth() const { return split_; }
    unsigned threads() const;
    /// Slots that need building, in map order.
    std::size_t slotCount() const { return slots_.size(); }
    /// Builds slot i (0 ≤ i < slotCount()). Throws kernel::Cancelled.
    Subtree buildSlot(std::size_t i);
    /// Boxes examined by this object so far: the levels above, then every slot it built.
    std::uint64_t boxesExamined() const;
    /// The map's build statistics before timings: depth, workspace_depth, merged.
    MapStats parameters() const;
    /// The DOF list of the map.
    const std::vector<CellTree::DofRange>& dofs() const { return dofs_; }
    const std::string& method() const { return method_; }
    bool conservative() const;

  private:
    friend class SubtreeAssembly;
    ProjectionOptions options_;
    Resolution res_;
    int split_;
    std::string method_;
    std::vector<CellTree::DofRange> dofs_;
    std::unique_ptr<detail::Engine> engine_;
    std::shared_ptr<const detail::CellNode> top_; ///< the levels above, slots as placeholders
    std::vector<std::uint64_t> slots_;            ///< slot ids of the placeholders, in order
};

/// The assembling side: the levels above the split with each slot's subtree in its place.
/// Holds the levels above and one size and kind a slot, never a slot's nodes.
class SubtreeAssembly {
  public:
    /// Copies what it needs of `top` (call before `top` builds slots on another thread).
    explicit SubtreeAssembly(const PartitionedProjection& top);

    std::size_t slotCount() const { return slots_.size(); }
    /// Records slot i's size and, for a one-node subtree, its kind.
    void setSlot(std::size_t i, std::uint64_t nodeCount, CellTree::Kind rootKind);
    bool complete() const;
    /// Node count of the assembled map (every slot set).
    std::uint64_t nodeCount() const;
    /// Writes the assembled map in preorder: `node` for each node of the levels above, and
    /// `slot(i, base)` where slot i's subtree goes, which must write its nodes with `base` added
    /// to each split's `upper`. A slot that merged into a leaf above is written as that leaf.
    void emit(const std::function<void(const CellTree::Node&)>& node,
              const std::function<void(std::size_t slot, std::uint64_t base)>& slot) const;

  private:
    struct Top {
        CellTree::Kind kind;
        std::uint32_t dof;
        double at;
        std::int64_t slot; ///< index into slots_, or -1
        std::int32_t lo, hi;
    };
    struct Slot {
        std::uint64_t nodes = 0;
        CellTree::Kind kind = CellTree::Kind::Split;
        bool set = false;
    };
    struct Assembled {
        CellTree::Kind kind;
        std::uint32_t dof;
        double at;
        std::int64_t slot;
        std::uint64_t size;
        std::int32_t lo, hi;
    };
    std::int32_t assemble(std::int32_t top, std::vector<Assembled>& out) const;
    void emitFrom(const std::vector<Assembled>& a, std::int32_t i, std::uint64_t base,
                  const std::function<void(const CellTree::Node&)>& node,
                  const std::function<void(std::size_t, std::uint64_t)>& slot) const;
    std::vector<Top> top_;
    std::vector<Slot> slots_;
    bool merge_ = true;
};

} // namespace orienteer::mapmakers
