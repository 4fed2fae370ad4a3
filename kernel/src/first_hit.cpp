#include "orienteer/kernel/first_hit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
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

/// Below this many clauses a tape is evaluated without building a pruned copy.
constexpr std::size_t kPruneAbove = 24;
/// How many tolerance-wide leaves past an unconfirmed candidate are searched for a confirmed
/// hit (a segment meeting a surface at a shallow angle has undecided leaves before it).
constexpr double kConfirmWindow = 256;

} // namespace

SegmentTracer::SegmentTracer(const Set& set, const FirstHitOptions& options)
    : tape_(Tape::compile(set)), options_(options) {
    if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
        throw std::invalid_argument("firstHit: tolerance must be positive and finite");
    if (!std::isfinite(options.surfaceTolerance) || options.surfaceTolerance < 0.0)
        throw std::invalid_argument("firstHit: surface tolerance must be finite and >= 0");
}

std::optional<FirstHit> SegmentTracer::firstHit(const Point& a, const Point& b) {
    const double surface = options_.surfaceTolerance;
    // Membership pruning keeps the sign at every point of the box, which is all a zero surface
    // tolerance asks; a positive one compares values, so it needs exact pruning.
    const PruneMode mode = surface == 0.0 ? PruneMode::Membership : PruneMode::Exact;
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
    // kConfirmWindow leaves, which is then reported with the candidate's proven-AIR bound.
    struct Piece {
        double t0, t1;
        Tape tape; // valid inside the parent's box, which contains this piece's box
    };
    std::optional<double> candidate;
    const double window = kConfirmWindow * options_.tolerance;
    auto confirmed = [&](double t0, double t) { return hitAt(candidate.value_or(t0), t); };
    std::vector<Piece> stack{{0.0, 1.0, tape_}};
    while (!stack.empty()) {
        Piece piece = std::move(stack.back());
        stack.pop_back();
        if (candidate && piece.t0 > *candidate + window) break;
        const Box box = segment.box(piece.t0, piece.t1);
        Interval range;
        Tape tape = piece.tape;
        if (tape.size() > kPruneAbove)
            std::tie(range, tape) = intervals_.evalAndPrune(piece.tape, box, mode);
        else
            range = intervals_.eval(tape, box);
        if (range.lo() > surface) continue;                              // proven AIR
        if (range.hi() <= surface) return confirmed(piece.t0, piece.t0); // all SOLID / SURFACE
        if (piece.t1 - piece.t0 <= options_.tolerance) {
            for (double t : {piece.t0, 0.5 * (piece.t0 + piece.t1), piece.t1})
                if (points_.eval(tape, segment.at(t)) <= surface) return confirmed(piece.t0, t);
            if (!candidate) candidate = piece.t0;
            continue;
        }
        const double mid = 0.5 * (piece.t0 + piece.t1);
        stack.push_back({mid, piece.t1, tape});
        stack.push_back({piece.t0, mid, std::move(tape)});
    }
    if (candidate) return hitAt(*candidate, *candidate);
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
