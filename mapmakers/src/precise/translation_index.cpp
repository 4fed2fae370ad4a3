#include "translation_index.hpp"

#include "orienteer/kernel/division.hpp"

#include <algorithm>
#include <random>

namespace orienteer::mapmakers::detail {

namespace {

// Budget: interval evaluations (with pruning, some 100 ns a clause) of about 10^6 clauses in
// all, at most 8191 cells, none narrower than 1/64 of a DOF's range; a tape too long for 64
// cells gets no index. An index that decides under a fifth of a scattered sample is dropped:
// rotation ranges make the bounds of most 6-DOF maps too loose for cells over translations
// alone to decide.
constexpr double kClauseBudget = 1e6;
constexpr double kMinCells = 64;
constexpr std::size_t kProbes = 16;
constexpr double kMinDecided = 0.2;
constexpr std::size_t kMaxCells = 8191;
constexpr double kMinFraction = 1.0 / 64;

struct Cell {
    std::vector<double> lo, hi;
    std::uint32_t node = 0;
    kernel::Interval range;
    kernel::Tape tape; ///< valid inside the cell (pruned to it)
};

/// Examines one cell over its parent's tape (kernel/division.hpp) and keeps its range and its
/// tape pruned to it; the breadth-first loop below decides what to do with it.
struct CellStep {
    using Region = Cell;
    using Result = void;
    const std::vector<kernel::Dimension>& dims;
    kernel::Box scratch;

    const kernel::Box& box(const Cell& c) {
        for (std::size_t i = 0; i < dims.size(); ++i)
            scratch.set(dims[i], kernel::Interval(c.lo[i], c.hi[i]));
        return scratch;
    }
    bool prune = true;

    kernel::Examine examine(const Cell&) const {
        return prune ? kernel::Examine::Prune : kernel::Examine::Range;
    }
    void divide(const kernel::Division<CellStep>&, Cell& c, const kernel::Examination& e) {
        c.range = e.range();
        c.tape = e.tape();
    }
};

} // namespace

TranslationIndex::TranslationIndex(const std::vector<Dof>& dofs,
                                   const std::vector<kernel::Dimension>& dims,
                                   const kernel::Tape& tape, double tolerance) {
    std::vector<std::size_t> moving; // translation DOFs with a range to split
    for (std::size_t i = 0; i < dofs.size(); ++i)
        if (dofs[i].type == DofType::Translate && dofs[i].hi > dofs[i].lo) moving.push_back(i);
    if (moving.empty() || tape.size() == 0) return;
    const double cells = kClauseBudget / static_cast<double>(tape.size());
    if (cells < kMinCells) return;
    const auto budget = static_cast<std::size_t>(std::min(cells, static_cast<double>(kMaxCells)));
    CellStep step{dims, {}, false};
    // A cell serves only its class (decided or not at ±tolerance), so its tape is Band-pruned
    // (kernel/prune.hpp): every class inside the cell is the map's, far pairs drop out.
    const kernel::Division<CellStep> division(step, {.mode = kernel::PruneMode::Band,
                                                     .pruneMinClauses = 64,
                                                     .cancel = nullptr,
                                                     .tolerance = tolerance});
    std::mt19937 rng(3);
    std::vector<double> q(dofs.size());
    auto decides = [&](const Cell& c) {
        return !c.range.isEmpty() && (c.range.lo() > tolerance || c.range.hi() < -tolerance);
    };
    {
        // Probe: cells of the finest size about scattered points. Where hardly any decides
        // (loose rotation bounds), no index would decide a fifth of the queries: build none.
        std::size_t decided = 0;
        for (std::size_t r = 0; r < kProbes; ++r) {
            Cell c;
            for (std::size_t i = 0; i < dofs.size(); ++i) {
                const double x =
                    std::uniform_real_distribution<double>(dofs[i].lo, dofs[i].hi)(rng);
                const bool small = std::find(moving.begin(), moving.end(), i) != moving.end();
                const double h = 0.5 * kMinFraction * (dofs[i].hi - dofs[i].lo);
                c.lo.push_back(small ? std::max(dofs[i].lo, x - h) : dofs[i].lo);
                c.hi.push_back(small ? std::min(dofs[i].hi, x + h) : dofs[i].hi);
            }
            division.descend(tape, c);
            decided += decides(c);
        }
        if (static_cast<double>(decided) < kMinDecided * kProbes) return;
    }
    step.prune = true;
    // Depth first (one pruned tape per level held at a time), no deeper than the budget would
    // allow were every cell split, plus a few levels: the undecided cells are a thin shell.
    std::size_t depthLimit = 3;
    for (std::size_t b = budget; b > 1; b /= 2)
        ++depthLimit;
    std::size_t examined = 0;
    nodes_.emplace_back();
    auto visit = [&](auto& self, Cell& c, const kernel::Tape& parent, std::size_t depth) -> void {
        division.descend(parent, c);
        ++examined;
        if (decides(c)) {
            nodes_[c.node].cls = c.range.lo() > tolerance ? 2 : 0;
            return;
        }
        // Split the widest translation DOF (relative to its range), if still wide enough.
        std::size_t best = moving.front();
        double widest = 0;
        for (std::size_t i : moving) {
            const double w = (c.hi[i] - c.lo[i]) / (dofs[i].hi - dofs[i].lo);
            if (w > widest) widest = w, best = i;
        }
        if (widest <= kMinFraction || depth >= depthLimit || examined + 2 > budget ||
            nodes_.size() + 2 > kMaxCells)
            return; // an undecided leaf
        const double mid = 0.5 * (c.lo[best] + c.hi[best]);
        const auto child = static_cast<std::uint32_t>(nodes_.size());
        nodes_[c.node].dof = static_cast<std::int16_t>(best);
        nodes_[c.node].split = mid;
        nodes_[c.node].child = child;
        nodes_.emplace_back();
        nodes_.emplace_back();
        const kernel::Tape here = c.tape; // valid in both halves
        c.tape = kernel::Tape();
        for (std::uint32_t side = 0; side < 2; ++side) {
            Cell k;
            k.lo = c.lo;
            k.hi = c.hi;
            (side == 0 ? k.hi : k.lo)[best] = mid;
            k.node = child + side;
            self(self, k, here, depth + 1);
        }
    };
    Cell root;
    for (const Dof& d : dofs) {
        root.lo.push_back(d.lo);
        root.hi.push_back(d.hi);
    }
    visit(visit, root, tape, 0);
    std::size_t decided = 0;
    const std::size_t samples = 256;
    for (std::size_t r = 0; r < samples; ++r) {
        for (std::size_t i = 0; i < q.size(); ++i)
            q[i] = std::uniform_real_distribution<double>(dofs[i].lo, dofs[i].hi)(rng);
        decided += classify(q.data()) >= 0;
    }
    if (static_cast<double>(decided) < kMinDecided * samples) nodes_ = {};
}

} // namespace orienteer::mapmakers::detail
