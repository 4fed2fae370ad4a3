#include "lazy_route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace orienteer::mapmakers::detail {

namespace {

using Node = PreciseDivision::Node;
using Config = std::vector<double>;
constexpr Node kNone = std::numeric_limits<Node>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();
/// What a unit of length inside a contact leaf costs against one inside a safe leaf: high
/// enough that a known safe detour wins over a slightly shorter undecided passage, low enough
/// that an undecided shortcut is tried before a long way round.
constexpr double kContactCost = 30;
/// The heuristic's weight (weighted A*): above 1 the search heads for the goal and expands far
/// fewer leaves, its route at most this much dearer than the cheapest; the path is shortened by
/// exact traces afterwards in any case.
constexpr double kGreed = 2;

} // namespace

LazyRouter::LazyRouter(PreciseDivision& division, const std::vector<Dof>& dofs, Config from,
                       Config to, PlanBudget& budget)
    : division_(division), dofs_(dofs), from_(std::move(from)), to_(std::move(to)),
      budget_(budget) {
    for (const Dof& d : dofs_)
        wraps_.push_back(wraps(d) ? 1 : 0);
    grow();
    auto allSafe = [&](const std::vector<Node>& ls) {
        return !ls.empty() && std::all_of(ls.begin(), ls.end(), [&](Node l) {
            return division_.kind(l) == CellTree::Kind::Safe;
        });
    };
    for (const Config& r : representatives(dofs_, to_)) {
        const std::vector<Node> ls = division_.leavesAt(r);
        if (!allSafe(ls)) continue;
        goals_.push_back(r);
        for (const Node l : ls)
            goal_[l] = 1;
    }
    Config c;
    for (const Config& r : representatives(dofs_, from_)) {
        const std::vector<Node> ls = division_.leavesAt(r);
        if (!allSafe(ls)) continue;
        for (const Node l : ls) {
            centre(l, c);
            const double d = distance(r, c);
            if (d < g_[l]) {
                g_[l] = d;
                push(l);
            }
        }
    }
}

void LazyRouter::grow() {
    const std::size_t n = division_.nodeCount();
    if (g_.size() >= n) return;
    neighbours_.resize(n);
    known_.resize(n, 0);
    goal_.resize(n, 0);
    g_.resize(n, kInf);
    parent_.resize(n, {kNone, 0, 0, 0});
    children_.resize(n);
    closed_.resize(n, 0);
}

double LazyRouter::distance(const Config& a, const Config& b) const {
    // The short way round a wrapping DOF (periodic.hpp), without shortWayLength's
    // allocations: the search only ranks routes by it.
    double s = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        double d = a[k] - b[k];
        if (wraps_[k]) d = std::remainder(d, 2 * std::numbers::pi);
        s += d * d;
    }
    return std::sqrt(s);
}

double LazyRouter::heuristic(const Config& c) const {
    double best = kInf;
    for (const Config& g : goals_)
        best = std::min(best, distance(c, g));
    return best;
}

double LazyRouter::weight(Node l) const {
    switch (division_.kind(l)) {
    case CellTree::Kind::Safe:
        return 1.0;
    case CellTree::Kind::Contact:
        return division_.refinable(l) ? kContactCost : 0.0;
    default:
        return 0.0; // prohibited, or no longer a leaf
    }
}

const std::vector<PreciseDivision::Adjacency>& LazyRouter::neighbours(Node l) {
    if (!known_[l]) {
        neighbours_[l].clear();
        division_.neighbours(l, neighbours_[l]);
        known_[l] = 1;
    }
    return neighbours_[l];
}

void LazyRouter::centre(Node l, Config& c) const {
    const auto lo = division_.lo(l), hi = division_.hi(l);
    c.resize(lo.size());
    for (std::size_t k = 0; k < c.size(); ++k)
        c[k] = 0.5 * (lo[k] + hi[k]);
}

void LazyRouter::facePoints(Node a, const PreciseDivision::Adjacency& e, Config& fa,
                            Config& fb) const {
    const auto al = division_.lo(a), ah = division_.hi(a);
    const auto bl = division_.lo(e.leaf), bh = division_.hi(e.leaf);
    fa.resize(al.size());
    for (std::size_t j = 0; j < fa.size(); ++j)
        fa[j] = 0.5 * (std::max(al[j], bl[j]) + std::min(ah[j], bh[j]));
    fb = fa;
    fa[e.dof] = e.mine;
    fb[e.dof] = e.theirs;
}

void LazyRouter::push(Node l) {
    Config c;
    centre(l, c);
    closed_[l] = 0;
    open_.push({g_[l] + kGreed * heuristic(c), g_[l], l});
}

LazyRoute LazyRouter::step(std::size_t& expanded) {
    grow();
    if (goals_.empty()) return LazyRoute::None;
    Config ca, cb, fa, fb;
    Node hit = kNone;
    while (!open_.empty()) {
        const Entry top = open_.top();
        open_.pop();
        const Node a = top.leaf;
        // Stale: a better entry came later, the leaf was forgotten or refined, or expanded.
        if (closed_[a] || top.g != g_[a] || weight(a) == 0) continue;
        closed_[a] = 1;
        if ((++expanded & 63) == 0 && budget_.expired()) return LazyRoute::None;
        if (goal_[a]) {
            hit = a;
            break;
        }
        centre(a, ca);
        const double wa = weight(a);
        for (const PreciseDivision::Adjacency& e : neighbours(a)) {
            const double wb = weight(e.leaf);
            if (wb == 0) continue;
            facePoints(a, e, fa, fb);
            centre(e.leaf, cb);
            const double d = g_[a] + wa * distance(ca, fa) + wb * distance(fb, cb);
            if (d < g_[e.leaf]) { // reopened when closed: the weighted search is not monotone
                g_[e.leaf] = d;
                parent_[e.leaf] = {a, e.dof, e.mine, e.theirs};
                children_[a].push_back(e.leaf);
                push(e.leaf);
            }
        }
    }
    if (hit == kNone) return LazyRoute::None;
    std::vector<Node> contact;
    for (Node l = hit; l != kNone; l = parent_[l].leaf)
        if (division_.kind(l) == CellTree::Kind::Contact) contact.push_back(l);
    if (contact.empty()) return LazyRoute::Safe;
    // The goal leaf found stays reachable only through the refined leaves: searched again.
    closed_[hit] = 0;
    refine(contact);
    return LazyRoute::Refined;
}

void LazyRouter::refine(const std::vector<Node>& route) {
    // Tree order, so that the division (and the plan) is the same for the same query.
    std::vector<Node> sorted = route;
    std::sort(sorted.begin(), sorted.end());
    std::vector<Node> forgotten, stack;
    auto forget = [&](Node n) {
        g_[n] = kInf;
        parent_[n] = {kNone, 0, 0, 0};
        closed_[n] = 0;
        forgotten.push_back(n);
        stack.push_back(n);
    };
    for (const Node l : sorted) {
        for (const PreciseDivision::Adjacency& e : neighbours(l))
            known_[e.leaf] = 0; // l's parts replace l among their neighbours
        forget(l);
    }
    // Below a refined leaf in the search tree, every cost went through it.
    while (!stack.empty()) {
        const Node a = stack.back();
        stack.pop_back();
        for (const Node c : children_[a])
            if (parent_[c].leaf == a) forget(c);
        children_[a].clear();
    }
    for (const Node l : sorted)
        division_.refine(l);
    grow();
    std::vector<Node> fresh;
    for (const Node l : sorted)
        division_.leavesUnder(l, fresh);
    // What was forgotten (and the new parts) is reached again from the leaves around it.
    forgotten.insert(forgotten.end(), fresh.begin(), fresh.end());
    std::sort(forgotten.begin(), forgotten.end());
    forgotten.erase(std::unique(forgotten.begin(), forgotten.end()), forgotten.end());
    for (const Node x : forgotten) {
        if (division_.kind(x) == CellTree::Kind::Split) continue;
        for (const PreciseDivision::Adjacency& e : neighbours(x)) {
            const Node y = e.leaf;
            if (g_[y] < kInf && closed_[y] && weight(y) != 0) push(y);
        }
    }
}

} // namespace orienteer::mapmakers::detail
