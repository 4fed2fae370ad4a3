#include "orienteer/mapmakers/omnimodel/projection.hpp"

#include "orienteer/kernel/cancelled.hpp"
#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/memory_meter.hpp"
#include "orienteer/kernel/tape.hpp"

#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_invoke.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>

namespace orienteer::mapmakers {

namespace {

using kernel::Box;
using kernel::Dimension;
using kernel::Interval;
using kernel::IntervalEvaluator;
using kernel::Membership;
using kernel::PruneMode;
using kernel::Tape;
using Kind = CellTree::Kind;

constexpr std::array<std::string_view, 5> kNames = {"collDetPoint", "collDetBox", "collDetBSD",
                                                    "isotropicBSD", "L-collDetBSD"};

// ---------------------------------------------------------------------------------------------
// The map under construction: a persistent binary tree (isotropicBSD hands halves of its known
// map to its children, §5.9.1), flattened into a CellTree at the end.
struct CellNode;
using CellPtr = std::shared_ptr<const CellNode>;
struct CellNode {
    Kind kind = Kind::Safe;
    std::uint32_t dof = 0;
    double at = 0;
    CellPtr lo, hi;
};

const CellPtr& leaf(Kind k) {
    static const std::array<CellPtr, 3> leaves = {
        std::make_shared<const CellNode>(CellNode{Kind::Safe, 0, 0, {}, {}}),
        std::make_shared<const CellNode>(CellNode{Kind::Prohibited, 0, 0, {}, {}}),
        std::make_shared<const CellNode>(CellNode{Kind::Contact, 0, 0, {}, {}})};
    return leaves[static_cast<std::size_t>(k)];
}

Kind kindOf(Classification c) {
    switch (c) {
    case Classification::Safe:
        return Kind::Safe;
    case Classification::Prohibited:
        return Kind::Prohibited;
    case Classification::Contact:
        return Kind::Contact;
    }
    return Kind::Contact;
}

CellPtr join(std::uint32_t dof, double at, CellPtr lo, CellPtr hi, bool merge) {
    if (merge && lo->kind != Kind::Split && lo->kind == hi->kind) return lo;
    return std::make_shared<const CellNode>(
        CellNode{Kind::Split, dof, at, std::move(lo), std::move(hi)});
}

void flatten(const CellPtr& c, std::vector<CellTree::Node>& out) {
    const std::size_t i = out.size();
    out.push_back(CellTree::Node{c->kind, c->dof, 0, c->at});
    if (c->kind != Kind::Split) return;
    flatten(c->lo, out);
    out[i].upper = static_cast<std::uint32_t>(out.size());
    flatten(c->hi, out);
}

/// Tapes shorter than this are evaluated as they are (measured on the Appendix B spheres:
/// pruning a ~20-clause tape costs more than evaluating it unpruned below).
constexpr std::size_t kPruneMinClauses = 32;

// ---------------------------------------------------------------------------------------------
// The predivModel of L-collDetBSD (§5.10.1): the workspace divided once over the whole C-space.
struct PredivNode {
    enum class State { Free, Mixed, Possible } state = State::Possible;
    Tape tape;     ///< pruned to this workspace box × the whole C-space
    int dim = -1;  ///< workspace dimension split (index into ws), -1 for a leaf
    double at = 0; ///< split coordinate
    std::int32_t lo = -1, hi = -1;
};

// ---------------------------------------------------------------------------------------------
class Engine {
  public:
    Engine(const Omnimodel& om, const ProjectionOptions& opt, const Resolution& res)
        : opt_(opt), root_(Tape::compile(om.examined())) {
        for (Dimension d : om.workspaceDims())
            ws_.push_back(d);
        for (const OmniDof& d : om.dofs())
            c_.push_back(d.dim);
        wsRes_.assign(ws_.size(), res.workspaceSide);
        cRes_ = res.dofSides;
        box_ = om.box();
        const unsigned threads =
            opt.threads ? opt.threads
                        : static_cast<unsigned>(oneapi::tbb::info::default_concurrency());
        threads_ = std::max(1u, threads);
        // Enough C-subtrees to balance the load, few enough that spawning stays cheap.
        parallelDepth_ = threads_ > 1 ? 10 : 0;
        for (std::size_t k = 0; k < ws_.size(); ++k)
            totalWidth_.push_back(box_[ws_[k]].width());
        for (std::size_t k = 0; k < c_.size(); ++k)
            totalWidth_.push_back(box_[c_[k]].width());
    }

    unsigned threads() const { return threads_; }
    std::uint64_t boxesExamined() const {
        std::uint64_t n = 0;
        for (std::uint64_t c : counts_)
            n += c;
        return n;
    }

    CellPtr run() {
        CellPtr result;
        const auto build = [&] {
            if (opt_.method == ProjectionMethod::LCollDetBSD) buildPrediv();
            Box b = box_;
            if (opt_.method == ProjectionMethod::IsotropicBSD)
                result = iso(root_, b, leaf(Kind::Safe), 0);
            else
                result = divideC(root_, b, 0);
        };
        if (threads_ == 1) {
            build(); // no arena: starting one costs more than a small map (thesis depth 3)
        } else {
            oneapi::tbb::task_arena arena(static_cast<int>(threads_));
            arena.execute(build);
        }
        report(1.0, true);
        return result;
    }

  private:
    void checkCancel() const {
        if (opt_.cancel && opt_.cancel->load(std::memory_order_relaxed)) throw kernel::Cancelled();
    }

    Membership test(const Tape& t, const Box& b, Tape* pruned) {
        checkCancel();
        ++counts_.local();
        // Pruning builds a new tape: worth it only when the box is divided further and the
        // tape is long enough for the shorter tape to repay the building.
        if (!pruned || t.size() < kPruneMinClauses) {
            const Interval range = evals_.local().eval(t, b);
            if (pruned) *pruned = t;
            return range.hi() < 0   ? Membership::Solid
                   : range.lo() > 0 ? Membership::Air
                                    : Membership::Surface;
        }
        auto [range, p] = evals_.local().evalAndPrune(t, b, PruneMode::Membership);
        if (range.hi() < 0) return Membership::Solid;
        if (range.lo() > 0) return Membership::Air;
        if (pruned) *pruned = std::move(p);
        return Membership::Surface;
    }

    /// The dimension (index into dims) to halve next: largest width / resolution above 1.
    static int splitDim(const Box& b, const std::vector<Dimension>& dims,
                        const std::vector<double>& res, double* ratio = nullptr) {
        int best = -1;
        double bestRatio = 1.0 + 1e-9;
        for (std::size_t k = 0; k < dims.size(); ++k) {
            const double r = res[k] > 0 ? b[dims[k]].width() / res[k] : 0.0;
            if (r > bestRatio) {
                best = static_cast<int>(k);
                bestRatio = r;
            }
        }
        if (ratio) *ratio = best < 0 ? 0.0 : bestRatio;
        return best;
    }

    /// Share of the whole box's volume (over the listed dimensions) that b has.
    double share(const Box& b, bool withWorkspace) const {
        double f = 1;
        if (withWorkspace)
            for (std::size_t k = 0; k < ws_.size(); ++k)
                if (totalWidth_[k] > 0) f *= b[ws_[k]].width() / totalWidth_[k];
        for (std::size_t k = 0; k < c_.size(); ++k)
            if (totalWidth_[ws_.size() + k] > 0)
                f *= b[c_[k]].width() / totalWidth_[ws_.size() + k];
        return f;
    }

    void report(double add, bool final = false) {
        if (!opt_.progress) return;
        const double now = final ? 1.0 : done_.fetch_add(add) + add;
        if (!final && now - reported_.load(std::memory_order_relaxed) < 0.01) return;
        std::lock_guard lock(progressMutex_);
        if (final || now > reported_.load()) {
            reported_.store(now);
            opt_.progress(std::min(1.0, now));
        }
    }

    // --- workspace division of one C-box (§5.6.1 steps 1–5, §5.7.1) --------------------------
    /// Classifies the C-box of b by dividing b's workspace dimensions (b is restored on exit).
    /// `rootPruned` receives the tape pruned to b itself when it is undecided.
    Classification wsClassify(const Tape& t, Box& b, Tape* rootPruned) {
        Tape pt = t; // a copy shares the tape; a default Tape would build one
        const int k = splitDim(b, ws_, wsRes_);
        const Membership v = test(t, b, k >= 0 || rootPruned ? &pt : nullptr);
        if (v == Membership::Solid) return Classification::Prohibited;
        if (v == Membership::Air) return Classification::Safe;
        if (rootPruned) *rootPruned = pt;
        if (k < 0) return Classification::Contact;
        return wsChildren(pt, b, k,
                          [&](const Tape& ct, Box& cb) { return wsClassify(ct, cb, nullptr); });
    }

    template <class F> Classification wsChildren(const Tape& t, Box& b, int k, F&& child) {
        const Dimension d = ws_[static_cast<std::size_t>(k)];
        const Interval whole = b[d];
        const double mid = whole.mid();
        b.set(d, Interval(whole.lo(), mid));
        const Classification a = child(t, b);
        if (a == Classification::Prohibited) {
            b.set(d, whole);
            return a;
        }
        b.set(d, Interval(mid, whole.hi()));
        const Classification c = child(t, b);
        b.set(d, whole);
        if (c == Classification::Prohibited) return c;
        return a == Classification::Contact || c == Classification::Contact
                   ? Classification::Contact
                   : Classification::Safe;
    }

    /// L-collDetBSD's workspace division, led by the predivModel node p (same workspace box).
    Classification wsClassifyL(const Tape& t, Box& b, const PredivNode& p, Tape* rootPruned) {
        using State = PredivNode::State;
        if (p.state == State::Free) return Classification::Safe;
        const Tape* use = &t;
        Tape pt = t; // a copy shares the tape; a default Tape would build one
        if (p.state == State::Possible) {
            if (p.tape.size() < t.size()) use = &p.tape;
            const Membership v = test(*use, b, p.dim >= 0 || rootPruned ? &pt : nullptr);
            if (v == Membership::Solid) return Classification::Prohibited;
            if (v == Membership::Air) return Classification::Safe;
            if (rootPruned) *rootPruned = pt;
            if (p.dim < 0) return Classification::Contact;
            use = &pt;
        } else if (rootPruned) {
            // Mixed: the C-box is not pruned here (§5.10.1); children get the caller's tape.
            *rootPruned = t;
        }
        return wsChildren(*use, b, p.dim, [&](const Tape& ct, Box& cb) {
            const PredivNode& child = prediv_[static_cast<std::size_t>(
                cb[ws_[static_cast<std::size_t>(p.dim)]].lo() < p.at ? p.lo : p.hi)];
            return wsClassifyL(ct, cb, child, nullptr);
        });
    }

    void buildPrediv() {
        Box b = box_;
        prediv_.clear();
        predivNode(root_, b);
    }

    std::int32_t predivNode(const Tape& t, Box& b) {
        using State = PredivNode::State;
        const auto i = static_cast<std::int32_t>(prediv_.size());
        prediv_.emplace_back();
        Tape pt = t; // a copy shares the tape; a default Tape would build one
        const Membership v = test(t, b, &pt);
        if (v == Membership::Air) {
            prediv_[i].state = State::Free;
            return i;
        }
        prediv_[i].tape = v == Membership::Surface ? pt : t;
        const int k = v == Membership::Surface ? splitDim(b, ws_, wsRes_) : -1;
        if (k < 0) return i; // Possible leaf (solid here means the whole C-space is prohibited)
        const Dimension d = ws_[static_cast<std::size_t>(k)];
        const Interval whole = b[d];
        const double mid = whole.mid();
        b.set(d, Interval(whole.lo(), mid));
        const std::int32_t lo = predivNode(pt, b);
        b.set(d, Interval(mid, whole.hi()));
        const std::int32_t hi = predivNode(pt, b);
        b.set(d, whole);
        PredivNode& n = prediv_[static_cast<std::size_t>(i)];
        n.dim = k;
        n.at = mid;
        n.lo = lo;
        n.hi = hi;
        const auto mixed = [&](std::int32_t c) {
            return prediv_[static_cast<std::size_t>(c)].state != State::Possible;
        };
        n.state = mixed(lo) || mixed(hi) ? State::Mixed : State::Possible;
        return i;
    }

    // --- C-space division: grid (collDetPoint/Box) and adaptive (collDetBSD, L-collDetBSD) ----
    CellPtr divideC(const Tape& t, Box& b, int depth) {
        checkCancel();
        const int k = splitDim(b, c_, cRes_);
        const ProjectionMethod m = opt_.method;
        const bool grid = m == ProjectionMethod::CollDetPoint || m == ProjectionMethod::CollDetBox;
        Tape next = t;
        if (grid) {
            if (k < 0) return emit(gridCell(t, b), b);
            if (test(t, b, &next) == Membership::Surface) {
                // Pruned tape for the sub-grid; a decided verdict keeps the full tape so every
                // grid cell is still classified on its own (§5.7.1).
            } else {
                next = t;
            }
        } else {
            Classification c;
            if (m == ProjectionMethod::LCollDetBSD)
                c = wsClassifyL(t, b, prediv_.front(), k >= 0 ? &next : nullptr);
            else
                c = wsClassify(t, b, k >= 0 ? &next : nullptr);
            if (c != Classification::Contact || k < 0) return emit(kindOf(c), b);
        }
        const Dimension d = c_[static_cast<std::size_t>(k)];
        const Interval whole = b[d];
        const double mid = whole.mid();
        CellPtr lo, hi;
        if (depth < parallelDepth_) {
            Box lb = b, hb = b;
            lb.set(d, Interval(whole.lo(), mid));
            hb.set(d, Interval(mid, whole.hi()));
            oneapi::tbb::parallel_invoke([&] { lo = divideC(next, lb, depth + 1); },
                                         [&] { hi = divideC(next, hb, depth + 1); });
            // An exception elsewhere cancels the task group: a branch may never have run.
            if (!lo || !hi) throw kernel::Cancelled();
        } else {
            b.set(d, Interval(whole.lo(), mid));
            lo = divideC(next, b, depth + 1);
            b.set(d, Interval(mid, whole.hi()));
            hi = divideC(next, b, depth + 1);
            b.set(d, whole);
        }
        return join(static_cast<std::uint32_t>(k), mid, std::move(lo), std::move(hi), opt_.merge);
    }

    Kind gridCell(const Tape& t, Box& b) {
        if (opt_.method == ProjectionMethod::CollDetBox) return kindOf(wsClassify(t, b, nullptr));
        // collDetPoint (§5.6.1): the slice of the omnimodel at the cell's centre configuration.
        Box p = b;
        for (Dimension d : c_)
            p.set(d, Interval(b[d].mid()));
        return kindOf(wsClassify(t, p, nullptr));
    }

    CellPtr emit(Kind k, const Box& b) {
        report(share(b, false));
        return leaf(k);
    }

    // --- isotropicBSD with the known map (§5.9.1, steps 1a–1e) --------------------------------
    CellPtr iso(const Tape& t, Box& b, CellPtr known, int depth) {
        checkCancel();
        if (known->kind == Kind::Prohibited) { // step 1b
            report(share(b, true));
            return known;
        }
        double rw = 0, rc = 0;
        const int kw = splitDim(b, ws_, wsRes_, &rw);
        const int kc = splitDim(b, c_, cRes_, &rc);
        Tape pt = t; // a copy shares the tape; a default Tape would build one
        const Membership v = test(t, b, kw >= 0 || kc >= 0 ? &pt : nullptr); // step 1c
        if (v != Membership::Surface) {
            report(share(b, true));
            return v == Membership::Solid ? leaf(Kind::Prohibited) : known;
        }
        if (kw < 0 && kc < 0) { // step 1d: the known map here is safe or contact
            report(share(b, true));
            return leaf(Kind::Contact);
        }
        if (kc < 0 || (kw >= 0 && rw >= rc)) { // step 1e ii: same C-box, learned in turn
            const Dimension d = ws_[static_cast<std::size_t>(kw)];
            const Interval whole = b[d];
            const double mid = whole.mid();
            b.set(d, Interval(whole.lo(), mid));
            CellPtr r = iso(pt, b, std::move(known), depth);
            b.set(d, Interval(mid, whole.hi()));
            r = iso(pt, b, std::move(r), depth);
            b.set(d, whole);
            return r;
        }
        // step 1e iii: each C half with its half of the known map
        const Dimension d = c_[static_cast<std::size_t>(kc)];
        const Interval whole = b[d];
        const double mid = whole.mid();
        CellPtr kl = known, kh = known;
        if (known->kind == Kind::Split) {
            if (known->dof != static_cast<std::uint32_t>(kc) || known->at != mid)
                throw std::logic_error("isotropicBSD: known map split differs from the division");
            kl = known->lo;
            kh = known->hi;
        }
        CellPtr lo, hi;
        if (depth < parallelDepth_) {
            Box lb = b, hb = b;
            lb.set(d, Interval(whole.lo(), mid));
            hb.set(d, Interval(mid, whole.hi()));
            oneapi::tbb::parallel_invoke([&] { lo = iso(pt, lb, kl, depth + 1); },
                                         [&] { hi = iso(pt, hb, kh, depth + 1); });
            if (!lo || !hi) throw kernel::Cancelled();
        } else {
            b.set(d, Interval(whole.lo(), mid));
            lo = iso(pt, b, kl, depth + 1);
            b.set(d, Interval(mid, whole.hi()));
            hi = iso(pt, b, kh, depth + 1);
            b.set(d, whole);
        }
        return join(static_cast<std::uint32_t>(kc), mid, std::move(lo), std::move(hi), true);
    }

    const ProjectionOptions& opt_;
    Tape root_;
    Box box_;
    std::vector<Dimension> ws_, c_;
    std::vector<double> wsRes_, cRes_, totalWidth_;
    unsigned threads_ = 1;
    int parallelDepth_ = 0;
    std::vector<PredivNode> prediv_;
    oneapi::tbb::enumerable_thread_specific<IntervalEvaluator> evals_;
    oneapi::tbb::enumerable_thread_specific<std::uint64_t> counts_{0};
    std::atomic<double> done_{0}, reported_{0};
    std::mutex progressMutex_;
};

std::string fmt(double v) {
    std::ostringstream o;
    o.precision(6);
    o << v;
    return o.str();
}

} // namespace

std::string_view methodName(ProjectionMethod m) {
    return kNames[static_cast<std::size_t>(m)];
}

std::optional<ProjectionMethod> projectionMethodFromName(std::string_view name) {
    for (std::size_t i = 0; i < kNames.size(); ++i)
        if (kNames[i] == name) return static_cast<ProjectionMethod>(i);
    return std::nullopt;
}

std::vector<std::string> projectionMethodNames() {
    return std::vector<std::string>(kNames.begin(), kNames.end());
}

int defaultDepth(std::size_t dofCount) {
    if (dofCount <= 2) return 7;
    if (dofCount == 3) return 6;
    if (dofCount == 4) return 5;
    return 4;
}

Resolution resolveResolution(const Omnimodel& om, const ProjectionOptions& options) {
    const std::size_t n = om.dofs().size();
    if (!options.dofDepths.empty() && options.dofDepths.size() != n)
        throw std::invalid_argument("projection: " + std::to_string(options.dofDepths.size()) +
                                    " per-DOF depths given for " + std::to_string(n) + " DOFs");
    constexpr int kMaxDepth = 30;
    const int depth = options.depth < 0 ? defaultDepth(n) : options.depth;
    if (depth > kMaxDepth)
        throw std::invalid_argument("projection: --depth must be 0.." + std::to_string(kMaxDepth) +
                                    ", got " + std::to_string(depth));
    Resolution r;
    double finestTranslate = 0;
    for (std::size_t k = 0; k < n; ++k) {
        int dk =
            options.dofDepths.empty() || options.dofDepths[k] < 0 ? depth : options.dofDepths[k];
        if (dk > kMaxDepth)
            throw std::invalid_argument("projection: depth of DOF " + om.dofs()[k].name +
                                        " must be 0.." + std::to_string(kMaxDepth));
        r.dofDepths.push_back(dk);
        const OmniDof& d = om.dofs()[k];
        const double side = (d.hi - d.lo) / std::ldexp(1.0, dk);
        r.dofSides.push_back(side);
        if (d.type == DofType::Translate && side > 0)
            finestTranslate = finestTranslate > 0 ? std::min(finestTranslate, side) : side;
    }
    double extent = 0;
    for (Dimension d : om.workspaceDims())
        extent = std::max(extent, om.workspaceBox()[d].width());
    if (options.workspaceDepth >= 0) {
        if (options.workspaceDepth > kMaxDepth)
            throw std::invalid_argument("projection: --workspace-depth must be 0.." +
                                        std::to_string(kMaxDepth) + ", got " +
                                        std::to_string(options.workspaceDepth));
        r.workspaceDepth = options.workspaceDepth;
    } else {
        const int deepest =
            r.dofDepths.empty() ? depth : *std::max_element(r.dofDepths.begin(), r.dofDepths.end());
        r.workspaceDepth = deepest;
        if (finestTranslate > 0 && extent > 0) {
            // §5.12.3: side = finest translational C side; at most one level below the deepest
            // C depth, so a short translation (a prismatic joint, a nomad confined to a slot)
            // does not demand a workspace grid far finer than the map can show.
            const int t = static_cast<int>(std::ceil(std::log2(extent / finestTranslate) - 1e-9));
            r.workspaceDepth = std::clamp(t, 0, deepest + 1);
        }
    }
    r.workspaceSide = extent / std::ldexp(1.0, r.workspaceDepth);
    return r;
}

std::unique_ptr<CellTree> project(const Omnimodel& om, const ProjectionOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const kernel::memory::PeakScope memory; // this build's own peak, not the process's
    const Resolution res = resolveResolution(om, options);
    Engine engine(om, options, res);
    const CellPtr root = engine.run();
    std::vector<CellTree::Node> nodes;
    flatten(root, nodes);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    MapStats extra;
    std::ostringstream depths;
    for (std::size_t k = 0; k < res.dofDepths.size(); ++k)
        depths << (k ? "," : "") << res.dofDepths[k];
    extra.entries["depth"] = depths.str();
    extra.entries["workspace_depth"] = std::to_string(res.workspaceDepth);
    extra.entries["time_s"] = fmt(seconds);
    extra.entries["peak_memory_mb"] = kernel::memory::formatMegabytes(memory.peakBytes());
    extra.entries["threads"] = std::to_string(engine.threads());
    extra.entries["boxes_examined"] = std::to_string(engine.boxesExamined());
    extra.entries["merged"] =
        options.merge || options.method == ProjectionMethod::IsotropicBSD ? "yes" : "no";

    std::vector<CellTree::DofRange> dofs;
    for (const OmniDof& d : om.dofs())
        dofs.push_back({d.name, d.lo, d.hi});
    return std::make_unique<CellTree>(std::string(methodName(options.method)),
                                      options.method != ProjectionMethod::CollDetPoint,
                                      std::move(dofs), std::move(nodes), std::move(extra));
}

} // namespace orienteer::mapmakers
