#pragma once
// A cell index over a precise map's translation DOFs (issue #16 item 4, query speed): a k-d tree
// that halves the widest translation DOF of a cell (widths relative to the DOF ranges), every
// other DOF spanning its whole range. Each cell's potential range is the interval evaluation of
// the map's tape over the cell (thesis §3.2.9; pruned to the parent cell, PruneMode::Band at the
// tolerance, so every class inside it is the map's); a cell whose whole range is beyond the
// tolerance has that one class everywhere — rounding included, the range encloses every point
// value of the pruned tape, whose classes are the map's — and is a leaf.
// A scattered query far from the obstacle thus ends in a decided leaf; one in an undecided leaf
// is the caller's to classify point by point. The tree is built depth first, within a budget of
// interval evaluations scaled to the tape's length and a depth that budget allows, and kept only
// when it decides a good part of a scattered sample (translation_index.cpp).
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstdint>
#include <vector>

namespace orienteer::mapmakers::detail {

class TranslationIndex {
  public:
    TranslationIndex() = default;
    /// `dims[i]` is the dimension of dofs[i]; `tape` is the map's potential.
    TranslationIndex(const std::vector<Dof>& dofs, const std::vector<kernel::Dimension>& dims,
                     const kernel::Tape& tape, double tolerance);
    /// 0 prohibited, 2 safe for every configuration of q's leaf; −1 undecided (or no index).
    /// q: one value per DOF, inside the DOF ranges.
    int classify(const double* q) const {
        if (nodes_.empty()) return -1;
        std::uint32_t i = 0;
        for (;;) {
            const Node& n = nodes_[i];
            if (n.dof < 0) return n.cls;
            i = q[n.dof] < n.split ? n.child : n.child + 1;
        }
    }
    std::size_t cells() const { return nodes_.size(); }

  private:
    struct Node {
        double split = 0;
        std::uint32_t child = 0; ///< first of two children (below split, then above)
        std::int16_t dof = -1;   ///< split DOF; −1: a leaf
        std::int8_t cls = -1;    ///< a leaf's class (−1 undecided)
    };
    std::vector<Node> nodes_;
};

} // namespace orienteer::mapmakers::detail
