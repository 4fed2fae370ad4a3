#include "precise_division.hpp"
#include "glued_faces.hpp"

#include <algorithm>
#include <cmath>

namespace orienteer::mapmakers::detail {

namespace {
/// Examinations between two looks at the clock.
constexpr std::size_t kClockEvery = 256;
/// A tape shorter than this is handed down unpruned (DivisionSettings::pruneMinClauses): the
/// omnimodel projections' threshold.
constexpr std::size_t kPruneMinClauses = 32;

/// A cell is examined for its class only (Safe, Prohibited or Contact at ±tolerance; its tape
/// serves refine() and its children's classes), so its tape is pruned with PruneMode::Band
/// (kernel/prune.hpp): every class and every value within the tolerance is the map's at every
/// configuration of the cell, so a Prohibited cell is still a proof, yet pairs far from the
/// cell (a separation guard above the tolerance) drop out of the tape.
kernel::DivisionSettings settingsOf(const PlanBudget& budget, double tolerance) {
    kernel::DivisionSettings s;
    s.cancel = budget.cancel();
    s.pruneMinClauses = kPruneMinClauses;
    s.mode = kernel::PruneMode::Band;
    s.tolerance = tolerance;
    return s;
}
} // namespace

PreciseDivision::PreciseDivision(const PreciseMap& map, int startDepth, int maxDepth,
                                 PlanBudget& budget, const FixedDofs& fixed)
    : map_(map), dofs_(map.dofs().size()), fixed_(fixed), tolerance_(map.tolerance()),
      maxDepth_(maxDepth), budget_(budget) {
    fixed_.at.resize(dofs_);
    std::vector<double> lo, hi;
    std::vector<int> depth(dofs_, 0);
    for (std::size_t k = 0; k < dofs_; ++k) {
        const Dof& d = map.dofs()[k];
        dims_.push_back(kernel::Dimension::named(d.fullName));
        lo.push_back(fixed_.at[k] ? *fixed_.at[k] : d.lo);
        hi.push_back(fixed_.at[k] ? *fixed_.at[k] : d.hi);
        if (fixed_.at[k]) depth[k] = maxDepth; // never halved (split() and refinable())
    }
    add(lo, hi, depth);
    target_.assign(dofs_, std::clamp(startDepth, 0, maxDepth));
    Node root = 0;
    kernel::Division<PreciseDivision>(*this, settingsOf(budget, tolerance_))
        .descend(map.tape(), root);
}

PreciseDivision::Node PreciseDivision::add(std::span<const double> lo, std::span<const double> hi,
                                           std::span<const int> depth) {
    nodes_.emplace_back();
    lo_.insert(lo_.end(), lo.begin(), lo.end());
    hi_.insert(hi_.end(), hi.begin(), hi.end());
    depth_.insert(depth_.end(), depth.begin(), depth.end());
    return static_cast<Node>(nodes_.size() - 1);
}

const kernel::Box& PreciseDivision::box(const Region& n) {
    for (std::size_t k = 0; k < dofs_; ++k)
        box_.set(dims_[k], kernel::Interval(lo(n)[k], hi(n)[k]));
    return box_;
}

void PreciseDivision::divide(const kernel::Division<PreciseDivision>& d, Region& n,
                             const kernel::Examination& e) {
    const kernel::Interval range = e.range();
    // Strictly beyond the tolerance over the closed box: PreciseMap::classify's Safe and
    // Prohibited (|v| ≤ tolerance is contact) at every configuration of the cell.
    if (range.lo() > tolerance_) {
        nodes_[n].kind = CellTree::Kind::Safe;
        return;
    }
    if (range.hi() < -tolerance_) {
        nodes_[n].kind = CellTree::Kind::Prohibited;
        return;
    }
    nodes_[n].kind = CellTree::Kind::Contact;
    if (++examined_ % kClockEvery == 0 && budget_.expired()) timedOut_ = true;
    bool below = false;
    for (std::size_t k = 0; k < dofs_; ++k)
        below = below || depth(n, k) < target_[k];
    if (!below || timedOut_) {
        nodes_[n].tape = e.tape();
        return;
    }
    split(d, n, e.tape());
}

void PreciseDivision::split(const kernel::Division<PreciseDivision>& d, Node n,
                            const kernel::Tape& tape) {
    std::size_t k = dofs_;
    for (std::size_t j = 0; j < dofs_; ++j)
        if (depth(n, j) < target_[j] && (k == dofs_ || depth(n, j) < depth(n, k))) k = j;
    const std::vector<double> l(lo(n).begin(), lo(n).end()), h(hi(n).begin(), hi(n).end());
    std::vector<int> dep(&depth_[n * dofs_], &depth_[n * dofs_] + dofs_);
    ++dep[k];
    const double at = 0.5 * (l[k] + h[k]);
    std::vector<double> mid = h;
    mid[k] = at;
    const Node lower = add(l, mid, dep);
    mid = l;
    mid[k] = at;
    const Node upper = add(mid, h, dep);
    Cell& c = nodes_[n];
    c.kind = CellTree::Kind::Split;
    c.dof = static_cast<std::uint32_t>(k);
    c.at = at;
    c.lower = lower;
    c.upper = upper;
    c.tape = {};
    ++leafCount_;
    for (Node child : {lower, upper})
        d.descend(tape, child);
}

bool PreciseDivision::refinable(Node n) const {
    if (nodes_[n].kind != CellTree::Kind::Contact) return false;
    for (std::size_t k = 0; k < dofs_; ++k)
        if (depth(n, k) < maxDepth_) return true;
    return false;
}

void PreciseDivision::refine(Node n) {
    if (!refinable(n)) return;
    for (std::size_t k = 0; k < dofs_; ++k)
        target_[k] = std::min(maxDepth_, depth(n, k) + 1);
    const kernel::Tape tape = nodes_[n].tape;
    split(kernel::Division<PreciseDivision>(*this, settingsOf(budget_, tolerance_)), n, tape);
}

std::vector<PreciseDivision::Node> PreciseDivision::leavesAt(std::span<const double> q) const {
    // Closed cells: a point on a split plane lies in both halves (collect's box test with the
    // point as its box).
    std::vector<Node> out;
    collect(q, q, out);
    return out;
}

void PreciseDivision::leavesUnder(Node n, std::vector<Node>& out) const {
    std::vector<Node> stack{n};
    while (!stack.empty()) {
        const Node m = stack.back();
        stack.pop_back();
        const Cell& c = nodes_[m];
        if (c.kind != CellTree::Kind::Split) {
            out.push_back(m);
            continue;
        }
        stack.push_back(c.upper);
        stack.push_back(c.lower);
    }
}

void PreciseDivision::collect(std::span<const double> qlo, std::span<const double> qhi,
                              std::vector<Node>& out) const {
    std::vector<Node>& stack = stack_;
    stack.assign(1, 0);
    while (!stack.empty()) {
        const Node n = stack.back();
        stack.pop_back();
        const Cell& c = nodes_[n];
        if (c.kind != CellTree::Kind::Split) {
            out.push_back(n);
            continue;
        }
        // Closed cells: a query touching the split plane meets both sides. Lower first.
        if (qhi[c.dof] >= c.at) stack.push_back(c.upper);
        if (qlo[c.dof] <= c.at) stack.push_back(c.lower);
    }
}

template <class Accept>
void PreciseDivision::acrossPlane(Node n, std::size_t k, double myValue, double planeAt,
                                  Accept accept, std::vector<Adjacency>& out) const {
    std::vector<double>&qlo = qlo_, &qhi = qhi_;
    qlo.assign(lo(n).begin(), lo(n).end());
    qhi.assign(hi(n).begin(), hi(n).end());
    qlo[k] = qhi[k] = planeAt;
    std::vector<Node>& found = found_;
    found.clear();
    collect(qlo, qhi, found);
    const auto al = lo(n), ah = hi(n);
    for (const Node b : found) {
        if (b == n) continue;
        const auto bl = lo(b), bh = hi(b);
        if (!accept(bl[k], bh[k])) continue;
        // A face patch of positive measure: overlap in every other DOF not fixed (a fixed DOF
        // is the one value in every cell).
        bool patch = true;
        for (std::size_t j = 0; j < dofs_ && patch; ++j)
            if (j != k && !fixed_.at[j]) patch = std::min(ah[j], bh[j]) > std::max(al[j], bl[j]);
        if (patch) out.push_back({b, static_cast<std::uint32_t>(k), myValue, planeAt});
    }
}

void PreciseDivision::neighbours(Node n, std::vector<Adjacency>& out) const {
    // CellGraph::neighbours over the division's own tree (the same seams, the same order); a
    // fixed DOF is the one value in every cell and has no faces.
    const auto l = lo(n), h = hi(n);
    for (std::size_t k = 0; k < dofs_; ++k) {
        if (fixed_.at[k]) continue;
        detail::forEachGluedFace(map_.dofs()[k], l[k], h[k],
                                 [&](double myValue, double planeAt, auto accept) {
                                     acrossPlane(n, k, myValue, planeAt, accept, out);
                                 });
    }
}

CellTree PreciseDivision::cells() {
    std::vector<CellTree::Node> out;
    out.reserve(nodes_.size());
    leaves_.clear();
    // Preorder: a split's lower subtree follows it, then its upper one (CellTree's layout).
    // patch: the index in out of the split whose upper child the node is (none: −1).
    std::vector<Node> todo{0};
    std::vector<std::size_t> patch{static_cast<std::size_t>(-1)};
    while (!todo.empty()) {
        const Node n = todo.back();
        const std::size_t p = patch.back();
        todo.pop_back();
        patch.pop_back();
        if (p != static_cast<std::size_t>(-1))
            out[p].upper = static_cast<std::uint32_t>(out.size());
        const Cell& c = nodes_[n];
        if (c.kind == CellTree::Kind::Split) {
            out.push_back({CellTree::Kind::Split, c.dof, 0, c.at});
            todo.push_back(c.upper);
            patch.push_back(out.size() - 1);
            todo.push_back(c.lower);
            patch.push_back(static_cast<std::size_t>(-1));
        } else {
            out.push_back({c.kind, 0, 0, 0});
            leaves_.push_back(n);
        }
    }
    std::vector<CellTree::DofRange> ranges;
    std::vector<std::uint32_t> index(dofs_, 0); // a DOF's index among those not fixed
    for (std::size_t k = 0; k < dofs_; ++k) {
        const Dof& d = map_.dofs()[k];
        if (fixed_.at[k]) continue;
        index[k] = static_cast<std::uint32_t>(ranges.size());
        ranges.push_back({d.fullName, d.lo, d.hi, wraps(d)});
    }
    for (CellTree::Node& n : out)
        if (n.kind == CellTree::Kind::Split) n.dof = index[n.dof];
    return CellTree("analytic", true, std::move(ranges), std::move(out));
}

} // namespace orienteer::mapmakers::detail
