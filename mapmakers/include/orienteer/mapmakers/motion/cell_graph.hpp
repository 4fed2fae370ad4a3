#pragma once
// The adjacency graph of a cell-tree map's leaves (thesis §9.6.2: motion planned over the
// cells of a global map). Two leaves are adjacent when their closed boxes share a face patch of
// positive (d−1)-dimensional measure. Across the seam of a DOF that wraps (periodic.hpp) the
// face at the range's lo end is glued to the plane a whole turn above it, lo + 2π, and, when
// the range is longer than a turn, the face at hi to the plane hi − 2π: the leaves touching the
// one are adjacent to the leaves holding the other. For a range of exactly one turn the plane
// lo + 2π is the hi face, so the seam joins the two end faces.
//
// Built from the tree once (the leaves' boxes); neighbours are found on demand by walking the
// tree to the face, so a search pays only for the cells it reaches. Immutable; const members
// are safe to call from many threads.
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/periodic.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace orienteer::mapmakers {

class CellGraph {
  public:
    using Leaf = std::uint32_t;
    /// One face patch from a leaf to a neighbour: across DOF `dof`, where the leaf's side of the
    /// patch has that DOF at `mine` and the neighbour's at `theirs` (equal except across a seam,
    /// where they are a whole turn apart: the same configurations).
    struct Adjacency {
        Leaf leaf = 0;
        std::uint32_t dof = 0;
        double mine = 0, theirs = 0;
    };

    /// `dofs` are the map's DOFs (a map file's header, or the scene's); a DOF's seam is glued
    /// where it wraps(). Throws std::invalid_argument when their ranges are not the tree's.
    CellGraph(const CellTree& tree, std::vector<Dof> dofs);

    std::size_t leafCount() const { return kinds_.size(); }
    std::size_t dofCount() const { return dofs_.size(); }
    const std::vector<Dof>& dofs() const { return dofs_; }
    CellTree::Kind kind(Leaf leaf) const { return kinds_[leaf]; }
    std::span<const double> lo(Leaf leaf) const {
        return {&lo_[leaf * dofs_.size()], dofs_.size()};
    }
    std::span<const double> hi(Leaf leaf) const {
        return {&hi_[leaf * dofs_.size()], dofs_.size()};
    }
    std::vector<double> centre(Leaf leaf) const;
    /// The leaf's subdivision depth in DOF k: log2 of the DOF's range over the leaf's width.
    int depth(Leaf leaf, std::size_t k) const;
    /// Fraction of the C-space volume the leaf holds.
    double volumeFraction(Leaf leaf) const;

    /// Every leaf whose closed box holds q (several when q lies on cell faces).
    std::vector<Leaf> leavesAt(std::span<const double> q) const;
    /// The leaf's face neighbours, seam included, in a fixed order (DOF, side, tree order);
    /// appended to out.
    void neighbours(Leaf leaf, std::vector<Adjacency>& out) const;
    /// The centre of the face patch of an adjacency, on the leaf's side and on the neighbour's.
    void facePoint(Leaf leaf, const Adjacency& a, std::vector<double>& mine,
                   std::vector<double>& theirs) const;

  private:
    /// Leaves whose closed boxes meet the closed box [qlo, qhi], in tree order.
    void collect(std::span<const double> qlo, std::span<const double> qhi,
                 std::vector<Leaf>& out) const;
    /// Appends the leaves meeting the plane x_k = planeAt over the leaf's other extents that
    /// pass `accept`, as adjacencies with mine = myValue and theirs = planeAt.
    template <class Accept>
    void acrossPlane(Leaf leaf, std::size_t k, double myValue, double planeAt, Accept accept,
                     std::vector<Adjacency>& out) const;

    const CellTree& tree_;
    std::vector<Dof> dofs_;
    std::vector<CellTree::Kind> kinds_;
    std::vector<double> lo_, hi_;  ///< leaf boxes, dofCount values per leaf
    std::vector<Leaf> leafOfNode_; ///< node index → leaf index (leaf nodes only)
};

} // namespace orienteer::mapmakers
