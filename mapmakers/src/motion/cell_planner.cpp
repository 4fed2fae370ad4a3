#include "cell_planner.hpp"

#include "orienteer/kernel/cancelled.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <queue>
#include <sstream>

namespace orienteer::mapmakers::detail {

using Config = std::vector<double>;
constexpr double kTurn = 2 * std::numbers::pi;

std::vector<Config> representatives(const std::vector<Dof>& dofs, const Config& q) {
    std::vector<Config> reps{q};
    for (std::size_t k = 0; k < dofs.size(); ++k) {
        if (!wraps(dofs[k])) continue;
        const std::size_t count = reps.size();
        for (std::size_t r = 0; r < count; ++r)
            for (int m : {-2, -1, 1, 2}) {
                double v = q[k] + m * kTurn;
                const double slack = 1e-9 * kTurn;
                if (v < dofs[k].lo - slack || v > dofs[k].hi + slack) continue;
                Config c = reps[r];
                c[k] = std::clamp(v, dofs[k].lo, dofs[k].hi);
                reps.push_back(std::move(c));
            }
    }
    return reps;
}

bool PlanBudget::expired() const {
    if (cancel_ && cancel_->load()) throw kernel::Cancelled();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() >
           limit_;
}

namespace {

using Leaf = CellGraph::Leaf;
constexpr Leaf kNone = std::numeric_limits<Leaf>::max();
/// A short-way move (of a DOF that wraps) this close to half a turn is refused for a segment: which
/// way round it goes would hang on rounding.
constexpr double kHalfTurnMargin = 1e-6;

/// SplitMix64: a small generator whose sequence is fixed by its seed on every platform.
class Random {
  public:
    explicit Random(std::uint64_t seed) : s_(seed) {}
    double uniform() { // [0, 1)
        std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        z ^= z >> 31;
        return static_cast<double>(z >> 11) * 0x1.0p-53;
    }

  private:
    std::uint64_t s_;
};

bool nearHalfTurn(const std::vector<Dof>& dofs, const Config& a, const Config& b) {
    const Config e = shortWayEnd(dofs, a, b); // a and b in range: e − a is the short-way move
    for (std::size_t k = 0; k < dofs.size(); ++k)
        if (wraps(dofs[k]) && std::abs(e[k] - a[k]) > std::numbers::pi - kHalfTurnMargin)
            return true;
    return false;
}

} // namespace

struct CellPlanner::Impl {
    Impl(const CellTree& cells, const CSpaceMap& exact, const std::vector<Dof>& dofs,
         PlanBudget& budget, std::uint64_t seed)
        : map_(cells), exact_(exact), dofs_(dofs), graph_(cells, dofs), budget_(budget),
          random_(seed) {}

    PlanResult run(const Config& from, const Config& to) {
        result_.cellsInMap = graph_.leafCount();
        const std::vector<Config> starts = endpoint(from, PlanInputError::End::Start);
        const std::vector<Config> goals = endpoint(to, PlanInputError::End::Goal);
        if (budget_.expired()) return timeLimit();
        if (search(starts, goals)) {
            buildPath(from, to, starts, goals);
            shorten();
            verify();
            result_.status = PlanStatus::Found;
            for (std::size_t i = 0; i + 1 < path_.size(); ++i)
                result_.length += shortWayLength(dofs_, path_[i], path_[i + 1]);
            result_.path = std::move(path_);
            return result_;
        }
        if (timedOut_) return timeLimit();
        if (!map_.conservative()) {
            result_.why = "no route of safe cells joins start and goal, and a " + map_.method() +
                          " map is not conservative: its prohibited cells prove nothing";
            return result_;
        }
        return separate(from, to);
    }

    /// Checks an endpoint and returns its representatives whose every leaf is safe (q first).
    std::vector<Config> endpoint(const Config& q, PlanInputError::End end) {
        const char* name = end == PlanInputError::End::Start ? "start" : "goal";
        for (std::size_t k = 0; k < dofs_.size(); ++k)
            if (!(q[k] >= dofs_[k].lo && q[k] <= dofs_[k].hi))
                throw PlanInputError(end, std::string(name) + " is outside the map's range of " +
                                              map_.dofs()[k].name);
        const std::vector<Leaf> at = graph_.leavesAt(q);
        const Classification c = exact_.classify(q);
        auto depthOf = [this](Leaf l) {
            int d = 0;
            for (std::size_t k = 0; k < dofs_.size(); ++k)
                d = std::max(d, graph_.depth(l, k));
            return d;
        };
        if (c == Classification::Prohibited)
            throw PlanInputError(end, std::string(name) + " is prohibited by the map");
        for (const Leaf l : at) {
            if (graph_.kind(l) == CellTree::Kind::Safe) continue;
            const bool inside = c == Classification::Contact;
            throw PlanInputError(
                end, std::string(name) + (inside ? " lies in a " : " lies on the face of a ") +
                         (graph_.kind(l) == CellTree::Kind::Contact ? "contact" : "prohibited") +
                         " cell (depth " + std::to_string(depthOf(l)) +
                         "): the map cannot tell whether it is safe; a deeper map may");
        }
        std::vector<Config> safe;
        for (const Config& r : representatives(dofs_, q)) {
            const std::vector<Leaf> ls = graph_.leavesAt(r);
            if (!ls.empty() && std::all_of(ls.begin(), ls.end(), [this](Leaf l) {
                    return graph_.kind(l) == CellTree::Kind::Safe;
                }))
                safe.push_back(r);
        }
        return safe;
    }

    PlanResult timeLimit() {
        std::ostringstream o;
        o << "time limit of " << budget_.limit() << " s reached after searching "
          << result_.cellsSearched << " of " << graph_.leafCount() << " cells";
        result_.status = PlanStatus::Undecided;
        result_.why = o.str();
        return result_;
    }

    /// A* over safe leaves; true when a goal leaf is reached (route in parent_).
    bool search(const std::vector<Config>& starts, const std::vector<Config>& goals) {
        const std::size_t n = graph_.leafCount();
        g_.assign(n, std::numeric_limits<double>::infinity());
        parent_.assign(n, {kNone, 0, 0, 0});
        startRep_.assign(n, 0);
        std::vector<char> closed(n, 0);
        std::vector<std::pair<Leaf, std::size_t>> goalLeaves; // leaf → goal representative
        for (std::size_t r = 0; r < goals.size(); ++r)
            for (const Leaf l : graph_.leavesAt(goals[r]))
                goalLeaves.emplace_back(l, r);
        auto h = [&](const Config& c) {
            double best = std::numeric_limits<double>::infinity();
            for (const Config& gq : goals)
                best = std::min(best, shortWayLength(dofs_, c, gq));
            return best;
        };
        using Entry = std::pair<double, Leaf>; // f, leaf: ties broken by leaf, so deterministic
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        for (std::size_t r = 0; r < starts.size(); ++r)
            for (const Leaf l : graph_.leavesAt(starts[r])) {
                const Config c = graph_.centre(l);
                const double g = shortWayLength(dofs_, starts[r], c);
                if (g < g_[l]) {
                    g_[l] = g;
                    startRep_[l] = r;
                    open.push({g + h(c), l});
                }
            }
        std::vector<CellGraph::Adjacency> next;
        Config fa, fb;
        while (!open.empty()) {
            const Leaf a = open.top().second;
            open.pop();
            if (closed[a]) continue;
            closed[a] = 1;
            if ((++result_.cellsSearched & 63) == 0 && budget_.expired()) {
                timedOut_ = true;
                return false;
            }
            for (const auto& [l, r] : goalLeaves)
                if (l == a) {
                    goalLeaf_ = a;
                    goalRep_ = r;
                    return true;
                }
            const Config ca = graph_.centre(a);
            next.clear();
            graph_.neighbours(a, next);
            for (const CellGraph::Adjacency& e : next) {
                if (closed[e.leaf] || graph_.kind(e.leaf) != CellTree::Kind::Safe) continue;
                graph_.facePoint(a, e, fa, fb);
                const Config cb = graph_.centre(e.leaf);
                const double g =
                    g_[a] + shortWayLength(dofs_, ca, fa) + shortWayLength(dofs_, fb, cb);
                if (g < g_[e.leaf]) {
                    g_[e.leaf] = g;
                    parent_[e.leaf] = {a, e.dof, e.mine, e.theirs};
                    open.push({g + h(cb), e.leaf});
                }
            }
        }
        return false;
    }

    /// Appends the points of a segment that lies inside one closed cell, halving it until no
    /// wrapping DOF moves by nearly half a turn or more, so that its short way is the direct way.
    void appendDirect(const Config& b) {
        const Config a = path_.back();
        bool far = false;
        for (std::size_t k = 0; k < dofs_.size(); ++k)
            far = far || (wraps(dofs_[k]) && std::abs(b[k] - a[k]) > std::numbers::pi / 2);
        if (far) {
            Config m(a.size());
            for (std::size_t k = 0; k < a.size(); ++k)
                m[k] = 0.5 * (a[k] + b[k]);
            appendDirect(m);
            appendDirect(b);
            return;
        }
        path_.push_back(b);
    }

    void buildPath(const Config& from, const Config& to, const std::vector<Config>& starts,
                   const std::vector<Config>& goals) {
        std::vector<Leaf> chain;
        for (Leaf l = goalLeaf_; l != kNone; l = parent_[l].leaf)
            chain.push_back(l);
        std::reverse(chain.begin(), chain.end());
        path_.assign(1, from);
        // A representative a whole turn away is the same configuration: a zero-length step.
        if (starts[startRep_[chain.front()]] != from)
            path_.push_back(starts[startRep_[chain.front()]]);
        appendDirect(graph_.centre(chain.front()));
        Config fa, fb;
        for (std::size_t i = 1; i < chain.size(); ++i) {
            const CellGraph::Adjacency& p = parent_[chain[i]];
            const CellGraph::Adjacency e{chain[i], p.dof, p.mine, p.theirs};
            graph_.facePoint(chain[i - 1], e, fa, fb);
            appendDirect(fa);
            if (fb != fa) path_.push_back(fb); // across a seam: the same configuration
            appendDirect(graph_.centre(chain[i]));
        }
        appendDirect(goals[goalRep_]);
        if (goals[goalRep_] != to) path_.push_back(to);
        // Each segment lies in one safe leaf of a conservative division, so it traces safe; it
        // is not traced here: shorten() traces every segment it keeps and verify() the path.
    }

    bool safe(const Config& a, const Config& b) const {
        return !nearHalfTurn(dofs_, a, b) &&
               traceShortWay(exact_, dofs_, a, b).classification == Classification::Safe;
    }

    /// Greedy: from each kept waypoint, the farthest following one it reaches safely in one
    /// segment (extending one at a time).
    void greedy() {
        std::vector<Config> out{path_.front()};
        std::size_t i = 0;
        while (i + 1 < path_.size()) {
            std::size_t j = i + 1;
            while (j + 1 < path_.size() && safe(path_[i], path_[j + 1]))
                ++j;
            out.push_back(path_[j]);
            i = j;
            if (budget_.expired()) {
                out.insert(out.end(), path_.begin() + static_cast<std::ptrdiff_t>(j) + 1,
                           path_.end());
                break;
            }
        }
        path_ = std::move(out);
    }

    /// Random shortcuts between points of two different segments (seeded), then greedy again.
    void shorten() {
        greedy();
        const std::size_t attempts = 64;
        for (std::size_t t = 0; t < attempts && path_.size() > 2; ++t) {
            if (budget_.expired()) return;
            std::vector<double> cum{0};
            for (std::size_t i = 0; i + 1 < path_.size(); ++i)
                cum.push_back(cum.back() + shortWayLength(dofs_, path_[i], path_[i + 1]));
            if (!(cum.back() > 0)) return;
            double u = random_.uniform() * cum.back(), v = random_.uniform() * cum.back();
            if (u > v) std::swap(u, v);
            auto locate = [&](double s) {
                const auto it = std::upper_bound(cum.begin(), cum.end(), s);
                const std::size_t i = std::min<std::size_t>(
                    static_cast<std::size_t>(it - cum.begin()) - 1, path_.size() - 2);
                const double len = cum[i + 1] - cum[i];
                return std::pair{i, len > 0 ? (s - cum[i]) / len : 0.0};
            };
            const auto [i1, f1] = locate(u);
            const auto [i2, f2] = locate(v);
            if (i1 == i2) continue;
            const Config p1 = shortWayPoint(dofs_, path_[i1], path_[i1 + 1], f1);
            const Config p2 = shortWayPoint(dofs_, path_[i2], path_[i2 + 1], f2);
            if (shortWayLength(dofs_, p1, p2) >= v - u) continue;
            if (!safe(p1, p2) || !safe(path_[i1], p1) || !safe(p2, path_[i2 + 1])) continue;
            std::vector<Config> out(path_.begin(),
                                    path_.begin() + static_cast<std::ptrdiff_t>(i1) + 1);
            out.push_back(p1);
            out.push_back(p2);
            out.insert(out.end(), path_.begin() + static_cast<std::ptrdiff_t>(i2) + 1, path_.end());
            path_ = std::move(out);
        }
        if (!budget_.expired()) greedy();
    }

    void verify() const {
        for (std::size_t i = 0; i + 1 < path_.size(); ++i)
            if (!safe(path_[i], path_[i + 1]))
                throw std::logic_error("plan: a shortened segment does not trace safe");
    }

    /// No safe route: the start's component of non-prohibited leaves, searched breadth-first
    /// with contact leaves costing one (0-1 BFS), so a route to the goal crosses the fewest.
    PlanResult separate(const Config& from, const Config& to) {
        const std::size_t n = graph_.leafCount();
        constexpr std::uint32_t kFar = std::numeric_limits<std::uint32_t>::max();
        std::vector<std::uint32_t> cost(n, kFar);
        std::vector<Leaf> parent(n, kNone);
        std::deque<Leaf> queue;
        auto open = [&](const Config& q) {
            std::vector<Leaf> out;
            for (const Config& r : representatives(dofs_, q))
                for (const Leaf l : graph_.leavesAt(r))
                    if (graph_.kind(l) != CellTree::Kind::Prohibited) out.push_back(l);
            return out;
        };
        for (const Leaf l : open(from)) {
            const std::uint32_t c = graph_.kind(l) == CellTree::Kind::Contact ? 1 : 0;
            if (c < cost[l]) {
                cost[l] = c;
                c ? queue.push_back(l) : queue.push_front(l);
            }
        }
        const std::vector<Leaf> goalLeaves = open(to);
        std::vector<char> done(n, 0), wall(n, 0);
        std::vector<CellGraph::Adjacency> next;
        std::size_t reached = 0;
        double volume = 0;
        Leaf hit = kNone;
        while (!queue.empty()) {
            const Leaf a = queue.front();
            queue.pop_front();
            if (done[a]) continue;
            done[a] = 1;
            ++reached;
            volume += graph_.volumeFraction(a);
            if ((++result_.cellsSearched & 63) == 0 && budget_.expired()) return timeLimit();
            if (hit == kNone &&
                std::find(goalLeaves.begin(), goalLeaves.end(), a) != goalLeaves.end()) {
                hit = a;
                break;
            }
            next.clear();
            graph_.neighbours(a, next);
            for (const CellGraph::Adjacency& e : next) {
                const CellTree::Kind k = graph_.kind(e.leaf);
                if (k == CellTree::Kind::Prohibited) wall[e.leaf] = 1;
                if (done[e.leaf] || k == CellTree::Kind::Prohibited) continue;
                const std::uint32_t step = k == CellTree::Kind::Contact ? 1 : 0;
                if (cost[a] + step < cost[e.leaf]) {
                    cost[e.leaf] = cost[a] + step;
                    parent[e.leaf] = a;
                    step ? queue.push_back(e.leaf) : queue.push_front(e.leaf);
                }
            }
        }
        std::ostringstream o;
        if (hit == kNone) {
            result_.status = PlanStatus::NoPath;
            o.precision(3);
            o << "the start's component of safe and contact cells (" << reached << " of " << n
              << " cells, " << 100 * volume
              << " % of the C-space) is walled in by prohibited cells and does not hold the goal";
            result_.why = o.str();
            for (Leaf l = 0; l < n; ++l)
                if (wall[l]) {
                    const auto lo = graph_.lo(l), hi = graph_.hi(l);
                    result_.wall.push_back({{lo.begin(), lo.end()}, {hi.begin(), hi.end()}});
                }
            return result_;
        }
        result_.status = PlanStatus::Undecided;
        result_.contactCellsOnRoute = cost[hit];
        for (Leaf l = hit; l != kNone; l = parent[l])
            if (graph_.kind(l) == CellTree::Kind::Contact) {
                contactRoute_.push_back(l);
                for (std::size_t k = 0; k < dofs_.size(); ++k)
                    result_.contactDepth = std::max(result_.contactDepth, graph_.depth(l, k));
            }
        o << "start and goal are joined only through contact cells, undecided at this depth "
             "(the fewest a route crosses: "
          << result_.contactCellsOnRoute << ", at depth " << result_.contactDepth << ")";
        result_.why = o.str();
        return result_;
    }

    const CellTree& map_;
    const CSpaceMap& exact_;
    const std::vector<Dof>& dofs_;
    CellGraph graph_;
    PlanBudget& budget_;
    Random random_;
    PlanResult result_;
    bool timedOut_ = false;
    std::vector<double> g_;
    std::vector<CellGraph::Adjacency> parent_; ///< leaf = parent leaf; mine/theirs on its face
    std::vector<std::size_t> startRep_;
    Leaf goalLeaf_ = kNone;
    std::size_t goalRep_ = 0;
    std::vector<Config> path_;
    std::vector<Leaf> contactRoute_;
};

CellPlanner::CellPlanner(const CellTree& cells, const CSpaceMap& exact,
                         const std::vector<Dof>& dofs, PlanBudget& budget, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(cells, exact, dofs, budget, seed)) {}

CellPlanner::~CellPlanner() = default;

PlanResult CellPlanner::run(const std::vector<double>& from, const std::vector<double>& to) {
    return impl_->run(from, to);
}

const std::vector<CellGraph::Leaf>& CellPlanner::contactRoute() const {
    return impl_->contactRoute_;
}

const CellGraph& CellPlanner::graph() const {
    return impl_->graph_;
}

} // namespace orienteer::mapmakers::detail
