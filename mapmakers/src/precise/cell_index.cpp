#include "cell_index.hpp"

#include "orienteer/kernel/division.hpp"

#include <algorithm>
#include <deque>
#include <memory>
#include <random>

namespace orienteer::mapmakers::detail {

namespace {

// Budget: interval evaluations (with pruning, some 100 ns a clause) of about 2·10^6 clauses in
// all (so at least 64 examinations of the whole tape), at most 16383 cells, none narrower than 1/64
// of a DOF's range; leaf tapes of at most a quarter of the map's tape each and 10^6 clauses
// together. A probe of 16 finest cells about scattered points comes first: where under a fifth of
// them is decided or prunes to a short tape (loose rotation bounds on most 6-DOF maps), no index
// would pay for itself, and none is built.
constexpr double kWorkBudget = 2e6;
constexpr double kMinCells = 64;
constexpr std::size_t kProbes = 16;
constexpr double kMinUseful = 0.2;
constexpr std::size_t kMaxCells = 16383;
constexpr double kMinFraction = 1.0 / 64;
constexpr std::size_t kLeafShare = 4;
constexpr std::size_t kLeafClauseCap = 1000000;
constexpr std::size_t kMaxSplitDofs = 4; // maps of up to this many DOFs split every DOF

struct Cell {
    std::vector<double> lo, hi;
    std::uint32_t node = 0;
    kernel::Interval range;
    kernel::Tape tape; ///< valid inside the cell (pruned to it)
};

/// Examines one cell over its parent's tape (kernel/division.hpp) and keeps its range and its
/// tape pruned to it; the loop below decides what to do with it.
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
    kernel::Examine examine(const Cell&) const { return kernel::Examine::Prune; }
    void divide(const kernel::Division<CellStep>&, Cell& c, const kernel::Examination& e) {
        c.range = e.range();
        c.tape = e.tape();
    }
};

// A cell waiting to be examined, with the tape pruned to its parent.
struct Pending {
    std::vector<double> lo, hi;
    std::uint32_t node;
    std::shared_ptr<const kernel::Tape> parent;
};

} // namespace

std::size_t CellIndex::leafClauses() const {
    std::size_t n = 0;
    for (const kernel::QueryTape& t : tapes_)
        n += t.size();
    return n;
}

CellIndex::CellIndex(const std::vector<Dof>& dofs, const std::vector<kernel::Dimension>& dims,
                     const kernel::Tape& tape, double tolerance)
    : tolerance_(tolerance) {
    std::vector<std::size_t> split; // DOFs with a range to split
    for (std::size_t i = 0; i < dofs.size(); ++i)
        if (dofs[i].hi > dofs[i].lo &&
            (dofs.size() <= kMaxSplitDofs || dofs[i].type == DofType::Translate))
            split.push_back(i);
    // A tape too long for 64 full examinations within the budget gets no index: the tree could
    // not grow deep enough to decide anything.
    if (split.empty() || tape.size() == 0 ||
        kMinCells * static_cast<double>(tape.size()) > kWorkBudget)
        return;
    CellStep step{dims, {}};
    // A cell serves only classes (decided at ±tolerance, or its leaf tape's), so its tape is
    // Band-pruned (kernel/prune.hpp): every class inside the cell is the map's, and the pairs far
    // from it drop out.
    const kernel::Division<CellStep> division(step, {.mode = kernel::PruneMode::Band,
                                                     .pruneMinClauses = 64,
                                                     .cancel = nullptr,
                                                     .tolerance = tolerance});
    const std::size_t shortTape = std::max<std::size_t>(1, tape.size() / kLeafShare);
    auto decides = [&](const Cell& c) {
        return !c.range.isEmpty() && (c.range.lo() > tolerance || c.range.hi() < -tolerance);
    };
    {
        std::mt19937 rng(3);
        std::size_t useful = 0;
        for (std::size_t r = 0; r < kProbes; ++r) {
            Cell c;
            for (std::size_t i = 0; i < dofs.size(); ++i) {
                const double x =
                    std::uniform_real_distribution<double>(dofs[i].lo, dofs[i].hi)(rng);
                const bool small = std::find(split.begin(), split.end(), i) != split.end();
                const double h = 0.5 * kMinFraction * (dofs[i].hi - dofs[i].lo);
                c.lo.push_back(small ? std::max(dofs[i].lo, x - h) : dofs[i].lo);
                c.hi.push_back(small ? std::min(dofs[i].hi, x + h) : dofs[i].hi);
            }
            division.descend(tape, c);
            useful += decides(c) || c.tape.size() <= shortTape;
        }
        if (static_cast<double>(useful) < kMinUseful * kProbes) return;
    }
    // Breadth first: every cell of one depth before the next, so that the budget leaves the tree
    // even over the space rather than deep in its first corner.
    double work = 0;
    std::size_t leafClauses = 0;
    auto keepTape = [&](Node& n, const kernel::Tape& t) {
        if (t.size() > shortTape || leafClauses + t.size() > kLeafClauseCap) return;
        n.tape = static_cast<std::int32_t>(tapes_.size());
        tapes_.emplace_back(t, dims);
        leafClauses += t.size();
    };
    nodes_.emplace_back();
    std::deque<Pending> queue;
    {
        Pending root{{}, {}, 0, std::make_shared<const kernel::Tape>(tape)};
        for (const Dof& d : dofs) {
            root.lo.push_back(d.lo);
            root.hi.push_back(d.hi);
        }
        queue.push_back(std::move(root));
    }
    while (!queue.empty()) {
        Pending p = std::move(queue.front());
        queue.pop_front();
        if (work + static_cast<double>(p.parent->size()) > kWorkBudget) {
            // Out of budget: a leaf with its parent's tape, which is valid here too.
            keepTape(nodes_[p.node], *p.parent);
            continue;
        }
        Cell c;
        c.lo = std::move(p.lo);
        c.hi = std::move(p.hi);
        c.node = p.node;
        division.descend(*p.parent, c);
        work += static_cast<double>(p.parent->size());
        p.parent.reset();
        if (decides(c)) {
            nodes_[c.node].cls = c.range.lo() > tolerance ? 2 : 0;
            continue;
        }
        // Split the widest split DOF (relative to its range), if still wide enough.
        std::size_t best = split.front();
        double widest = 0;
        for (std::size_t i : split) {
            const double w = (c.hi[i] - c.lo[i]) / (dofs[i].hi - dofs[i].lo);
            if (w > widest) widest = w, best = i;
        }
        if (widest <= kMinFraction || nodes_.size() + 2 > kMaxCells || c.tape.size() <= 1) {
            keepTape(nodes_[c.node], c.tape);
            continue;
        }
        const double mid = 0.5 * (c.lo[best] + c.hi[best]);
        const auto child = static_cast<std::uint32_t>(nodes_.size());
        nodes_[c.node].dof = static_cast<std::int16_t>(best);
        nodes_[c.node].split = mid;
        nodes_[c.node].child = child;
        nodes_.emplace_back();
        nodes_.emplace_back();
        const auto here = std::make_shared<const kernel::Tape>(std::move(c.tape));
        for (std::uint32_t side = 0; side < 2; ++side) {
            Pending k{c.lo, c.hi, child + side, here};
            (side == 0 ? k.hi : k.lo)[best] = mid;
            queue.push_back(std::move(k));
        }
    }
}

} // namespace orienteer::mapmakers::detail
