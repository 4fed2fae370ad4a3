#pragma once
// An adaptive interval division of a precise map's C-space obstacle into cells (thesis §3.2.8–
// §3.2.10: svLis's model division, here over the C-space box; §9.6.2: planning over the cells of a
// global map). A cell is Safe when interval arithmetic bounds the potential above the map's
// tolerance over the whole closed box, Prohibited when it bounds it below −tolerance (so every
// configuration in it is prohibited, boundary included: the cells are conservative), Contact
// (undecided) otherwise. Undecided cells are halved in every DOF in turn down to a start depth;
// refine() halves one further on demand, from the tape pruned to it (kernel/division.hpp) with
// PruneMode::Band at the tolerance: classes exact, values beyond the tolerance not kept.
#include "cell_planner.hpp"
#include "fixed_dofs.hpp"

#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/kernel/division.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace orienteer::mapmakers::detail {

class PreciseDivision {
  public:
    using Node = std::uint32_t;
    /// Divides `map`'s box until every cell is decided or `startDepth` deep in every DOF
    /// (depth d: the DOF's range over 2^d). No cell is divided below `maxDepth`. A DOF that
    /// `fixed` fixes is the one value in every cell and never divided.
    PreciseDivision(const PreciseMap& map, int startDepth, int maxDepth, PlanBudget& budget,
                    const FixedDofs& fixed = {});

    /// The cells as a cell tree over the DOFs not fixed (method "analytic", conservative); leaf
    /// i of it (and of its CellGraph) is leafNode(i).
    CellTree cells();
    Node leafNode(std::size_t leaf) const { return leaves_[leaf]; }
    /// Leaves whose closed boxes hold q.
    std::vector<Node> leavesAt(std::span<const double> q) const;
    CellTree::Kind kind(Node n) const { return nodes_[n].kind; }
    /// A contact leaf not yet at maxDepth in some DOF.
    bool refinable(Node n) const;
    /// Halves a refinable leaf once in every DOF below maxDepth, its parts decided or left
    /// contact.
    void refine(Node n);
    /// The leaves inside node n's box (n itself when it is a leaf), appended in tree order.
    void leavesUnder(Node n, std::vector<Node>& out) const;

    /// One face patch from a leaf to a neighbour, as CellGraph::Adjacency: across DOF `dof`,
    /// the leaf's side at `mine`, the neighbour's at `theirs` (a whole turn apart across a seam).
    struct Adjacency {
        Node leaf = 0;
        std::uint32_t dof = 0;
        double mine = 0, theirs = 0;
    };
    /// The leaf's face neighbours over the DOFs not fixed, seams glued as CellGraph glues them
    /// (motion/cell_graph.hpp), appended to out in a fixed order. The division changes in
    /// place, so these are found afresh on each call.
    void neighbours(Node n, std::vector<Adjacency>& out) const;
    std::span<const double> lo(Node n) const { return {&lo_[n * dofs_], dofs_}; }
    std::span<const double> hi(Node n) const { return {&hi_[n * dofs_], dofs_}; }
    std::size_t nodeCount() const { return nodes_.size(); }

    /// The time limit ran out during a division: the cells it left are contact.
    bool timedOut() const { return timedOut_; }
    std::size_t cellCount() const { return leafCount_; }
    int maxDepth() const { return maxDepth_; }

    // The kernel::Division policy.
    using Region = Node;
    using Result = void;
    const kernel::Box& box(const Region& n);
    kernel::Examine examine(const Region&) const { return kernel::Examine::Prune; }
    void divide(const kernel::Division<PreciseDivision>& d, Region& n,
                const kernel::Examination& e);

  private:
    struct Cell {
        CellTree::Kind kind = CellTree::Kind::Contact;
        std::uint32_t dof = 0; ///< Split: the DOF halved
        double at = 0;         ///< Split: where
        Node lower = 0, upper = 0;
        kernel::Tape tape; ///< Contact: the tape Band-pruned to the cell, for refine()
    };
    int depth(Node n, std::size_t k) const { return depth_[n * dofs_ + k]; }
    /// Splits leaf n in half across the shallowest DOF below target_ and descends into both.
    void split(const kernel::Division<PreciseDivision>& d, Node n, const kernel::Tape& tape);
    Node add(std::span<const double> lo, std::span<const double> hi, std::span<const int> depth);
    /// Leaves whose closed boxes meet the closed box [qlo, qhi].
    void collect(std::span<const double> qlo, std::span<const double> qhi,
                 std::vector<Node>& out) const;
    template <class Accept>
    void acrossPlane(Node n, std::size_t k, double myValue, double planeAt, Accept accept,
                     std::vector<Adjacency>& out) const;

    const PreciseMap& map_;
    std::size_t dofs_;
    std::vector<kernel::Dimension> dims_;
    FixedDofs fixed_;
    double tolerance_;
    int maxDepth_;
    PlanBudget& budget_;
    std::vector<Cell> nodes_;
    std::vector<double> lo_, hi_;
    std::vector<int> depth_;
    std::vector<Node> leaves_; ///< preorder leaves, as of the last cells()
    std::size_t leafCount_ = 1;
    std::vector<int> target_; ///< per DOF: the depth the current descent divides to
    kernel::Box box_;         ///< scratch for box()
    /// Scratch for collect() and acrossPlane(): a division is not shared between threads.
    mutable std::vector<Node> stack_, found_;
    mutable std::vector<double> qlo_, qhi_;
    std::size_t examined_ = 0;
    bool timedOut_ = false;
};

} // namespace orienteer::mapmakers::detail
