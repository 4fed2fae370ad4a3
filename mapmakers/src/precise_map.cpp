#include "orienteer/mapmakers/precise_map.hpp"

#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/first_hit.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/serialize.hpp"
#include "orienteer/kernel/tape.hpp"

#include <atomic>
#include <cmath>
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

// Per-thread query state: a tape pruned to the C-space box around the thread's last query
// (PruneMode::Exact, so values — and the contact tolerance — are unchanged inside the box).
struct PreciseMap::Evaluators {
    std::vector<kernel::Dimension> dims;
    kernel::Tape tape;
    std::vector<double> halfWidth; ///< of the cache box, per DOF
    std::uint64_t id = 0;
};

namespace {
std::atomic<std::uint64_t> nextMapId{1};

struct ThreadCache {
    std::uint64_t mapId = 0;
    std::vector<double> lo, hi;
    kernel::Tape pruned;
    kernel::PointEvaluator point;
    kernel::IntervalEvaluator interval;
    kernel::BatchEvaluator batch;
    bool prunedValid = false;
};
thread_local ThreadCache cache;
} // namespace

PreciseMap::PreciseMap(std::vector<Dof> dofs, kernel::Set obstacle, double tolerance,
                       PreciseBuildInfo info)
    : dofs_(std::move(dofs)), obstacle_(std::move(obstacle)), tolerance_(tolerance),
      info_(std::move(info)), eval_(std::make_unique<Evaluators>()) {
    for (const Dof& d : dofs_) {
        eval_->dims.push_back(kernel::Dimension::named(d.fullName));
        // Cache boxes of 1/32 of each range: small enough that pruning leaves only the contact
        // terms near the query, large enough that a drag of a slider stays inside for a while.
        eval_->halfWidth.push_back(std::max((d.hi - d.lo) / 64.0, 1e-12));
    }
    eval_->tape = kernel::Tape::compile(obstacle_);
    eval_->id = nextMapId++;
}

PreciseMap::~PreciseMap() = default;
PreciseMap::PreciseMap(PreciseMap&&) noexcept = default;
PreciseMap& PreciseMap::operator=(PreciseMap&&) noexcept = default;

void PreciseMap::checkRange(std::span<const double> q) const {
    if (q.size() != dofs_.size())
        throw std::out_of_range("configuration has " + std::to_string(q.size()) +
                                " values, the map has " + std::to_string(dofs_.size()) + " DOFs");
    for (std::size_t i = 0; i < q.size(); ++i)
        if (!(q[i] >= dofs_[i].lo && q[i] <= dofs_[i].hi))
            throw std::out_of_range(dofs_[i].fullName + "=" + formatDouble(q[i]) +
                                    " is outside its range [" + formatDouble(dofs_[i].lo) + ", " +
                                    formatDouble(dofs_[i].hi) + "]");
}

Classification PreciseMap::fromPotential(double v) const {
    if (std::abs(v) <= tolerance_) return Classification::Contact;
    return v < 0 ? Classification::Prohibited : Classification::Safe;
}

double PreciseMap::potential(std::span<const double> q) const {
    checkRange(q);
    kernel::Point p;
    for (std::size_t i = 0; i < q.size(); ++i)
        p.set(eval_->dims[i], q[i]);
    ThreadCache& c = cache;
    bool inside = c.mapId == eval_->id;
    for (std::size_t i = 0; inside && i < q.size(); ++i)
        inside = q[i] >= c.lo[i] && q[i] <= c.hi[i];
    if (!inside) {
        // A cold query costs one evaluation of the whole tape; the box around it is pruned only
        // when a second query lands in it, so scattered queries never pay for pruning.
        c.lo.resize(q.size());
        c.hi.resize(q.size());
        for (std::size_t i = 0; i < q.size(); ++i) {
            c.lo[i] = std::max(dofs_[i].lo, q[i] - eval_->halfWidth[i]);
            c.hi[i] = std::min(dofs_[i].hi, q[i] + eval_->halfWidth[i]);
        }
        c.mapId = eval_->id;
        c.prunedValid = false;
        return c.point.eval(eval_->tape, p);
    }
    if (!c.prunedValid) {
        kernel::Box box;
        for (std::size_t i = 0; i < q.size(); ++i)
            box.set(eval_->dims[i], kernel::Interval(c.lo[i], c.hi[i]));
        c.pruned = c.interval.evalAndPrune(eval_->tape, box, kernel::PruneMode::Exact).second;
        c.prunedValid = true;
    }
    return c.point.eval(c.pruned, p);
}

Classification PreciseMap::classify(std::span<const double> q) const {
    return fromPotential(potential(q));
}

void PreciseMap::classifyBatch(std::span<const double> configs,
                               std::span<Classification> out) const {
    const std::size_t n = dofs_.size();
    if (configs.size() != out.size() * n)
        throw std::invalid_argument("classifyBatch: configs must hold out.size() configurations");
    for (std::size_t i = 0; i < out.size(); ++i)
        checkRange(configs.subspan(i * n, n));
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
    for (std::size_t start = 0; start < out.size(); start += block) {
        const std::size_t count = std::min(block, out.size() - start);
        for (std::size_t i = 0; i < count; ++i)
            for (std::size_t k = 0; k < n; ++k)
                columns[k][i] = configs[(start + i) * n + k];
        cache.batch.eval(eval_->tape, coords, count, values.data());
        for (std::size_t i = 0; i < count; ++i)
            out[start + i] = fromPotential(values[i]);
    }
}

TraceResult PreciseMap::trace(std::span<const double> from, std::span<const double> to) const {
    checkRange(from);
    checkRange(to);
    kernel::Point a, b;
    double length2 = 0;
    for (std::size_t i = 0; i < from.size(); ++i) {
        a.set(eval_->dims[i], from[i]);
        b.set(eval_->dims[i], to[i]);
        length2 += (to[i] - from[i]) * (to[i] - from[i]);
    }
    kernel::FirstHitOptions o;
    // Exact to the map's tolerance in C-space distance along the segment.
    o.tolerance = length2 > 0 ? std::max(tolerance_ / std::sqrt(length2), 1e-15) : 1.0;
    o.surfaceTolerance = tolerance_;
    const auto hit = kernel::firstHit(obstacle_, a, b, o);
    if (!hit) return {1.0, Classification::Safe};
    TraceResult r;
    r.t = std::min(1.0, hit->t);
    r.classification = hit->membership == kernel::Membership::Solid ? Classification::Prohibited
                                                                    : Classification::Contact;
    return r;
}

void PreciseMap::save(const std::string& path, const std::string& sceneHash) const {
    MapFileHeader h;
    h.sceneHash = sceneHash;
    h.method = method();
    h.dofs = dofs_;
    h.parameters = {{"tolerance", formatDouble(tolerance_)},
                    {"build-seconds", formatDouble(info_.buildSeconds)},
                    {"piece-pairs", std::to_string(info_.piecePairs)},
                    {"piece-pairs-culled", std::to_string(info_.piecePairsCulled)},
                    {"type-a-terms", std::to_string(info_.counts.typeA)},
                    {"type-b-terms", std::to_string(info_.counts.typeB)},
                    {"type-c-axes", std::to_string(info_.counts.typeC)},
                    {"parallel-edge-pairs-dropped", std::to_string(info_.counts.parallelDropped)}};
    std::ostringstream payload;
    kernel::writeSet(payload, obstacle_);
    writeMapFile(path, h, payload.str());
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
    s.entries["nodes"] = std::to_string(obstacle_.nodeCount());
    s.entries["flats"] = std::to_string(obstacle_.flatCount());
    s.entries["tolerance"] = formatDouble(tolerance_);
    s.entries["tape clauses"] = std::to_string(eval_->tape.size());
    if (info_.buildSeconds > 0) s.entries["build time"] = formatDouble(info_.buildSeconds) + " s";
    if (info_.piecePairs > 0)
        s.entries["piece pairs"] = std::to_string(info_.piecePairs) + " (" +
                                   std::to_string(info_.piecePairsCulled) + " culled)";
    return s;
}

} // namespace orienteer::mapmakers
