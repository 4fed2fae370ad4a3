#pragma once
// A cell index over a precise map (issue #16 item 4, query speed; docs/maps.md "Query speed"): a
// k-d tree that halves the widest of its split DOFs (widths relative to the DOF ranges) — every
// DOF on maps of up to four, the translation DOFs on larger ones, whose rotation ranges make
// interval bounds too loose to split profitably — every other DOF spanning its whole range.
// Each cell's potential range is the interval evaluation of the map's tape over the cell (thesis
// §3.2.9), pruned to the parent cell with PruneMode::Band at the map's tolerance (kernel/prune.hpp:
// every class inside the cell is the map's, and every value within the contact band):
//   - a cell whose whole range is beyond the tolerance has that one class everywhere — rounding
//     included, the range encloses every point value of the pruned tape — and is a decided leaf;
//   - an undecided leaf keeps its pruned tape when that is much shorter than the map's, so a
//     query there evaluates a few clauses instead of the whole potential, and gets the class the
//     whole tape gives;
//   - any other leaf is the caller's to classify point by point.
// The tree grows largest cell first, within a budget of interval work (clauses evaluated) and of
// cells, so that it is even over the space; the caller keeps it only when its cost model says it
// answers a scattered sample more cheaply than the map's other paths (precise_map.cpp).
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/query_tape.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstdint>
#include <vector>

namespace orienteer::mapmakers::detail {

class CellIndex {
  public:
    CellIndex() = default;
    /// `dims[i]` is the dimension of dofs[i]; `tape` is the map's potential.
    CellIndex(const std::vector<Dof>& dofs, const std::vector<kernel::Dimension>& dims,
              const kernel::Tape& tape, double tolerance);

    /// 0 prohibited, 1 contact, 2 safe at q; −1 when q's leaf has neither a class nor a tape (or
    /// there is no index). q: one value per DOF, inside the DOF ranges; `slots`: per-thread
    /// scratch.
    int classify(const double* q, std::vector<double>& slots) const {
        if (nodes_.empty()) return -1;
        const Node& n = leaf(q);
        if (n.cls >= 0) return n.cls;
        if (n.tape < 0) return -1;
        const double v = tapes_[static_cast<std::size_t>(n.tape)].eval(q, slots);
        return std::abs(v) <= tolerance_ ? 1 : v < 0 ? 0 : 2;
    }
    /// What classify(q) costs, for the caller's cost model: 0 in a decided leaf, the leaf tape's
    /// clauses, or −1 when the caller must classify q itself.
    long cost(const double* q) const {
        if (nodes_.empty()) return -1;
        const Node& n = leaf(q);
        if (n.cls >= 0) return 0;
        return n.tape < 0 ? -1 : static_cast<long>(tapes_[static_cast<std::size_t>(n.tape)].size());
    }
    std::size_t cells() const { return nodes_.size(); }
    std::size_t leafTapes() const { return tapes_.size(); }
    std::size_t leafClauses() const;
    void clear() { *this = CellIndex(); }

  private:
    struct Node {
        double split = 0;
        std::uint32_t child = 0; ///< first of two children (below split, then above)
        std::int32_t tape = -1;  ///< an undecided leaf's pruned tape in tapes_, or −1
        std::int16_t dof = -1;   ///< split DOF; −1: a leaf
        std::int8_t cls = -1;    ///< a decided leaf's class (0 prohibited, 2 safe), or −1
    };
    const Node& leaf(const double* q) const {
        std::uint32_t i = 0;
        while (nodes_[i].dof >= 0)
            i = q[nodes_[i].dof] < nodes_[i].split ? nodes_[i].child : nodes_[i].child + 1;
        return nodes_[i];
    }
    std::vector<Node> nodes_;
    std::vector<kernel::QueryTape> tapes_;
    double tolerance_ = 0;
};

} // namespace orienteer::mapmakers::detail
