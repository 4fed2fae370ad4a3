#pragma once
// A grid of sample points divided as a quadtree (2-D slices) or octree (3-D fields) over the
// kernel's division (kernel/division.hpp; thesis §3.2.10, as in libfive's renderer). A block of
// grid points is one box of C-space: the ranges of its points' coordinates on the grid's axes,
// every other DOF at the base configuration. Examining the block over its parent's tape either
// decides it — the Leaves fill it — or it does not, and the block is halved with the tape pruned
// to it for its children; blocks of at most kLeafPoints points are evaluated point by point on
// their pruned tape. Used by PreciseMap::sampleSlice and sampleField
// (precise_map_sampling.cpp).
#include "orienteer/kernel/division.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include <algorithm>
#include <array>
#include <span>
#include <vector>

namespace orienteer::mapmakers::detail {

constexpr std::size_t kLeafPoints = 64; ///< a block this small is evaluated point by point

/// Columns of kLeafPoints values per map DOF, indexed for BatchEvaluator by Dimension::index();
/// every column starts at the base configuration's value.
struct Columns {
    std::vector<kernel::Dimension> dims;
    std::vector<std::vector<double>> values;
    std::vector<const double*> coords;
    std::vector<double> out = std::vector<double>(kLeafPoints);

    Columns(const std::vector<Dof>& dofs, std::span<const double> base) {
        std::uint32_t maxIndex = 0;
        for (const Dof& d : dofs) {
            dims.push_back(kernel::Dimension::named(d.fullName));
            maxIndex = std::max(maxIndex, dims.back().index());
        }
        for (std::size_t k = 0; k < dims.size(); ++k)
            values.emplace_back(kLeafPoints, base[k]);
        coords.assign(maxIndex + 1, nullptr);
        for (std::size_t k = 0; k < dims.size(); ++k)
            coords[dims[k].index()] = values[k].data();
    }
    /// The box of the base configuration (every DOF a point).
    kernel::Box baseBox(std::span<const double> base) const {
        kernel::Box box;
        for (std::size_t k = 0; k < dims.size(); ++k)
            box.set(dims[k], kernel::Interval(base[k]));
        return box;
    }
};

/// Grid index ranges [lo, hi) per axis.
template <std::size_t N> struct GridBlock {
    std::array<std::size_t, N> lo, hi;
    std::size_t count() const {
        std::size_t c = 1;
        for (std::size_t k = 0; k < N; ++k)
            c *= hi[k] - lo[k];
        return c;
    }
};

/// The division policy. Leaves provides
///   bool fill(const GridBlock<N>&, const kernel::Examination&); // true: decided and filled
///   void evaluate(const GridBlock<N>&, const kernel::Tape&);    // every point of the block
template <std::size_t N, class Leaves> class GridDivision {
  public:
    using Region = GridBlock<N>;
    using Result = void;

    /// axes[k] is the dimension of grid axis k, at[k] its sample coordinates (increasing).
    GridDivision(kernel::Box base, std::array<kernel::Dimension, N> axes,
                 std::array<const std::vector<double>*, N> at, Leaves& leaves)
        : box_(std::move(base)), axes_(axes), at_(at), leaves_(leaves) {}

    /// Divides the whole grid, starting from `tape`.
    void run(const kernel::Tape& tape) {
        Region root;
        for (std::size_t k = 0; k < N; ++k) {
            root.lo[k] = 0;
            root.hi[k] = at_[k]->size();
        }
        if (root.count() == 0) return;
        kernel::Division<GridDivision>(*this).descend(tape, root);
    }

    const kernel::Box& box(const Region& b) {
        // Samples increase with their index, so the first and last bound the block's samples.
        for (std::size_t k = 0; k < N; ++k)
            box_.set(axes_[k], kernel::Interval((*at_[k])[b.lo[k]], (*at_[k])[b.hi[k] - 1]));
        return box_;
    }
    kernel::Examine examine(const Region&) const { return kernel::Examine::Prune; }

    void divide(const kernel::Division<GridDivision>& d, Region& b, const kernel::Examination& e) {
        if (leaves_.fill(b, e)) return;
        if (b.count() <= kLeafPoints) return leaves_.evaluate(b, e.tape());
        // Halve every side of at least 2 points that is at least half the longest side, so a
        // block's point count at least halves and blocks stay square-ish.
        std::size_t longest = 0;
        for (std::size_t k = 0; k < N; ++k)
            longest = std::max(longest, b.hi[k] - b.lo[k]);
        std::array<std::size_t, N> mid;
        std::array<bool, N> split;
        for (std::size_t k = 0; k < N; ++k) {
            const std::size_t w = b.hi[k] - b.lo[k];
            split[k] = w >= 2 && 2 * w >= longest;
            mid[k] = split[k] ? b.lo[k] + w / 2 : b.hi[k];
        }
        // Children in corner order (bit k: upper half of axis k), lower corner first.
        for (unsigned corner = 0; corner < (1u << N); ++corner) {
            Region child;
            bool exists = true;
            for (std::size_t k = 0; k < N; ++k) {
                const bool upper = (corner >> k) & 1u;
                exists = exists && (!upper || split[k]);
                child.lo[k] = upper ? mid[k] : b.lo[k];
                child.hi[k] = upper ? b.hi[k] : mid[k];
            }
            if (exists) d.descend(e.tape(), child);
        }
    }

  private:
    kernel::Box box_; ///< scratch: the base configuration with the current block's ranges
    std::array<kernel::Dimension, N> axes_;
    std::array<const std::vector<double>*, N> at_;
    Leaves& leaves_;
};

} // namespace orienteer::mapmakers::detail
