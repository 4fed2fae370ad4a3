#include "orienteer/mapmakers/periodic.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace orienteer::mapmakers {

namespace {

void checkSizes(std::span<const Dof> dofs, std::span<const double> from, std::span<const double> to,
                const char* what) {
    if (from.size() != dofs.size() || to.size() != dofs.size())
        throw std::invalid_argument(
            std::string(what) + ": expected " + std::to_string(dofs.size()) + " DOF values, got " +
            std::to_string(from.size()) + " and " + std::to_string(to.size()));
}

std::vector<double> wrapped(std::span<const Dof> dofs, std::span<const double> q) {
    std::vector<double> w(q.begin(), q.end());
    wrapConfiguration(dofs, w);
    return w;
}

/// The short-way end e of the segment from a to b, both wrapped.
std::vector<double> endFrom(std::span<const Dof> dofs, const std::vector<double>& a,
                            const std::vector<double>& b) {
    std::vector<double> e = b;
    for (std::size_t k = 0; k < dofs.size(); ++k) {
        if (!wraps(dofs[k])) continue;
        const double d = b[k] - a[k];
        if (std::abs(d) <= std::numbers::pi) continue; // the straight way is the short one
        e[k] = b[k] - kFullTurn * std::nearbyint(d / kFullTurn);
    }
    return e;
}

/// A crossing of the seam: DOF k leaves its range at parameter t, and reads `shift` (±2π)
/// from then on.
struct Crossing {
    double t;
    std::size_t dof;
    double shift;
};

TraceResult traceEach(const CSpaceMap& map, std::span<const Dof> dofs, std::span<const double> from,
                      std::span<const double> to, bool prohibited) {
    checkSizes(dofs, from, to, prohibited ? "traceProhibitedShortWay" : "traceShortWay");
    for (const SegmentPiece& p : splitAtSeams(dofs, from, to)) {
        const TraceResult r =
            prohibited ? map.traceProhibited(p.from, p.to) : map.trace(p.from, p.to);
        if (r.classification != Classification::Safe)
            return {p.t0 + std::clamp(r.t, 0.0, 1.0) * (p.t1 - p.t0), r.classification};
    }
    return {1.0, Classification::Safe};
}

} // namespace

bool spansFullTurn(DofType type, double lo, double hi) {
    return type == DofType::Rotate && hi - lo >= kFullTurn;
}

bool wraps(const Dof& dof) {
    return dof.periodic && spansFullTurn(dof.type, dof.lo, dof.hi);
}

double wrapTurn(double v, double lo, double hi) {
    if (v >= lo && v <= hi) return v;
    double r = std::fmod(v - lo, kFullTurn);
    if (r < 0) r += kFullTurn;
    // lo + r < lo + 2π ≤ hi in exact arithmetic; the clamp keeps rounding from leaving it.
    return std::clamp(lo + r, lo, hi);
}

double wrapValue(const Dof& dof, double v) {
    return wraps(dof) ? wrapTurn(v, dof.lo, dof.hi) : v;
}

void wrapConfiguration(std::span<const Dof> dofs, std::span<double> q) {
    if (q.size() != dofs.size())
        throw std::invalid_argument("wrapConfiguration: expected " + std::to_string(dofs.size()) +
                                    " DOF values, got " + std::to_string(q.size()));
    for (std::size_t k = 0; k < q.size(); ++k)
        q[k] = wrapValue(dofs[k], q[k]);
}

std::vector<double> shortWayEnd(std::span<const Dof> dofs, std::span<const double> from,
                                std::span<const double> to) {
    checkSizes(dofs, from, to, "shortWayEnd");
    return endFrom(dofs, wrapped(dofs, from), wrapped(dofs, to));
}

std::vector<double> shortWayPoint(std::span<const Dof> dofs, std::span<const double> from,
                                  std::span<const double> to, double t) {
    checkSizes(dofs, from, to, "shortWayPoint");
    std::vector<double> a = wrapped(dofs, from), b = wrapped(dofs, to);
    if (t == 0) return a;
    if (t == 1) return b;
    const std::vector<double> e = endFrom(dofs, a, b);
    for (std::size_t k = 0; k < a.size(); ++k)
        a[k] = wrapValue(dofs[k], a[k] + t * (e[k] - a[k]));
    return a;
}

double shortWayLength(std::span<const Dof> dofs, std::span<const double> from,
                      std::span<const double> to) {
    checkSizes(dofs, from, to, "shortWayLength");
    const std::vector<double> a = wrapped(dofs, from), e = endFrom(dofs, a, wrapped(dofs, to));
    double sum = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
        sum += (e[k] - a[k]) * (e[k] - a[k]);
    return std::sqrt(sum);
}

std::vector<SegmentPiece> splitAtSeams(std::span<const Dof> dofs, std::span<const double> from,
                                       std::span<const double> to) {
    checkSizes(dofs, from, to, "splitAtSeams");
    const std::vector<double> a = wrapped(dofs, from), b = wrapped(dofs, to);
    const std::vector<double> e = endFrom(dofs, a, b);
    std::vector<Crossing> crossings;
    for (std::size_t k = 0; k < dofs.size(); ++k) {
        const Dof& d = dofs[k];
        if (!wraps(d) || (e[k] >= d.lo && e[k] <= d.hi)) continue;
        // a is in range and |e − a| ≤ π < 2π: the segment leaves through one end, once.
        const bool up = e[k] > d.hi;
        const double t = ((up ? d.hi : d.lo) - a[k]) / (e[k] - a[k]);
        crossings.push_back({std::clamp(t, 0.0, 1.0), k, up ? -kFullTurn : kFullTurn});
    }
    std::sort(crossings.begin(), crossings.end(),
              [](const Crossing& x, const Crossing& y) { return x.t < y.t; });

    // The point at s of the piece that starts at s0, each periodic DOF on its side of its seam
    // (crossed at or before s0: shifted by ±2π). Ends are exact: a at 0; at 1, b, or for a DOF
    // not yet across its seam (rounding put the crossing at 1) or that ends on the seam itself
    // (e = hi while b = lo), e — the same orientation, on this side.
    auto pointAt = [&](double s, double s0) {
        std::vector<double> p(a.size());
        for (std::size_t k = 0; k < a.size(); ++k) {
            const Dof& d = dofs[k];
            if (!wraps(d)) { // between two in-range ends stays in range, rounding or not
                p[k] = s == 0   ? a[k]
                       : s == 1 ? b[k]
                                : std::clamp(a[k] + s * (b[k] - a[k]), std::min(a[k], b[k]),
                                             std::max(a[k], b[k]));
                continue;
            }
            double shift = 0;
            for (const Crossing& c : crossings)
                if (c.dof == k && c.t <= s0) shift = c.shift;
            const double v = s == 1 && shift != 0 ? b[k]
                             : s == 1             ? e[k]
                             : s == 0             ? a[k] + shift
                                                  : a[k] + s * (e[k] - a[k]) + shift;
            p[k] = std::clamp(v, d.lo, d.hi);
        }
        return p;
    };

    std::vector<SegmentPiece> pieces;
    double s0 = 0;
    auto close = [&](double s1) {
        if (s1 <= s0) return; // two seams at once, or a seam at an end: no piece between
        pieces.push_back(SegmentPiece{s0, s1, pointAt(s0, s0), pointAt(s1, s0)});
        s0 = s1;
    };
    for (const Crossing& c : crossings)
        close(c.t);
    close(1.0);
    return pieces;
}

TraceResult traceShortWay(const CSpaceMap& map, std::span<const Dof> dofs,
                          std::span<const double> from, std::span<const double> to) {
    return traceEach(map, dofs, from, to, false);
}

TraceResult traceProhibitedShortWay(const CSpaceMap& map, std::span<const Dof> dofs,
                                    std::span<const double> from, std::span<const double> to) {
    return traceEach(map, dofs, from, to, true);
}

} // namespace orienteer::mapmakers
