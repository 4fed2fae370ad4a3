// PreciseMap::sampleSlice and sampleField by interval pruning over the kernel's division (thesis
// §3.2.10, as in libfive's renderer; grid_division.hpp). Both read the map's compiled tape, so
// the values are classify's.
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/mapmakers/periodic.hpp"

#include "grid_division.hpp"

#include "orienteer/kernel/eval_batch.hpp"
#include "orienteer/kernel/interval.hpp"
#include "orienteer/kernel/tape.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orienteer::mapmakers {

namespace {

using detail::Columns;
using detail::GridBlock;
using detail::kLeafPoints;

// The slice as a quadtree over the image (grid_division.hpp): a block of pixels proven safe,
// prohibited or contact is filled; blocks of at most kLeafPoints pixels are evaluated in one batch
// on their pruned tape.
class SliceRaster {
  public:
    using Block = GridBlock<2>;

    SliceRaster(const PreciseMap& map, std::span<const double> base, const SliceAxis& u,
                const SliceAxis& v, std::span<Classification> out)
        : map_(map), base_(base.begin(), base.end()), uDof_(u.dof), vDof_(v.dof), nu_(u.samples),
          out_(out), columns_(map.dofs(), base) {
        // The sample points exactly as CSpaceMap::sampleSlice computes them.
        us_.resize(u.samples);
        for (std::size_t i = 0; i < u.samples; ++i)
            us_[i] = u.lo + (static_cast<double>(i) + 0.5) * (u.hi - u.lo) / u.samples;
        vs_.resize(v.samples);
        for (std::size_t j = 0; j < v.samples; ++j)
            vs_[j] = v.lo + (static_cast<double>(j) + 0.5) * (v.hi - v.lo) / v.samples;
    }

    /// classify throws for a configuration outside the DOF ranges; so does this.
    void checkRanges() const {
        const std::vector<Dof>& dofs = map_.dofs();
        for (std::size_t k = 0; k < dofs.size(); ++k) {
            const double lo = k == uDof_ ? us_.front() : k == vDof_ ? vs_.front() : base_[k];
            const double hi = k == uDof_ ? us_.back() : k == vDof_ ? vs_.back() : base_[k];
            if (!(lo >= dofs[k].lo && hi <= dofs[k].hi))
                throw std::out_of_range("sampleSlice: " + dofs[k].fullName + " leaves its range");
        }
    }

    SliceRasterStats run() {
        detail::GridDivision<2, SliceRaster> grid(columns_.baseBox(base_),
                                                  {columns_.dims[uDof_], columns_.dims[vDof_]},
                                                  {&us_, &vs_}, *this);
        grid.run(map_.tape());
        return stats_;
    }

    // --- GridDivision's leaves ---
    bool fill(const Block& b, const kernel::Examination& e) {
        ++stats_.intervalBoxes;
        const double tol = map_.tolerance();
        const kernel::Interval range = e.range();
        if (range.lo() > tol) return fill(b, Classification::Safe);
        if (range.hi() < -tol) return fill(b, Classification::Prohibited);
        if (range.lo() >= -tol && range.hi() <= tol) return fill(b, Classification::Contact);
        return false;
    }

    void evaluate(const Block& b, const kernel::Tape& tape) {
        std::vector<double>& cu = columns_.values[uDof_];
        std::vector<double>& cv = columns_.values[vDof_];
        std::size_t m = 0;
        for (std::size_t j = b.lo[1]; j < b.hi[1]; ++j)
            for (std::size_t i = b.lo[0]; i < b.hi[0]; ++i, ++m) {
                cu[m] = us_[i];
                cv[m] = vs_[j];
            }
        batch_.eval(tape, columns_.coords, m, columns_.out.data());
        m = 0;
        for (std::size_t j = b.lo[1]; j < b.hi[1]; ++j)
            for (std::size_t i = b.lo[0]; i < b.hi[0]; ++i, ++m)
                out_[j * nu_ + i] = classOf(columns_.out[m]);
        stats_.evaluatedPixels += m;
        stats_.leafTapeClauses += tape.size();
        ++stats_.leaves;
    }

  private:
    Classification classOf(double potential) const {
        // PreciseMap::classify's rule.
        if (std::abs(potential) <= map_.tolerance()) return Classification::Contact;
        return potential < 0 ? Classification::Prohibited : Classification::Safe;
    }

    bool fill(const Block& b, Classification c) {
        for (std::size_t j = b.lo[1]; j < b.hi[1]; ++j)
            std::fill_n(out_.begin() + static_cast<std::ptrdiff_t>(j * nu_ + b.lo[0]),
                        b.hi[0] - b.lo[0], c);
        stats_.filledPixels += b.count();
        return true;
    }

    const PreciseMap& map_;
    std::vector<double> base_, us_, vs_;
    std::size_t uDof_, vDof_, nu_;
    std::span<Classification> out_;
    Columns columns_;
    kernel::BatchEvaluator batch_;
    SliceRasterStats stats_;
};

// The potential on a 3-D grid as an octree over the grid points (the slice's quadtree in 3-D). A
// block whose interval over its points' box is beyond the contact band keeps only its sign —
// every point gets the interval bound nearest zero — and its pruned tape; other blocks split,
// down to leaves of at most kLeafPoints points evaluated in one batch on their pruned tape.
// Afterwards every filled point next to a point of the other sign is evaluated exactly on its
// block's tape, so every value the contour interpolates is the potential itself.
class PrunedField {
  public:
    using Block = GridBlock<3>;

    PrunedField(const PreciseMap& map, std::span<const double> base, const FieldGrid& grid)
        : map_(map), base_(base.begin(), base.end()), grid_(grid),
          n_(grid.n), field_{grid.dofs, n_, std::vector<double>(n_ * n_ * n_)},
          owner_(n_ * n_ * n_, kExact), columns_(map.dofs(), base) {
        for (std::size_t k = 0; k < 3; ++k) {
            at_[k].resize(n_);
            for (std::size_t i = 0; i < n_; ++i)
                at_[k][i] = grid.coordinate(k, i);
        }
    }

    SampledField run() {
        detail::GridDivision<3, PrunedField> grid(columns_.baseBox(base_),
                                                  {columns_.dims[grid_.dofs[0]],
                                                   columns_.dims[grid_.dofs[1]],
                                                   columns_.dims[grid_.dofs[2]]},
                                                  {&at_[0], &at_[1], &at_[2]}, *this);
        grid.run(map_.tape());
        exactAtSignChanges();
        return std::move(field_);
    }

    // --- GridDivision's leaves ---
    bool fill(const Block& b, const kernel::Examination& e) {
        const double tol = map_.tolerance();
        const kernel::Interval range = e.range();
        if (!(range.lo() > tol || range.hi() < -tol)) return false;
        const double v = range.lo() > tol ? range.lo() : range.hi();
        const auto id = static_cast<std::uint32_t>(tapes_.size());
        tapes_.push_back(e.tape());
        for (std::size_t c = b.lo[2]; c < b.hi[2]; ++c)
            for (std::size_t bb = b.lo[1]; bb < b.hi[1]; ++bb)
                for (std::size_t a = b.lo[0]; a < b.hi[0]; ++a) {
                    field_.values[index(a, bb, c)] = v;
                    owner_[index(a, bb, c)] = id;
                }
        return true;
    }

    void evaluate(const Block& b, const kernel::Tape& tape) {
        std::vector<std::size_t>& points = points_;
        points.clear();
        for (std::size_t c = b.lo[2]; c < b.hi[2]; ++c)
            for (std::size_t bb = b.lo[1]; bb < b.hi[1]; ++bb)
                for (std::size_t a = b.lo[0]; a < b.hi[0]; ++a)
                    points.push_back(index(a, bb, c));
        evaluate(tape, points);
    }

  private:
    static constexpr std::uint32_t kExact = ~std::uint32_t{0};

    std::size_t index(std::size_t a, std::size_t b, std::size_t c) const {
        return (c * n_ + b) * n_ + a;
    }

    // Exact potentials at grid points (indices), kLeafPoints at a time.
    void evaluate(const kernel::Tape& tape, std::span<const std::size_t> points) {
        for (std::size_t start = 0; start < points.size(); start += kLeafPoints) {
            const std::size_t m = std::min(kLeafPoints, points.size() - start);
            for (std::size_t i = 0; i < m; ++i) {
                const std::size_t p = points[start + i];
                columns_.values[grid_.dofs[0]][i] = at_[0][p % n_];
                columns_.values[grid_.dofs[1]][i] = at_[1][(p / n_) % n_];
                columns_.values[grid_.dofs[2]][i] = at_[2][p / (n_ * n_)];
            }
            batch_.eval(tape, columns_.coords, m, columns_.out.data());
            for (std::size_t i = 0; i < m; ++i) {
                field_.values[points[start + i]] = columns_.out[i];
                owner_[points[start + i]] = kExact;
            }
        }
    }

    void exactAtSignChanges() {
        // A contour cuts an edge where one end is >= 0 and the other < 0.
        std::vector<std::vector<std::size_t>> wanted(tapes_.size());
        const std::size_t strides[3] = {1, n_, n_ * n_};
        for (std::size_t c = 0; c < n_; ++c)
            for (std::size_t b = 0; b < n_; ++b)
                for (std::size_t a = 0; a < n_; ++a) {
                    const std::size_t p = index(a, b, c);
                    if (owner_[p] == kExact) continue;
                    const bool outside = field_.values[p] >= 0;
                    const std::size_t at[3] = {a, b, c};
                    bool change = false;
                    for (std::size_t k = 0; k < 3 && !change; ++k) {
                        if (at[k] > 0) change = (field_.values[p - strides[k]] >= 0) != outside;
                        if (!change && at[k] + 1 < n_)
                            change = (field_.values[p + strides[k]] >= 0) != outside;
                    }
                    if (change) wanted[owner_[p]].push_back(p);
                }
        for (std::size_t t = 0; t < tapes_.size(); ++t)
            if (!wanted[t].empty()) evaluate(tapes_[t], wanted[t]);
    }

    const PreciseMap& map_;
    std::vector<double> base_;
    FieldGrid grid_;
    std::size_t n_;
    SampledField field_;
    std::vector<std::uint32_t> owner_; ///< per point: its filled block's tape, or kExact
    std::vector<kernel::Tape> tapes_;  ///< pruned tapes of the filled blocks
    std::array<std::vector<double>, 3> at_;
    Columns columns_;
    std::vector<std::size_t> points_; ///< scratch: a leaf block's point indices
    kernel::BatchEvaluator batch_;
};

} // namespace

void PreciseMap::sampleSlice(std::span<const double> base, const SliceAxis& u, const SliceAxis& v,
                             std::span<Classification> out) const {
    sampleSlice(base, u, v, out, nullptr);
}

void PreciseMap::sampleSlice(std::span<const double> base, const SliceAxis& u, const SliceAxis& v,
                             std::span<Classification> out, SliceRasterStats* stats) const {
    const std::size_t n = dofs_.size();
    if (base.size() != n || u.dof >= n || v.dof >= n || u.dof == v.dof ||
        out.size() != u.samples * v.samples)
        throw std::invalid_argument("sampleSlice: base, axes and output size disagree");
    if (out.empty()) {
        if (stats) *stats = {};
        return;
    }
    std::vector<double> wrapped(base.begin(), base.end()); // periodic.hpp: any turn will do
    for (std::size_t k = 0; k < wrapped.size(); ++k)
        wrapped[k] = wrapValue(dofs_[k], wrapped[k]);
    base = wrapped;
    SliceRaster raster(*this, base, u, v, out);
    raster.checkRanges();
    const SliceRasterStats s = raster.run();
    if (stats) *stats = s;
}

SampledField PreciseMap::sampleField(std::span<const double> base, const FieldGrid& grid) const {
    checkFieldGrid(dofs_.size(), base, grid);
    std::vector<double> wrapped(base.begin(), base.end()); // periodic.hpp: any turn will do
    for (std::size_t k = 0; k < wrapped.size(); ++k)
        wrapped[k] = wrapValue(dofs_[k], wrapped[k]);
    base = wrapped;
    // classify throws for a configuration outside the DOF ranges; so does this.
    for (std::size_t k = 0; k < dofs_.size(); ++k) {
        double lo = base[k], hi = base[k];
        for (std::size_t a = 0; a < 3; ++a)
            if (grid.dofs[a] == k) {
                lo = grid.lo[a];
                hi = grid.hi[a];
            }
        if (!(lo >= dofs_[k].lo && hi <= dofs_[k].hi))
            throw std::out_of_range("sampleField: " + dofs_[k].fullName + " leaves its range");
    }
    return PrunedField(*this, base, grid).run();
}

} // namespace orienteer::mapmakers
