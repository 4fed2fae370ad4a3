#include "projection_engine.hpp"

#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_invoke.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <stdexcept>

namespace orienteer::mapmakers::detail {

namespace {

using kernel::Box;
using kernel::Dimension;
using kernel::Division;
using kernel::Examination;
using kernel::Examine;
using kernel::Interval;
using kernel::Membership;
using kernel::Tape;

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

kernel::DivisionSettings settings(const ProjectionOptions& opt) {
    kernel::DivisionSettings s;
    s.mode = kernel::PruneMode::Membership; // a projection needs signs only
    s.pruneMinClauses = kPruneMinClauses;
    s.cancel = opt.cancel;
    return s;
}

bool grid(ProjectionMethod m) {
    return m == ProjectionMethod::CollDetPoint || m == ProjectionMethod::CollDetBox;
}

} // namespace

void flatten(const CellPtr& c, std::vector<CellTree::Node>& out) {
    const std::size_t i = out.size();
    out.push_back(CellTree::Node{c->kind, c->dof, 0, c->at});
    if (c->kind != Kind::Split) return;
    flatten(c->lo, out);
    out[i].upper = static_cast<std::uint32_t>(out.size());
    flatten(c->hi, out);
}

Engine::Engine(const Omnimodel& om, const ProjectionOptions& opt, const Resolution& res)
    : opt_(opt), root_(Tape::compile(om.examined())), workspaceDivision_(workspace_, settings(opt)),
      predivDivision_(predivPolicy_, settings(opt)), cspaceDivision_(cspace_, settings(opt)),
      isoDivision_(iso_, settings(opt)) {
    for (Dimension d : om.workspaceDims())
        ws_.push_back(d);
    for (const OmniDof& d : om.dofs())
        c_.push_back(d.dim);
    wsRes_.assign(ws_.size(), res.workspaceSide);
    cRes_ = res.dofSides;
    box_ = om.box();
    const unsigned threads =
        opt.threads ? opt.threads : static_cast<unsigned>(oneapi::tbb::info::default_concurrency());
    threads_ = std::max(1u, threads);
    // Enough C-subtrees to balance the load, few enough that spawning stays cheap.
    parallelDepth_ = threads_ > 1 ? 10 : 0;
    for (std::size_t k = 0; k < ws_.size(); ++k)
        totalWidth_.push_back(box_[ws_[k]].width());
    for (std::size_t k = 0; k < c_.size(); ++k)
        totalWidth_.push_back(box_[c_[k]].width());
}

std::uint64_t Engine::boxesExamined() const {
    std::uint64_t n = 0;
    for (std::uint64_t c : counts_)
        n += c;
    return n;
}

template <class F> void Engine::inArena(F&& f) {
    if (threads_ == 1) {
        f(); // no arena: starting one costs more than a small map (thesis depth 3)
    } else {
        oneapi::tbb::task_arena arena(static_cast<int>(threads_));
        arena.execute(f);
    }
}

CellPtr Engine::run() {
    return runTop(-1);
}

CellPtr Engine::runTop(int split) {
    split_ = split;
    visits_.clear();
    // A slot's own levels still run on every thread: parallel halves go this far below it.
    if (split > 0 && threads_ > 1) parallelDepth_ = std::max(parallelDepth_, split + 6);
    CellPtr result;
    inArena([&] {
        Box b = box_;
        if (opt_.method == ProjectionMethod::LCollDetBSD) {
            prediv_.clear();
            PredivPolicy::Region root{&b};
            predivDivision_.descend(root_, root);
        }
        if (opt_.method == ProjectionMethod::IsotropicBSD) {
            IsoPolicy::Region root{&b, leaf(Kind::Safe), 0};
            result = isoDivision_.descend(root_, root);
        } else {
            CSpacePolicy::Region root{&b, 0};
            result = cspaceDivision_.descend(root_, root);
        }
    });
    if (split < 0) report(1.0, true);
    return result;
}

CellPtr Engine::runSlot(std::uint64_t slot, const std::vector<Visit>& visits) {
    CellPtr known = leaf(Kind::Safe);
    inArena([&] {
        for (const Visit& v : visits) {
            Box b = v.box;
            if (opt_.method == ProjectionMethod::IsotropicBSD) {
                IsoPolicy::Region r{.box = &b, .known = known, .depth = split_, .path = slot};
                known = isoDivision_.descend(v.tape, r);
            } else {
                CSpacePolicy::Region r{.box = &b, .depth = split_, .path = slot};
                known = cspaceDivision_.descend(v.tape, r);
            }
        }
    });
    return known;
}

CellPtr Engine::park(std::uint64_t slot, const Box& box, const Tape& tape) {
    std::lock_guard lock(visitsMutex_);
    visits_[slot].push_back(Visit{box, tape});
    return std::make_shared<const CellNode>(
        CellNode{Kind::Split, 0, 0, {}, {}, static_cast<std::int64_t>(slot)});
}

int Engine::splitDim(const Box& b, const std::vector<Dimension>& dims,
                     const std::vector<double>& res, double* ratio) {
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

double Engine::share(const Box& b, bool withWorkspace) const {
    double f = 1;
    if (withWorkspace)
        for (std::size_t k = 0; k < ws_.size(); ++k)
            if (totalWidth_[k] > 0) f *= b[ws_[k]].width() / totalWidth_[k];
    for (std::size_t k = 0; k < c_.size(); ++k)
        if (totalWidth_[ws_.size() + k] > 0) f *= b[c_[k]].width() / totalWidth_[ws_.size() + k];
    return f;
}

void Engine::report(double add, bool final) {
    if (!opt_.progress) return;
    const double now = final ? 1.0 : done_.fetch_add(add) + add;
    if (!final && now - reported_.load(std::memory_order_relaxed) < 0.01) return;
    std::lock_guard lock(progressMutex_);
    if (final || now > reported_.load()) {
        reported_.store(now);
        opt_.progress(std::min(1.0, now));
    }
}

CellPtr Engine::emit(Kind k, const Box& b) {
    report(share(b, false));
    return leaf(k);
}

template <class Child> auto Engine::halves(Box& b, Dimension d, Child&& child) {
    const Interval whole = b[d];
    const double mid = whole.mid();
    b.set(d, Interval(whole.lo(), mid));
    auto lower = child(true);
    b.set(d, Interval(mid, whole.hi()));
    auto upper = child(false);
    b.set(d, whole);
    return std::make_pair(std::move(lower), std::move(upper));
}

template <class Policy, class Make>
std::pair<CellPtr, CellPtr> Engine::cspaceHalves(const Division<Policy>& d, const Tape& t, Box& b,
                                                 Dimension dim, int depth, std::uint64_t path,
                                                 Make&& make) {
    if (depth + 1 == split_) {
        // isotropicBSD's known map for the halves is the slot's own, carried by runSlot: it is
        // still the root's (safe) or an earlier visit's placeholder here (§5.9.1 step 1e iii).
        const auto [lo, hi] =
            halves(b, dim, [&](bool lower) { return park(path * 2 + (lower ? 0 : 1), b, t); });
        return {lo, hi};
    }
    if (depth >= parallelDepth_)
        return halves(b, dim, [&](bool lower) {
            auto c = make(&b, lower);
            return d.descend(t, c);
        });
    const Interval whole = b[dim];
    Box lb = b, hb = b;
    lb.set(dim, Interval(whole.lo(), whole.mid()));
    hb.set(dim, Interval(whole.mid(), whole.hi()));
    auto lr = make(&lb, true);
    auto hr = make(&hb, false);
    CellPtr lo, hi;
    oneapi::tbb::parallel_invoke([&] { lo = d.descend(t, lr); }, [&] { hi = d.descend(t, hr); });
    // An exception elsewhere cancels the task group: a branch may never have run.
    if (!lo || !hi) throw kernel::Cancelled();
    return {std::move(lo), std::move(hi)};
}

const Tape& Engine::ledTape(const PredivNode* node, const Tape& t) {
    return node && node->state == PredivNode::State::Possible && node->tape.size() < t.size()
               ? node->tape
               : t;
}

Classification Engine::classifyWorkspace(const Tape& t, Box& b, bool led, Tape* rootPruned) {
    const PredivNode* lead = led ? &prediv_.front() : nullptr;
    WorkspacePolicy::Region r{&b, lead ? lead->dim : splitDim(b, ws_, wsRes_), lead, rootPruned};
    return workspaceDivision_.descend(ledTape(lead, t), r);
}

Kind Engine::gridCell(const Tape& t, Box& b) {
    if (opt_.method == ProjectionMethod::CollDetBox)
        return kindOf(classifyWorkspace(t, b, false, nullptr));
    // collDetPoint (§5.6.1): the slice of the omnimodel at the cell's centre configuration.
    Box p = b;
    for (Dimension d : c_)
        p.set(d, Interval(b[d].mid()));
    return kindOf(classifyWorkspace(t, p, false, nullptr));
}

// --- workspace division of one C-box (§5.6.1 steps 1–5, §5.7.1, led: §5.10.1) -------------------

Examine Engine::WorkspacePolicy::examine(Region& r) const {
    // A predivModel node proven free needs no test (§5.10.1). A mixed one is tested too, unlike
    // the thesis's "don't bother pruning [...] immediately divide": the test costs one
    // evaluation and, for the small C-boxes near the map's surface, often proves the whole
    // workspace box free for this C-box, where descending tests both halves and more (B.1 at
    // depth 9: 14.0 M boxes examined → 8.7 M, the same map). Handing each C-box's own division
    // down to its children as their lead (the thesis's "record of what parts of the workspace
    // were found to be free for the parent") was measured too: 4 % fewer boxes for four times
    // the memory, so the predivModel alone leads.
    if (r.lead && r.lead->state == PredivNode::State::Free) return Examine::Skip;
    return r.k >= 0 || r.rootPruned ? Examine::Prune : Examine::Range;
}

Classification Engine::WorkspacePolicy::divide(const Division<WorkspacePolicy>& d, Region& r,
                                               const Examination& e) {
    if (r.lead && r.lead->state == PredivNode::State::Free) return Classification::Safe;
    if (e.examined()) {
        en.counted();
        const Membership v = e.membership();
        if (v == Membership::Solid) return Classification::Prohibited;
        if (v == Membership::Air) return Classification::Safe;
    }
    if (r.rootPruned) *r.rootPruned = e.tape();
    if (r.k < 0) return Classification::Contact;
    const Dimension dim = en.ws_[static_cast<std::size_t>(r.k)];
    const Interval whole = (*r.box)[dim];
    const double mid = whole.mid();
    const auto child = [&](bool lower) {
        const PredivNode* lead = nullptr;
        if (r.lead) lead = &en.prediv_[static_cast<std::size_t>(lower ? r.lead->lo : r.lead->hi)];
        Region c{r.box, lead ? lead->dim : splitDim(*r.box, en.ws_, en.wsRes_), lead, nullptr};
        return d.descend(ledTape(lead, e.tape()), c);
    };
    // Prohibited as soon as one half is (the upper half is then never examined).
    r.box->set(dim, Interval(whole.lo(), mid));
    const Classification a = child(true);
    if (a == Classification::Prohibited) {
        r.box->set(dim, whole);
        return a;
    }
    r.box->set(dim, Interval(mid, whole.hi()));
    const Classification c = child(false);
    r.box->set(dim, whole);
    if (c == Classification::Prohibited) return c;
    return a == Classification::Contact || c == Classification::Contact ? Classification::Contact
                                                                        : Classification::Safe;
}

// --- the predivModel (§5.10.1) ---------------------------------------------------------------

std::int32_t Engine::PredivPolicy::divide(const Division<PredivPolicy>& d, Region& r,
                                          const Examination& e) {
    using State = PredivNode::State;
    en.counted();
    const auto i = static_cast<std::int32_t>(en.prediv_.size());
    en.prediv_.emplace_back();
    const Membership v = e.membership();
    if (v == Membership::Air) {
        en.prediv_[static_cast<std::size_t>(i)].state = State::Free;
        return i;
    }
    en.prediv_[static_cast<std::size_t>(i)].tape = v == Membership::Surface ? e.tape() : e.parent();
    const int k = v == Membership::Surface ? splitDim(*r.box, en.ws_, en.wsRes_) : -1;
    if (k < 0) return i; // Possible leaf (solid here means the whole C-space is prohibited)
    const Dimension dim = en.ws_[static_cast<std::size_t>(k)];
    const double mid = (*r.box)[dim].mid();
    const auto [lo, hi] = halves(*r.box, dim, [&](bool) {
        Region c{r.box};
        return d.descend(e.tape(), c);
    });
    PredivNode& n = en.prediv_[static_cast<std::size_t>(i)];
    n.dim = k;
    n.at = mid;
    n.lo = lo;
    n.hi = hi;
    const auto mixed = [&](std::int32_t c) {
        return en.prediv_[static_cast<std::size_t>(c)].state != State::Possible;
    };
    n.state = mixed(lo) || mixed(hi) ? State::Mixed : State::Possible;
    return i;
}

// --- C-space division: grid (collDetPoint/Box) and adaptive (collDetBSD, L-collDetBSD) --------

Examine Engine::CSpacePolicy::examine(Region& r) const {
    r.k = splitDim(*r.box, en.c_, en.cRes_);
    // A grid cell above the resolution is tested only to prune the tape for its sub-grid; the
    // adaptive methods test each C-box by its workspace division (divide()).
    return grid(en.opt_.method) && r.k >= 0 ? Examine::Prune : Examine::Skip;
}

CellPtr Engine::CSpacePolicy::divide(const Division<CSpacePolicy>& d, Region& r,
                                     const Examination& e) {
    Box& b = *r.box;
    Tape next = e.parent(); // a copy shares the tape
    if (grid(en.opt_.method)) {
        if (r.k < 0) return en.emit(en.gridCell(e.parent(), b), b);
        en.counted();
        // Pruned tape for the sub-grid; a decided verdict keeps the full tape so every grid cell
        // is still classified on its own (§5.7.1).
        if (e.membership() == Membership::Surface) next = e.tape();
    } else {
        const bool led = en.opt_.method == ProjectionMethod::LCollDetBSD;
        const Classification c =
            en.classifyWorkspace(e.parent(), b, led, r.k >= 0 ? &next : nullptr);
        if (c != Classification::Contact || r.k < 0) return en.emit(kindOf(c), b);
    }
    const Dimension dim = en.c_[static_cast<std::size_t>(r.k)];
    const Interval whole = b[dim];
    const double mid = whole.mid();
    auto [lo, hi] = en.cspaceHalves(d, next, b, dim, r.depth, r.path, [&](Box* box, bool lower) {
        return Region{.box = box, .depth = r.depth + 1, .path = r.path * 2 + (lower ? 0 : 1)};
    });
    return join(static_cast<std::uint32_t>(r.k), mid, std::move(lo), std::move(hi), en.opt_.merge);
}

// --- isotropicBSD with the known map (§5.9.1, steps 1a–1e) --------------------------------

Examine Engine::IsoPolicy::examine(Region& r) const {
    if (r.known->kind == Kind::Prohibited) return Examine::Skip; // step 1b
    r.kw = splitDim(*r.box, en.ws_, en.wsRes_, &r.rw);
    r.kc = splitDim(*r.box, en.c_, en.cRes_, &r.rc);
    return r.kw >= 0 || r.kc >= 0 ? Examine::Prune : Examine::Range; // step 1c
}

CellPtr Engine::IsoPolicy::divide(const Division<IsoPolicy>& d, Region& r, const Examination& e) {
    Box& b = *r.box;
    if (!e.examined()) { // step 1b: already prohibited
        en.report(en.share(b, true));
        return r.known;
    }
    en.counted();
    const Membership v = e.membership();
    if (v != Membership::Surface) {
        en.report(en.share(b, true));
        return v == Membership::Solid ? leaf(Kind::Prohibited) : r.known;
    }
    if (r.kw < 0 && r.kc < 0) { // step 1d: the known map here is safe or contact
        en.report(en.share(b, true));
        return leaf(Kind::Contact);
    }
    if (r.kc < 0 || (r.kw >= 0 && r.rw >= r.rc)) { // step 1e ii: same C-box, learned in turn
        const Dimension dim = en.ws_[static_cast<std::size_t>(r.kw)];
        CellPtr known = r.known;
        halves(b, dim, [&](bool) {
            Region c{.box = &b, .known = known, .depth = r.depth, .path = r.path};
            known = d.descend(e.tape(), c);
            return 0;
        });
        return known;
    }
    // step 1e iii: each C half with its half of the known map
    const Dimension dim = en.c_[static_cast<std::size_t>(r.kc)];
    const Interval whole = b[dim];
    const double mid = whole.mid();
    CellPtr kl = r.known, kh = r.known;
    if (r.known->kind == Kind::Split) {
        if (r.known->dof != static_cast<std::uint32_t>(r.kc) || r.known->at != mid)
            throw std::logic_error("isotropicBSD: known map split differs from the division");
        kl = r.known->lo;
        kh = r.known->hi;
    }
    auto [lo, hi] =
        en.cspaceHalves(d, e.tape(), b, dim, r.depth, r.path, [&](Box* box, bool lower) {
            return Region{.box = box,
                          .known = lower ? kl : kh,
                          .depth = r.depth + 1,
                          .path = r.path * 2 + (lower ? 0 : 1)};
        });
    return join(static_cast<std::uint32_t>(r.kc), mid, std::move(lo), std::move(hi), true);
}

} // namespace orienteer::mapmakers::detail
