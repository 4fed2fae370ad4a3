#include "orienteer/ui/slice_raster.hpp"

#include "orienteer/kernel/point.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

PreciseSliceRasteriser::PreciseSliceRasteriser(const mm::PreciseMap& map)
    : map_(map), tape_(kernel::Tape::compile(map.obstacle())) {
    std::uint32_t maxIndex = 0;
    for (const mm::Dof& d : map_.dofs()) {
        dims_.push_back(kernel::Dimension::named(d.fullName));
        maxIndex = std::max(maxIndex, dims_.back().index());
    }
    columns_.assign(dims_.size(), std::vector<double>(kLeafPixels));
    coords_.assign(maxIndex + 1, nullptr);
    for (std::size_t k = 0; k < dims_.size(); ++k)
        coords_[dims_[k].index()] = columns_[k].data();
    values_.resize(kLeafPixels);
}

mm::Classification PreciseSliceRasteriser::classOf(double potential) const {
    // PreciseMap::classify's rule.
    if (std::abs(potential) <= map_.tolerance()) return mm::Classification::Contact;
    return potential < 0 ? mm::Classification::Prohibited : mm::Classification::Safe;
}

void PreciseSliceRasteriser::sample(std::span<const double> base, const mm::SliceAxis& u,
                                    const mm::SliceAxis& v, std::span<mm::Classification> out,
                                    SliceRasterStats* stats) {
    const std::size_t n = dims_.size();
    if (base.size() != n || u.dof >= n || v.dof >= n || u.dof == v.dof ||
        out.size() != u.samples * v.samples)
        throw std::invalid_argument("sampleSlice: base, axes and output size disagree");
    stats_ = {};
    if (out.empty()) {
        if (stats) *stats = stats_;
        return;
    }
    base_.assign(base.begin(), base.end());
    uDof_ = u.dof;
    vDof_ = v.dof;
    nu_ = u.samples;
    out_ = out;
    // The sample points exactly as CSpaceMap::sampleSlice computes them.
    us_.resize(u.samples);
    for (std::size_t i = 0; i < u.samples; ++i)
        us_[i] = u.lo + (static_cast<double>(i) + 0.5) * (u.hi - u.lo) / u.samples;
    vs_.resize(v.samples);
    for (std::size_t j = 0; j < v.samples; ++j)
        vs_[j] = v.lo + (static_cast<double>(j) + 0.5) * (v.hi - v.lo) / v.samples;
    // PreciseMap::classify throws for a configuration outside the DOF ranges; so does this.
    for (std::size_t k = 0; k < n; ++k) {
        const mm::Dof& d = map_.dofs()[k];
        const double lo = k == u.dof ? us_.front() : k == v.dof ? vs_.front() : base_[k];
        const double hi = k == u.dof ? us_.back() : k == v.dof ? vs_.back() : base_[k];
        if (!(lo >= d.lo && hi <= d.hi))
            throw std::out_of_range("sampleSlice: " + d.fullName + " leaves its range");
    }
    for (std::size_t k = 0; k < n; ++k)
        std::fill(columns_[k].begin(), columns_[k].end(), base_[k]);
    refine(tape_, Block{0, u.samples, 0, v.samples});
    if (stats) *stats = stats_;
}

void PreciseSliceRasteriser::fill(Block b, mm::Classification c) {
    for (std::size_t j = b.j0; j < b.j1; ++j)
        std::fill_n(out_.begin() + static_cast<std::ptrdiff_t>(j * nu_ + b.i0), b.i1 - b.i0, c);
    stats_.filledPixels += (b.i1 - b.i0) * (b.j1 - b.j0);
}

void PreciseSliceRasteriser::refine(const kernel::Tape& tape, Block b) {
    const std::size_t pixels = (b.i1 - b.i0) * (b.j1 - b.j0);
    kernel::Box box;
    for (std::size_t k = 0; k < dims_.size(); ++k)
        box.set(dims_[k], kernel::Interval(base_[k]));
    // Samples increase with their index, so the first and last bound the block's samples.
    box.set(dims_[uDof_], kernel::Interval(us_[b.i0], us_[b.i1 - 1]));
    box.set(dims_[vDof_], kernel::Interval(vs_[b.j0], vs_[b.j1 - 1]));
    auto [range, pruned] = interval_.evalAndPrune(tape, box, kernel::PruneMode::Exact);
    ++stats_.intervalBoxes;
    const double tol = map_.tolerance();
    if (range.lo() > tol) return fill(b, mm::Classification::Safe);
    if (range.hi() < -tol) return fill(b, mm::Classification::Prohibited);
    if (range.lo() >= -tol && range.hi() <= tol) return fill(b, mm::Classification::Contact);
    if (pixels <= kLeafPixels) return evaluateLeaf(pruned, b);
    const std::size_t wi = b.i1 - b.i0, wj = b.j1 - b.j0;
    // Split the longer side (both when square-ish), halving the block's pixels at least.
    const bool splitI = wi >= 2 && 2 * wi >= wj;
    const bool splitJ = wj >= 2 && 2 * wj >= wi;
    const std::size_t mi = splitI ? b.i0 + wi / 2 : b.i1;
    const std::size_t mj = splitJ ? b.j0 + wj / 2 : b.j1;
    refine(pruned, Block{b.i0, mi, b.j0, mj});
    if (splitI) refine(pruned, Block{mi, b.i1, b.j0, mj});
    if (splitJ) refine(pruned, Block{b.i0, mi, mj, b.j1});
    if (splitI && splitJ) refine(pruned, Block{mi, b.i1, mj, b.j1});
}

void PreciseSliceRasteriser::evaluateLeaf(const kernel::Tape& tape, Block b) {
    std::vector<double>& cu = columns_[uDof_];
    std::vector<double>& cv = columns_[vDof_];
    std::size_t m = 0;
    for (std::size_t j = b.j0; j < b.j1; ++j)
        for (std::size_t i = b.i0; i < b.i1; ++i, ++m) {
            cu[m] = us_[i];
            cv[m] = vs_[j];
        }
    batch_.eval(tape, coords_, m, values_.data());
    m = 0;
    for (std::size_t j = b.j0; j < b.j1; ++j)
        for (std::size_t i = b.i0; i < b.i1; ++i, ++m)
            out_[j * nu_ + i] = classOf(values_[m]);
    stats_.evaluatedPixels += m;
    stats_.leafTapeClauses += tape.size();
    ++stats_.leaves;
}

void rasteriseSlice(const mm::CSpaceMap& map, std::span<const double> base, const mm::SliceAxis& u,
                    const mm::SliceAxis& v, std::span<mm::Classification> out,
                    SliceRasterStats* stats) {
    if (const auto* precise = dynamic_cast<const mm::PreciseMap*>(&map)) {
        PreciseSliceRasteriser(*precise).sample(base, u, v, out, stats);
        return;
    }
    map.sampleSlice(base, u, v, out);
    if (stats) {
        *stats = {};
        stats->evaluatedPixels = out.size();
    }
}

} // namespace orienteer::ui
