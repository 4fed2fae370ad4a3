#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/mapmakers/periodic.hpp"

#include "orienteer/kernel/division.hpp"
#include "orienteer/kernel/eval_batch.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/first_hit.hpp"
#include "orienteer/kernel/memory_meter.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/query_tape.hpp"
#include "orienteer/kernel/serialize.hpp"
#include "orienteer/kernel/short_circuit.hpp"
#include "orienteer/kernel/tape.hpp"
#include "orienteer/kernel/tape_writer.hpp"

#include "cell_index.hpp"
#include "prunable_form.hpp"
#include "tape_booleans.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>

namespace orienteer::mapmakers {

namespace {

std::string formatDouble(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

} // namespace

// Query state (thesis §3.2.10 pruning, used as a per-thread cache):
//
// The obstacle is evaluated through prunableForm (prunable_form.hpp: the same values bit for bit,
// in a form whose min/max nodes interval pruning can resolve). Each thread keeps a stack of
// nested C-space boxes around its recent queries, each with the tape pruned to it
// (PruneMode::Exact: values — so the contact tolerance too — are unchanged inside the box) from
// the level above (one step of the kernel's division, LevelStep below), and evaluates a query on
// the deepest level whose box contains it.
//
// Box sizes follow the queries' motion: per DOF the thread tracks the step size m (the last step,
// or half the previous m if larger). Level k's half-width is range / (16 · 4^k) for a DOF that
// moves and range / (16 · 4^6) for one that has not moved (a slider drag moves one DOF: the box is
// long in that DOF only, and thin boxes prune well). A level is pruned around a query only when
// every DOF's step m is at most a quarter of its half-width (the next queries are likely to land
// inside, so pruning — some 30 evaluations of the parent tape — pays), and the box reaches
// further ahead in DOFs that keep moving one way. Scattered (cold) queries never prune.
struct PreciseMap::Evaluators {
    std::vector<kernel::Dimension> dims;
    // The set, given or made from the tape once asked for (obstacleOnce). A built map is its
    // tape alone: the set's DAG is some 130 bytes a node against the tape's 33 a clause.
    bool haveObstacle = false;
    std::once_flag obstacleOnce;
    kernel::Set obstacle;
    kernel::Tape tape; ///< of detail::prunableForm(obstacle)
    kernel::QueryTape full;
    // Built at the first classification that needs them (prepareColdQueries), not with the map:
    // a map that is only traced, divided or driven (plan, drive) never pays for them.
    std::once_flag coldOnce;
    kernel::ShortCircuit cold; ///< classify without a cached level
    detail::CellIndex index;   ///< decided cells and short leaf tapes (cell_index.hpp)
    bool useCold = false;      ///< when it costs less than the whole tape on typical queries
    bool useColdBatch = false; ///< when it costs less than the batch evaluator's whole tape
    std::vector<double> range; ///< hi − lo per DOF (level k half-width: range / (16 · 4^k))
    std::uint64_t id = 0;
};

namespace {
std::atomic<std::uint64_t> nextMapId{1};

constexpr std::size_t kLevels = 6; // half-widths 1/64 … 1/65536 of each range

struct Level {
    std::vector<double> lo, hi;
    kernel::Interval range; ///< of the potential over the box
    kernel::Tape tape;
    kernel::QueryTape code;
};

struct ThreadCache {
    std::uint64_t mapId = 0;
    std::vector<Level> levels; ///< levels[1..depth] are valid, nested
    std::size_t depth = 0;
    std::vector<double> previous; ///< last query
    std::vector<double> step;     ///< per DOF: recent step size m (see above)
    std::vector<int> direction;   ///< per DOF: signed run of steps the same way
    std::vector<int> still;       ///< per DOF: queries without change (up to 2)
    std::vector<double> half;     ///< scratch: half-widths of a new level
    std::vector<double> slots;
    kernel::BatchEvaluator batch;
};
thread_local ThreadCache cache;

/// Pruning one new level (kernel/division.hpp): its box is examined over the level above's tape
/// and the tape pruned to it (PruneMode::Exact). The division stops there: whether to descend
/// again is the next query's decision (cachedLevel).
struct LevelStep {
    using Region = Level;
    using Result = void;
    const std::vector<kernel::Dimension>& dims;
    kernel::Box scratch;

    const kernel::Box& box(const Level& l) {
        for (std::size_t i = 0; i < dims.size(); ++i)
            scratch.set(dims[i], kernel::Interval(l.lo[i], l.hi[i]));
        return scratch;
    }
    kernel::Examine examine(const Level&) const { return kernel::Examine::Prune; }
    void divide(const kernel::Division<LevelStep>&, Level& l, const kernel::Examination& e) {
        l.range = e.range();
        l.tape = e.tape();
        l.code = kernel::QueryTape(l.tape, dims);
    }
};

double nominalHalfWidth(double range, std::size_t level) {
    return std::max(range / (16.0 * static_cast<double>(1u << (2 * level))), 1e-12);
}
} // namespace

PreciseMap::PreciseMap(std::vector<Dof> dofs, kernel::Set obstacle, double tolerance,
                       PreciseBuildInfo info)
    : dofs_(std::move(dofs)), tolerance_(tolerance), info_(std::move(info)),
      eval_(std::make_unique<Evaluators>()) {
    // Maps built now contain no 0.5·(X ± |X|) terms (exactBoolean emits min/max with 0); only
    // maps saved before need the rewrite, and only a tape with an abs clause can hold one.
    kernel::Tape tape = kernel::Tape::compile(obstacle);
    const auto clauses = tape.clauses();
    if (std::any_of(clauses.begin(), clauses.end(),
                    [](const kernel::Tape::Clause& c) { return c.op == kernel::Op::Abs; }))
        tape = kernel::Tape::compile(detail::prunableForm(obstacle));
    eval_->obstacle = std::move(obstacle);
    eval_->haveObstacle = true;
    prepare(std::move(tape));
}

PreciseMap::PreciseMap(std::vector<Dof> dofs, kernel::Tape obstacle, double tolerance,
                       PreciseBuildInfo info)
    : dofs_(std::move(dofs)), tolerance_(tolerance), info_(std::move(info)),
      eval_(std::make_unique<Evaluators>()) {
    prepare(std::move(obstacle));
}

void PreciseMap::prepare(kernel::Tape tape) {
    for (const Dof& d : dofs_) {
        eval_->dims.push_back(kernel::Dimension::named(d.fullName));
        eval_->range.push_back(d.hi - d.lo);
    }
    eval_->tape = std::move(tape);
    eval_->full = kernel::QueryTape(eval_->tape, eval_->dims);
    eval_->id = nextMapId++;
}

const kernel::Set& PreciseMap::obstacle() const {
    if (!eval_->haveObstacle)
        std::call_once(eval_->obstacleOnce, [this] { eval_->obstacle = eval_->tape.toSet(); });
    return eval_->obstacle;
}

void PreciseMap::prepareColdQueries() const {
    std::call_once(eval_->coldOnce, [this] {
        // `count` scattered configurations, uniform over the DOF ranges, one after another.
        auto scattered = [this](std::size_t count, unsigned seed) {
            std::mt19937 rng(seed);
            std::vector<double> samples(count * dofs_.size());
            for (std::size_t i = 0; i < samples.size(); ++i) {
                const Dof& d = dofs_[i % dofs_.size()];
                samples[i] = std::uniform_real_distribution<double>(d.lo, d.hi)(rng);
            }
            return samples;
        };
        // The short circuit's order is learned from a deterministic sample of scattered
        // configurations (kernel/short_circuit.hpp); its answers do not depend on it.
        eval_->cold = kernel::ShortCircuit(eval_->tape, eval_->dims, tolerance_, scattered(256, 2));
        // A count model of time (per clause run, per leaf's bookkeeping; the batch evaluator's
        // clauses are SIMD, some six times cheaper per configuration than one configuration's).
        // A query's own bookkeeping (setting up, the index lookup) is some 60 clauses' worth.
        constexpr double kClause = 1.0, kLeaf = 14.0, kBatchClause = 0.15, kQuery = 60.0;
        const std::size_t runs = 256;
        const std::vector<double> samples = scattered(runs, 1);
        std::vector<double> slots;
        const auto whole = static_cast<double>(eval_->full.size());
        const std::size_t n = dofs_.size();
        // Per sample, what the short circuit costs (2 × the whole tape when it leaves the root
        // undecided; the whole tape when it is unusable).
        std::vector<double> coldCost(runs, kClause * whole);
        if (eval_->cold.usable())
            for (std::size_t r = 0; r < runs; ++r) {
                std::size_t work = 0, leaves = 0;
                coldCost[r] =
                    eval_->cold.classify(samples.data() + r * n, slots, &work, &leaves) < 0
                        ? 2 * whole * kClause
                        : kClause * static_cast<double>(work) + kLeaf * static_cast<double>(leaves);
            }
        // The short circuit serves the queries that reach it when it costs less on average than
        // the whole tape there (for a batch: than the SIMD whole tape).
        auto choose = [&](const std::vector<bool>& reaches) {
            double cost = 0;
            std::size_t count = 0;
            for (std::size_t r = 0; r < runs; ++r)
                if (reaches[r]) cost += coldCost[r], ++count;
            cost = count ? cost / static_cast<double>(count) + kQuery : kQuery;
            eval_->useCold = eval_->cold.usable() && cost < kClause * whole;
            eval_->useColdBatch = eval_->cold.usable() && cost < kBatchClause * whole;
        };
        choose(std::vector<bool>(runs, true));
        // The cell index (cell_index.hpp) is kept where it answers the sample more cheaply than
        // those paths; they then serve only the queries it leaves open.
        eval_->index = detail::CellIndex(dofs_, eval_->dims, eval_->tape, tolerance_);
        if (eval_->index.cells() > 0) {
            double with = 0, without = 0;
            std::vector<bool> open(runs);
            for (std::size_t r = 0; r < runs; ++r) {
                const double plain = eval_->useCold ? coldCost[r] : kClause * whole;
                const long c = eval_->index.cost(samples.data() + r * n);
                open[r] = c < 0;
                with += c < 0 ? plain : kClause * static_cast<double>(c);
                without += plain;
            }
            if (with >= 0.9 * without)
                eval_->index.clear();
            else
                choose(open);
        }
    });
}

PreciseMap::~PreciseMap() = default;
PreciseMap::PreciseMap(PreciseMap&&) noexcept = default;
PreciseMap& PreciseMap::operator=(PreciseMap&&) noexcept = default;

std::span<const double> PreciseMap::inRange(std::span<const double> q,
                                            std::vector<double>& scratch) const {
    if (!checkRange(q, true)) return q;
    scratch.assign(q.begin(), q.end());
    // docs/scene-format.md "Periodic DOFs": one configuration, whichever turn it is given in.
    for (std::size_t i = 0; i < dofs_.size(); ++i)
        scratch[i] = wrapValue(dofs_[i], scratch[i]);
    return scratch;
}

bool PreciseMap::checkRange(std::span<const double> q, bool periodicWraps) const {
    if (q.size() != dofs_.size())
        throw std::out_of_range("configuration has " + std::to_string(q.size()) +
                                " values, the map has " + std::to_string(dofs_.size()) + " DOFs");
    bool wrap = false;
    for (std::size_t i = 0; i < q.size(); ++i)
        if (!(q[i] >= dofs_[i].lo && q[i] <= dofs_[i].hi)) {
            if (periodicWraps && wraps(dofs_[i]) && std::isfinite(q[i])) {
                wrap = true;
                continue;
            }
            throw std::out_of_range(dofs_[i].fullName + "=" + formatDouble(q[i]) +
                                    " is outside its range [" + formatDouble(dofs_[i].lo) + ", " +
                                    formatDouble(dofs_[i].hi) + "]");
        }
    return wrap;
}

Classification PreciseMap::fromPotential(double v) const {
    if (std::abs(v) <= tolerance_) return Classification::Contact;
    return v < 0 ? Classification::Prohibited : Classification::Safe;
}

namespace {
// The deepest cached level containing q, after descending one level when the queries' motion
// allows (see above); null when no pruned level holds q (use the full tape).
const Level* cachedLevel(ThreadCache& c, std::span<const double> q, const std::vector<Dof>& dofs,
                         const std::vector<kernel::Dimension>& dims,
                         const std::vector<double>& range, const kernel::Tape& full,
                         std::uint64_t mapId) {
    const std::size_t n = q.size();
    if (c.mapId != mapId || c.previous.size() != n) {
        c.mapId = mapId;
        c.depth = 0;
        c.levels.assign(kLevels + 1, Level{});
        c.previous.assign(q.begin(), q.end());
        c.step.assign(n, 0.0);
        c.direction.assign(n, 0);
        c.still.assign(n, 0);
        return nullptr;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const double delta = q[i] - c.previous[i];
        c.step[i] = std::max(std::abs(delta), 0.5 * c.step[i]);
        c.still[i] = delta == 0 ? std::min(c.still[i] + 1, 2) : 0;
        // Signed count of consecutive steps the same way (a step of 0 changes nothing).
        const int sign = delta > 0 ? 1 : delta < 0 ? -1 : 0;
        int& run = c.direction[i];
        if (sign != 0)
            run = run != 0 && (run > 0) == (sign > 0) ? std::clamp(run + sign, -8, 8) : sign;
    }
    c.previous.assign(q.begin(), q.end());
    auto inside = [&](const Level& l) {
        for (std::size_t i = 0; i < n; ++i)
            if (!(q[i] >= l.lo[i] && q[i] <= l.hi[i])) return false;
        return true;
    };
    while (c.depth > 0 && !inside(c.levels[c.depth]))
        --c.depth;
    if (c.depth < kLevels) {
        const std::size_t k = c.depth + 1;
        const Level* parent = c.depth > 0 ? &c.levels[c.depth] : nullptr;
        bool worth = true, smaller = parent == nullptr;
        std::vector<double>& half = c.half;
        half.resize(n);
        for (std::size_t i = 0; worth && i < n; ++i) {
            // A DOF unchanged over the last two queries counts as fixed.
            const bool fixed = c.still[i] >= 2;
            half[i] = nominalHalfWidth(range[i], fixed ? kLevels : k);
            worth = fixed || c.step[i] <= 0.25 * half[i];
            if (parent) smaller = smaller || 2 * half[i] < parent->hi[i] - parent->lo[i];
        }
        if (worth && smaller) {
            Level& l = c.levels[k];
            l.lo.resize(n);
            l.hi.resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                // A DOF that made its last two steps one way gets 3/4 of its box ahead of q.
                const int run = c.direction[i];
                const int dir = run >= 2 ? 1 : run <= -2 ? -1 : 0;
                const double centre = q[i] + 0.5 * half[i] * dir;
                l.lo[i] = std::max(parent ? parent->lo[i] : dofs[i].lo, centre - half[i]);
                l.hi[i] = std::min(parent ? parent->hi[i] : dofs[i].hi, centre + half[i]);
            }
            LevelStep step{dims, {}};
            kernel::Division<LevelStep>(step).descend(parent ? parent->tape : full, l);
            c.depth = k;
        }
    }
    return c.depth > 0 ? &c.levels[c.depth] : nullptr;
}
} // namespace

double PreciseMap::potential(std::span<const double> q) const {
    std::vector<double> scratch;
    q = inRange(q, scratch);
    ThreadCache& c = cache;
    const Level* l = cachedLevel(c, q, dofs_, eval_->dims, eval_->range, eval_->tape, eval_->id);
    return (l ? l->code : eval_->full).eval(q.data(), c.slots);
}

Classification PreciseMap::classify(std::span<const double> q) const {
    std::vector<double> scratch;
    q = inRange(q, scratch);
    ThreadCache& c = cache;
    const Level* l = cachedLevel(c, q, dofs_, eval_->dims, eval_->range, eval_->tape, eval_->id);
    // A box whose whole range is beyond the tolerance has one answer everywhere (the range
    // encloses every point value, rounding included).
    if (l && !l->range.isEmpty()) {
        if (l->range.lo() > tolerance_) return Classification::Safe;
        if (l->range.hi() < -tolerance_) return Classification::Prohibited;
    }
    if (!l) prepareColdQueries();
    if (!l) {
        // A cell of the index decided by its range, or its leaf's short tape (cell_index.hpp).
        const int k = eval_->index.classify(q.data(), c.slots);
        if (k >= 0)
            return k == 0   ? Classification::Prohibited
                   : k == 1 ? Classification::Contact
                            : Classification::Safe;
    }
    if (!l && eval_->useCold) {
        // Cold: evaluate the terms until the min/max skeleton decides (kernel/short_circuit.hpp).
        const int k = eval_->cold.classify(q.data(), c.slots);
        if (k >= 0)
            return k == 0   ? Classification::Prohibited
                   : k == 1 ? Classification::Contact
                            : Classification::Safe;
    }
    return fromPotential((l ? l->code : eval_->full).eval(q.data(), c.slots));
}

void PreciseMap::classifyBatch(std::span<const double> configs,
                               std::span<Classification> out) const {
    const std::size_t n = dofs_.size();
    if (configs.size() != out.size() * n)
        throw std::invalid_argument("classifyBatch: configs must hold out.size() configurations");
    bool wrap = false;
    for (std::size_t i = 0; i < out.size(); ++i)
        wrap = checkRange(configs.subspan(i * n, n), true) || wrap;
    std::vector<double> scratch;
    if (wrap) {
        scratch.assign(configs.begin(), configs.end());
        for (std::size_t i = 0; i < scratch.size(); ++i)
            scratch[i] = wrapValue(dofs_[i % n], scratch[i]);
        configs = scratch;
    }
    // Rows the cell index answers are answered; the others are evaluated.
    prepareColdQueries();
    std::vector<std::size_t> open;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const int k = eval_->index.classify(configs.data() + i * n, cache.slots);
        if (k < 0)
            open.push_back(i);
        else
            out[i] = k == 0   ? Classification::Prohibited
                     : k == 1 ? Classification::Contact
                              : Classification::Safe;
    }
    if (eval_->useColdBatch) {
        // Scattered rows: each classified by the short circuit (as a cold classify), which runs
        // a small part of the tape; a row it leaves undecided runs the whole tape.
        std::vector<double>& slots = cache.slots;
        for (std::size_t i : open) {
            const double* q = configs.data() + i * n;
            const int k = eval_->cold.classify(q, slots);
            out[i] = k == 0   ? Classification::Prohibited
                     : k == 1 ? Classification::Contact
                     : k == 2 ? Classification::Safe
                              : fromPotential(eval_->full.eval(q, slots));
        }
        return;
    }
    // Structure of arrays: one column per DOF, indexed by Dimension::index().
    std::uint32_t maxIndex = 0;
    for (auto d : eval_->dims)
        maxIndex = std::max(maxIndex, d.index());
    const std::size_t block = 4096;
    std::vector<std::vector<double>> columns(n, std::vector<double>(block));
    std::vector<const double*> coords(maxIndex + 1, nullptr);
    for (std::size_t k = 0; k < n; ++k)
        coords[eval_->dims[k].index()] = columns[k].data();
    std::vector<double> values(block);
    for (std::size_t start = 0; start < open.size(); start += block) {
        const std::size_t count = std::min(block, open.size() - start);
        for (std::size_t i = 0; i < count; ++i)
            for (std::size_t k = 0; k < n; ++k)
                columns[k][i] = configs[open[start + i] * n + k];
        cache.batch.eval(eval_->tape, coords, count, values.data());
        for (std::size_t i = 0; i < count; ++i)
            out[open[start + i]] = fromPotential(values[i]);
    }
}

namespace {
// The kernel first hit (thesis §9.6.1) of `set` on the segment, exact to `tolerance` in C-space
// distance along it; its solid points are prohibited, its surface ones contact.
/// Per thread, the tracers of the map traced last (thesis §9.6.1's exact trace): one over the
/// obstacle's tape, one over obstacle + 2·tolerance for traceProhibited, each compiled once for
/// the map, not once a segment (a planner or a drive traces thousands). Keyed by the map's id,
/// which no other map shares.
struct TraceCache {
    std::uint64_t mapId = 0;
    std::optional<kernel::SegmentTracer> obstacle, prohibited;
};
thread_local TraceCache traceCache;

TraceResult firstHitOn(kernel::SegmentTracer& tracer, const std::vector<kernel::Dimension>& dims,
                       std::span<const double> from, std::span<const double> to, double tolerance) {
    kernel::Point a, b;
    double length2 = 0;
    for (std::size_t i = 0; i < from.size(); ++i) {
        a.set(dims[i], from[i]);
        b.set(dims[i], to[i]);
        length2 += (to[i] - from[i]) * (to[i] - from[i]);
    }
    kernel::FirstHitOptions o;
    o.tolerance = length2 > 0 ? std::max(tolerance / std::sqrt(length2), 1e-15) : 1.0;
    o.surfaceTolerance = tolerance;
    const auto hit = tracer.firstHit(a, b, o);
    if (!hit) return {1.0, Classification::Safe};
    TraceResult r;
    r.t = std::min(1.0, hit->t);
    r.classification = hit->membership == kernel::Membership::Solid ? Classification::Prohibited
                                                                    : Classification::Contact;
    return r;
}
} // namespace

namespace {
// The tape of `tape`'s set + constant(c), without its DAG (tape_booleans.hpp).
kernel::Tape raised(const kernel::Tape& tape, double c) {
    kernel::TapeWriter w;
    const detail::Clause root = detail::plusConstant(w, w.append(tape), c);
    return w.finish(root);
}
} // namespace

kernel::SegmentTracer& PreciseMap::tracer(bool prohibited) const {
    if (traceCache.mapId != eval_->id) {
        traceCache.obstacle.reset();
        traceCache.prohibited.reset();
        traceCache.mapId = eval_->id;
    }
    std::optional<kernel::SegmentTracer>& t =
        prohibited ? traceCache.prohibited : traceCache.obstacle;
    // Potential v: contact |v| ≤ tol, prohibited v < −tol; (v + 2 tol) ≤ tol ⇔ v ≤ −tol.
    if (!t) t.emplace(prohibited ? raised(eval_->tape, 2 * tolerance_) : eval_->tape);
    return *t;
}

TraceResult PreciseMap::trace(std::span<const double> from, std::span<const double> to) const {
    checkRange(from, false);
    checkRange(to, false);
    return firstHitOn(tracer(false), eval_->dims, from, to, tolerance_);
}

TraceResult PreciseMap::traceProhibited(std::span<const double> from,
                                        std::span<const double> to) const {
    checkRange(from, false);
    checkRange(to, false);
    return firstHitOn(tracer(true), eval_->dims, from, to, tolerance_);
}

const kernel::Tape& PreciseMap::tape() const {
    return eval_->tape;
}

void PreciseMap::save(const std::string& path, const std::string& sceneHash) const {
    MapFileHeader h;
    h.sceneHash = sceneHash;
    h.method = method();
    h.dofs = dofs_;
    h.parameters = {{"tolerance", formatDouble(tolerance_)},
                    {"build-seconds", formatDouble(info_.buildSeconds)},
                    {"peak-memory-mb", kernel::memory::formatMegabytes(info_.peakBytes)},
                    {"piece-pairs", std::to_string(info_.piecePairs)},
                    {"piece-pairs-culled", std::to_string(info_.piecePairsCulled)},
                    {"type-a-terms", std::to_string(info_.counts.typeA)},
                    {"type-b-terms", std::to_string(info_.counts.typeB)},
                    {"type-c-axes", std::to_string(info_.counts.typeC)},
                    {"parallel-edge-pairs-dropped", std::to_string(info_.counts.parallelDropped)}};
    std::ostringstream payload;
    kernel::writeSet(payload, obstacle());
    writeMapFile(path, h, payload.str());
}

void PreciseMap::save(const std::string& path, const Scene& scene) const {
    if (scene.dofs.size() != dofs_.size())
        throw std::invalid_argument("save: the map has " + std::to_string(dofs_.size()) +
                                    " DOFs, the scene " + std::to_string(scene.dofs.size()));
    for (std::size_t k = 0; k < dofs_.size(); ++k)
        if (dofs_[k].fullName != scene.dofs[k].fullName)
            throw std::invalid_argument("save: map DOF " + dofs_[k].fullName +
                                        " is not the scene's " + scene.dofs[k].fullName);
    save(path, scene.contentHash);
}

PreciseMap PreciseMap::load(const std::string& path,
                            const std::optional<std::string>& expectedSceneHash) {
    return fromContents(readMapFile(path, expectedSceneHash), path);
}

PreciseMap PreciseMap::fromContents(const MapFileContents& c, const std::string& path) {
    if (c.header.method != "analytic")
        throw MapFileError(path + ": a map of method '" + c.header.method + "', not analytic");
    auto number = [&](const std::string& key, double fallback) {
        const auto v = c.header.parameter(key);
        if (!v) return fallback;
        try {
            return std::stod(*v);
        } catch (const std::exception&) {
            throw MapFileError(path + ": parameter " + key + " is not a number: '" + *v + "'");
        }
    };
    const double tolerance = number("tolerance", -1);
    if (!(tolerance >= 0)) throw MapFileError(path + ": analytic map without a valid tolerance");
    PreciseBuildInfo info;
    info.buildSeconds = number("build-seconds", 0);
    if (const auto mb = c.header.parameter("peak-memory-mb"); mb && *mb != "unavailable")
        info.peakBytes = static_cast<std::size_t>(number("peak-memory-mb", 0) * 1024 * 1024);
    info.piecePairs = static_cast<std::size_t>(number("piece-pairs", 0));
    info.piecePairsCulled = static_cast<std::size_t>(number("piece-pairs-culled", 0));
    std::istringstream in(c.payload);
    kernel::Set set;
    try {
        set = kernel::readSet(in);
    } catch (const kernel::FormatError& e) {
        throw MapFileError(path + ": corrupt map payload: " + e.what());
    }
    for (auto d : set.dimensions()) {
        const std::string name = d.name();
        bool known = false;
        for (const Dof& dof : c.header.dofs)
            known = known || dof.fullName == name;
        if (!known)
            throw MapFileError(path + ": corrupt map: the obstacle uses dimension '" + name +
                               "', which is not one of the map's DOFs");
    }
    return PreciseMap(c.header.dofs, set, tolerance, info);
}

MapStats PreciseMap::stats() const {
    MapStats s;
    s.entries["method"] = method();
    s.entries["dimension"] = std::to_string(dofs_.size());
    std::string names;
    for (const Dof& d : dofs_)
        names += (names.empty() ? "" : " ") + d.fullName + "[" + formatDouble(d.lo) + "," +
                 formatDouble(d.hi) + "]";
    s.entries["dofs"] = names;
    // A built map's tape has one clause per distinct node of its set: count there rather than
    // make the set only to count it.
    std::size_t nodes = eval_->tape.size(), flats = 0;
    for (const kernel::Tape::Clause& c : eval_->tape.clauses())
        flats += c.op == kernel::Op::Flat;
    if (eval_->haveObstacle) {
        nodes = eval_->obstacle.nodeCount();
        flats = eval_->obstacle.flatCount();
    }
    s.entries["nodes"] = std::to_string(nodes);
    s.entries["flats"] = std::to_string(flats);
    s.entries["tolerance"] = formatDouble(tolerance_);
    s.entries["tape clauses"] = std::to_string(eval_->tape.size());
    if (info_.buildSeconds > 0) {
        s.entries["build time"] = formatDouble(info_.buildSeconds) + " s";
        s.entries["peak memory"] = info_.peakBytes
                                       ? kernel::memory::formatMegabytes(info_.peakBytes) + " MB"
                                       : "unavailable";
    }
    if (info_.piecePairs > 0)
        s.entries["piece pairs"] = std::to_string(info_.piecePairs) + " (" +
                                   std::to_string(info_.piecePairsCulled) + " culled)";
    return s;
}

} // namespace orienteer::mapmakers
