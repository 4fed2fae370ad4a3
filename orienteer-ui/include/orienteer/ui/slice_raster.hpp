#pragma once
// Interval-pruned rasterisation of a C-space slice (issue 8; thesis §3.2.10 pruning, as in
// libfive's renderer): a quadtree over the image. A block of pixels is one box of C-space (the
// u and v ranges of its sample points, every other DOF fixed at the slice's base value); interval
// evaluation of the map's obstacle tape over that box either proves the whole block safe,
// prohibited or contact — the block is filled — or it does not, and the block is split in four
// with the tape pruned to the box (PruneMode::Exact) for its children. Blocks of at most
// kLeafPixels pixels are evaluated point by point in one batch on their pruned tape.
//
// The output is exactly CSpaceMap::sampleSlice's: same sample points (sample i at lo + (i + 0.5)
// (hi − lo) / samples), and Exact pruning keeps the potential at every point of the box, so the
// classification of each pixel is the per-point one. Maps other than PreciseMap fall back to
// their own sampleSlice.
#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/kernel/eval_batch.hpp"
#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace orienteer::ui {

/// What one rasterisation did (for the benchmark and the tests).
struct SliceRasterStats {
    std::size_t filledPixels = 0;    ///< decided by a block's interval
    std::size_t evaluatedPixels = 0; ///< evaluated one by one (in batches)
    std::size_t intervalBoxes = 0;   ///< interval evaluations (with pruning)
    std::size_t leafTapeClauses = 0; ///< sum over batched leaves of their tape's length
    std::size_t leaves = 0;          ///< batched leaves
};

/// Rasterises slices of one PreciseMap; holds the compiled tape and scratch evaluators, so keep
/// it for repeated slices. Not thread-safe; the map must outlive it.
class PreciseSliceRasteriser {
  public:
    static constexpr std::size_t kLeafPixels = 64;

    explicit PreciseSliceRasteriser(const mapmakers::PreciseMap& map);

    /// As CSpaceMap::sampleSlice (std::invalid_argument when base, axes and out disagree).
    void sample(std::span<const double> base, const mapmakers::SliceAxis& u,
                const mapmakers::SliceAxis& v, std::span<mapmakers::Classification> out,
                SliceRasterStats* stats = nullptr);

    const mapmakers::PreciseMap& map() const { return map_; }

  private:
    struct Block {
        std::size_t i0, i1, j0, j1; ///< pixel ranges [i0, i1) x [j0, j1)
    };
    void refine(const kernel::Tape& tape, Block b);
    void fill(Block b, mapmakers::Classification c);
    void evaluateLeaf(const kernel::Tape& tape, Block b);
    mapmakers::Classification classOf(double potential) const;

    const mapmakers::PreciseMap& map_;
    kernel::Tape tape_;
    std::vector<kernel::Dimension> dims_;
    kernel::IntervalEvaluator interval_;
    kernel::BatchEvaluator batch_;
    // Per call.
    std::vector<double> base_, us_, vs_;
    std::size_t uDof_ = 0, vDof_ = 0, nu_ = 0;
    std::span<mapmakers::Classification> out_;
    std::vector<std::vector<double>> columns_; ///< per map DOF, kLeafPixels values
    std::vector<const double*> coords_;        ///< by Dimension::index()
    std::vector<double> values_;
    SliceRasterStats stats_;
};

/// Samples a slice of any map: the quadtree for a PreciseMap, map.sampleSlice otherwise.
void rasteriseSlice(const mapmakers::CSpaceMap& map, std::span<const double> base,
                    const mapmakers::SliceAxis& u, const mapmakers::SliceAxis& v,
                    std::span<mapmakers::Classification> out, SliceRasterStats* stats = nullptr);

} // namespace orienteer::ui
