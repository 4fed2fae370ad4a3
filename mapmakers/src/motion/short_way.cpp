#include "orienteer/mapmakers/motion/short_way.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace orienteer::mapmakers {

namespace {

constexpr double kTurn = 2 * std::numbers::pi;

void checkSizes(std::span<const MotionDof> dofs, std::span<const double> a,
                std::span<const double> b) {
    if (a.size() != dofs.size() || b.size() != dofs.size())
        throw std::invalid_argument("short-way segment: expected " + std::to_string(dofs.size()) +
                                    " DOF values");
}

} // namespace

std::vector<MotionDof> motionDofs(const std::vector<Dof>& dofs) {
    std::vector<MotionDof> out;
    out.reserve(dofs.size());
    for (const Dof& d : dofs)
        out.push_back(
            {d.lo, d.hi, d.periodic || (d.type == DofType::Rotate && d.hi - d.lo >= kTurn)});
    return out;
}

double shortWayDelta(const MotionDof& dof, double a, double b) {
    const double d = b - a;
    if (!dof.periodic) return d;
    // std::remainder is exact and rounds the quotient to nearest (ties to even), so ±π stays
    // ±π: of two equally short ways the direct one is taken.
    return std::remainder(d, kTurn);
}

double wrapInto(const MotionDof& dof, double v) {
    if (!dof.periodic) return v;
    while (v > dof.hi)
        v -= kTurn;
    while (v < dof.lo)
        v += kTurn;
    return v;
}

double shortWayDistance(std::span<const MotionDof> dofs, std::span<const double> a,
                        std::span<const double> b) {
    checkSizes(dofs, a, b);
    double s = 0;
    for (std::size_t k = 0; k < dofs.size(); ++k) {
        const double d = shortWayDelta(dofs[k], a[k], b[k]);
        s += d * d;
    }
    return std::sqrt(s);
}

std::vector<SegmentPiece> shortWayPieces(std::span<const MotionDof> dofs, std::span<const double> a,
                                         std::span<const double> b) {
    checkSizes(dofs, a, b);
    const std::size_t n = dofs.size();
    std::vector<double> delta(n);
    struct Crossing {
        double t;
        std::size_t dof;
        double before, after; ///< the DOF's value at the cut, ending one piece / starting the next
    };
    std::vector<Crossing> cuts;
    for (std::size_t k = 0; k < n; ++k) {
        delta[k] = shortWayDelta(dofs[k], a[k], b[k]);
        if (!dofs[k].periodic || delta[k] == 0) continue;
        // |delta| ≤ π ≤ the range, so the segment leaves the range at most once per DOF.
        const double end = a[k] + delta[k];
        if (end > dofs[k].hi)
            cuts.push_back({(dofs[k].hi - a[k]) / delta[k], k, dofs[k].hi,
                            std::max(dofs[k].lo, dofs[k].hi - kTurn)});
        else if (end < dofs[k].lo)
            cuts.push_back({(dofs[k].lo - a[k]) / delta[k], k, dofs[k].lo,
                            std::min(dofs[k].hi, dofs[k].lo + kTurn)});
    }
    std::stable_sort(cuts.begin(), cuts.end(),
                     [](const Crossing& x, const Crossing& y) { return x.t < y.t; });
    std::vector<double> offset(n, 0.0);
    auto at = [&](double t) {
        std::vector<double> p(n);
        for (std::size_t k = 0; k < n; ++k)
            p[k] = std::clamp(a[k] + delta[k] * t + offset[k], dofs[k].lo, dofs[k].hi);
        return p;
    };
    std::vector<SegmentPiece> pieces;
    double t0 = 0;
    std::vector<double> start(a.begin(), a.end());
    for (const Crossing& c : cuts) {
        const double t = std::clamp(c.t, t0, 1.0);
        SegmentPiece piece{start, at(t), t0, t};
        piece.to[c.dof] = c.before;
        pieces.push_back(std::move(piece));
        offset[c.dof] += c.after - c.before;
        start = at(t);
        start[c.dof] = c.after;
        t0 = t;
    }
    // The last piece ends at b, unless b is the end it reaches plus whole turns (a range
    // longer than a turn, or the two ends of a one-turn range): then it ends where the segment
    // does, and a zero-length piece at b, the same configuration, follows.
    std::vector<double> end = at(1.0);
    bool turned = false;
    for (std::size_t k = 0; k < n; ++k)
        if (dofs[k].periodic && std::abs(end[k] - b[k]) > 0.5 * kTurn)
            turned = true;
        else
            end[k] = b[k];
    pieces.push_back({start, end, t0, 1.0});
    if (turned)
        pieces.push_back({std::vector<double>(b.begin(), b.end()),
                          std::vector<double>(b.begin(), b.end()), 1.0, 1.0});
    return pieces;
}

TraceResult traceShortWay(const CSpaceMap& map, std::span<const MotionDof> dofs,
                          std::span<const double> a, std::span<const double> b) {
    for (const SegmentPiece& p : shortWayPieces(dofs, a, b)) {
        const TraceResult r = map.trace(p.from, p.to);
        if (r.classification != Classification::Safe)
            return {p.t0 + r.t * (p.t1 - p.t0), r.classification};
    }
    return {1.0, Classification::Safe};
}

std::vector<double> shortWayPoint(std::span<const MotionDof> dofs, std::span<const double> a,
                                  std::span<const double> b, double t) {
    checkSizes(dofs, a, b);
    std::vector<double> p(dofs.size());
    for (std::size_t k = 0; k < dofs.size(); ++k)
        p[k] = std::clamp(wrapInto(dofs[k], a[k] + t * shortWayDelta(dofs[k], a[k], b[k])),
                          dofs[k].lo, dofs[k].hi);
    return p;
}

} // namespace orienteer::mapmakers
