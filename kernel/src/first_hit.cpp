#include "orienteer/kernel/first_hit.hpp"

#include "orienteer/kernel/division.hpp"

#include "first_hit_rules.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace orienteer::kernel {
namespace {

struct Segment {
    const Point& a;
    const Point& b;
    std::vector<Dimension> dims; ///< named by a or b

    Point at(double t) const {
        Point p;
        for (Dimension d : dims)
            p.set(d, a[d] + t * (b[d] - a[d]));
        return p;
    }
    /// The box spanned by p([t0, t1]). Rounding is monotone in t, so with the same formula as
    /// at() the box contains at(t) for every t in [t0, t1].
    Box box(double t0, double t1) const {
        Box box;
        for (Dimension d : dims) {
            const double x0 = a[d] + t0 * (b[d] - a[d]), x1 = a[d] + t1 * (b[d] - a[d]);
            box.set(d, Interval(std::min(x0, x1), std::max(x0, x1)));
        }
        return box;
    }
};

std::vector<Dimension> namedBy(const Point& a, const Point& b) {
    std::vector<Dimension> dims = a.dimensions();
    for (Dimension d : b.dimensions())
        dims.push_back(d);
    std::sort(dims.begin(), dims.end());
    dims.erase(std::unique(dims.begin(), dims.end()), dims.end());
    return dims;
}

using detail::kFirstHitConfirmWindow;
using detail::kFirstHitPruneAbove;

/// A piece [t0, t1] of the segment's parameter.
struct Piece {
    double t0, t1;
};

/// The first-hit search as a division policy (division.hpp): a piece's box is the segment's
/// box over it; a piece proven AIR is done, one proven SOLID/SURFACE is the hit, an undecided
/// one is halved, earlier half first, down to the tolerance. Result: true once the search is
/// over (a hit found, or the confirmation window passed).
struct HitSearch {
    using Region = Piece;
    using Result = bool;

    const Segment& segment;
    const FirstHitOptions& options;
    double surface;
    PointEvaluator& points;
    std::function<FirstHit(double, double)> hitAt;
    std::optional<double> candidate; ///< start of the first unconfirmed leaf
    std::optional<FirstHit> hit;
    Box scratch;

    double window() const { return kFirstHitConfirmWindow * options.tolerance; }
    const Box& box(const Piece& p) {
        scratch = segment.box(p.t0, p.t1);
        return scratch;
    }
    Examine examine(const Piece& p) const {
        return candidate && p.t0 > *candidate + window() ? Examine::Skip : Examine::Prune;
    }
    bool found(double t0, double t) {
        hit = hitAt(candidate.value_or(t0), t);
        return true;
    }
    bool divide(const Division<HitSearch>& d, Piece& p, const Examination& e) {
        if (!e.examined()) return true;                          // past the confirmation window
        if (e.range().lo() > surface) return false;              // proven AIR
        if (e.range().hi() <= surface) return found(p.t0, p.t0); // all SOLID / SURFACE
        if (p.t1 - p.t0 <= options.tolerance) {
            for (double t : {p.t0, 0.5 * (p.t0 + p.t1), p.t1})
                if (points.eval(e.tape(), segment.at(t)) <= surface) return found(p.t0, t);
            if (!candidate) candidate = p.t0;
            return false;
        }
        const double mid = 0.5 * (p.t0 + p.t1);
        Piece lower{p.t0, mid}, upper{mid, p.t1};
        return d.descend(e.tape(), lower) || d.descend(e.tape(), upper);
    }
};

} // namespace

SegmentTracer::SegmentTracer(const Set& set, const FirstHitOptions& options)
    : SegmentTracer(Tape::compile(set), options) {}

SegmentTracer::SegmentTracer(Tape tape, const FirstHitOptions& options)
    : tape_(std::move(tape)), options_(options) {
    detail::checkFirstHitOptions(options);
}

std::optional<FirstHit> SegmentTracer::firstHit(const Point& a, const Point& b) {
    return firstHit(a, b, options_);
}

std::optional<FirstHit> SegmentTracer::firstHit(const Point& a, const Point& b,
                                                const FirstHitOptions& options) {
    detail::checkFirstHitOptions(options);
    const double surface = options.surfaceTolerance;
    // The search asks only classes at ±surface (AIR: > surface; a hit: ≤ surface; SOLID:
    // < −surface), of ranges and of points on pruned tapes. Membership pruning keeps every sign,
    // which is all a zero surface tolerance asks; Band pruning keeps every class at ±surface
    // (prune.hpp), and unlike Exact it drops pieces whose values are all beyond it.
    const PruneMode mode = surface == 0.0 ? PruneMode::Membership : PruneMode::Band;
    const Segment segment{a, b, namedBy(a, b)};
    for (Dimension d : segment.dims)
        if (!std::isfinite(a[d]) || !std::isfinite(b[d]))
            throw std::invalid_argument("firstHit: non-finite coordinate in dimension '" +
                                        d.name() + "'");

    auto hitAt = [&](double tLower, double t) {
        FirstHit hit;
        hit.tLower = tLower;
        hit.t = t;
        hit.point = segment.at(t);
        const double v = points_.eval(tape_, hit.point);
        hit.confirmed = v <= surface;
        hit.membership = (v < 0 && std::abs(v) > surface) ? Membership::Solid : Membership::Surface;
        return hit;
    };

    // Depth-first, earliest half first: the first undecided leaf found is the first hit.
    // A leaf whose box (slightly wider than the segment) reaches the surface while no sample on
    // the segment does is only a candidate: the search goes on for a confirmed hit within
    // kFirstHitConfirmWindow leaves, which is then reported with the candidate's proven-AIR bound.
    HitSearch search{segment, options, surface, points_, {}, {}, {}, {}};
    search.hitAt = hitAt;
    DivisionSettings settings;
    settings.mode = mode;
    settings.tolerance = surface;
    settings.pruneMinClauses = kFirstHitPruneAbove + 1;
    Piece root{0.0, 1.0};
    Division<HitSearch>(search, settings).descend(tape_, root);
    if (search.hit) return search.hit;
    if (search.candidate) return hitAt(*search.candidate, *search.candidate);
    return std::nullopt;
}

std::optional<FirstHit> firstHit(const Set& set, const Point& a, const Point& b,
                                 const FirstHitOptions& options) {
    SegmentTracer tracer(set, options);
    return tracer.firstHit(a, b);
}

std::optional<FirstHit> firstHit(const Set& set, const Point& a, const Point& b, double tolerance) {
    FirstHitOptions options;
    options.tolerance = tolerance;
    return firstHit(set, a, b, options);
}

} // namespace orienteer::kernel
