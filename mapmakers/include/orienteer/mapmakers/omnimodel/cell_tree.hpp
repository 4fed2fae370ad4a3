#pragma once
// An approximate C-space map (thesis ch. 5): a binary division of the C-space box into cells,
// each Safe, Prohibited or Contact. The omnimodel projections (projection.hpp) build it; a grid
// (collDetPoint, collDetBox) is the complete tree to the resolution depth.
//
// Cells are closed boxes. A conservative map promises that every configuration of a Safe cell
// is safe and every configuration of a Prohibited cell prohibited, boundaries included, so a
// point on a split plane may be looked up on either side (classify takes the upper side).
//
// Storage: nodes in preorder; a split node's lower child follows it, `upper` indexes the upper
// child. Splits are at the stored coordinate `at` in DOF `dof` (index into the DOF list).
// Immutable after construction; every const member is safe to call from many threads.
#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/cspace_map.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace orienteer::mapmakers {

class CellTree : public CSpaceMap {
  public:
    enum class Kind : std::uint8_t { Safe, Prohibited, Contact, Split };
    struct Node {
        Kind kind = Kind::Safe;
        std::uint32_t dof = 0;   ///< Split: the DOF divided
        std::uint32_t upper = 0; ///< Split: index of the upper child (lower child is this + 1)
        double at = 0;           ///< Split: the dividing coordinate
        bool operator==(const Node&) const = default;
    };
    struct DofRange {
        std::string name; ///< full DOF name
        double lo = 0, hi = 0;
        /// Dof::periodic: classify takes the value modulo 2π (periodic.hpp). Not in the payload:
        /// the map file's header carries it. Cleared on a range shorter than a full turn.
        bool periodic = false;
        bool operator==(const DofRange&) const = default;
    };

    /// Throws std::invalid_argument when the nodes are not a well-formed preorder tree whose
    /// splits lie inside their cells.
    CellTree(std::string method, bool conservative, std::vector<DofRange> dofs,
             std::vector<Node> nodes, MapStats extraStats = {});

    std::string method() const override { return method_; }
    std::size_t dofCount() const override { return dofs_.size(); }
    bool conservative() const override { return conservative_; }
    ContactMeaning contactMeaning() const override { return ContactMeaning::Undecided; }
    /// A periodic DOF's value outside its range is wrapped into it first; the cell at any other
    /// value outside is the nearest boundary cell's.
    Classification classify(std::span<const double> q) const override;
    /// Walks the cells the segment crosses in order (exact segment–box intersections) and
    /// returns the entry parameter of the first non-safe cell.
    TraceResult trace(std::span<const double> from, std::span<const double> to) const override;
    /// The same walk, passing contact cells: the entry of the first prohibited cell.
    TraceResult traceProhibited(std::span<const double> from,
                                std::span<const double> to) const override;
    MapStats stats() const override;
    /// The statistics the builder recorded (stats() adds those computed from the cells); the
    /// payload stores these.
    const MapStats& extraStats() const { return extra_; }
    /// writeCellTreeMap (io/cell_tree_file.hpp).
    void save(const std::string& path, const Scene& scene) const override;

    const std::vector<DofRange>& dofs() const { return dofs_; }
    const std::vector<Node>& nodes() const { return nodes_; }
    std::size_t leafCount() const;
    /// Fraction of the C-space volume in cells of kind k (0..1).
    double volumeFraction(Kind k) const;
    /// Sibling leaves of the same kind merged, bottom-up (thesis §5.5.2).
    CellTree merged() const;
    /// Same cells (structure, splits and kinds) and DOFs.
    bool sameCells(const CellTree& other) const {
        return dofs_ == other.dofs_ && nodes_ == other.nodes_;
    }

    /// Method-specific payload for a map file: DOF ranges, nodes, stats. Little-endian binary:
    /// payloadHead(dofs, node count), one node record a node, payloadTail(stats).
    std::string serialize() const;
    /// The payload up to the nodes: magic, DOF ranges, node count.
    static std::string payloadHead(const std::vector<DofRange>& dofs, std::uint64_t nodeCount);
    /// The payload after the nodes: the build statistics.
    static std::string payloadTail(const MapStats& extra);
    /// A node in the payload: u8 kind, u32 dof, u32 upper, f64 at.
    static constexpr std::size_t kNodeRecordBytes = 1 + 4 + 4 + 8;
    static void putNodeRecord(char* out, const Node& n);
    static Node nodeRecord(const char* in);
    /// Inverse of serialize(). Throws std::runtime_error naming what is malformed. `periodic`
    /// gives DofRange::periodic of the first DOFs (the map file header's flags).
    static CellTree deserialize(std::string_view payload, std::string method, bool conservative,
                                const std::vector<bool>& periodic = {});

    /// Kind → Classification (Split is not a classification).
    static Classification toClassification(Kind k);

  private:
    TraceResult walkSegment(std::span<const double> from, std::span<const double> to,
                            bool prohibitedOnly) const;

    std::string method_;
    bool conservative_;
    std::vector<DofRange> dofs_;
    std::vector<Node> nodes_;
    MapStats extra_;
};

} // namespace orienteer::mapmakers
