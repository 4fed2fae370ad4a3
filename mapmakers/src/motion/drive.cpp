// drive(): the mechanism-behaviour trace of thesis §9.6.1 over a precise map (see drive.hpp).
//
// Each stretch: the alternatives of tangent cones at q (drive_contact.hpp); per cone the least
// change of the free DOFs that keeps every active constraint from closing (a small quadratic
// programme, below); the least over the cones; then the straight stretch along that velocity to
// the map's exact first prohibited point (traceProhibited, PreciseMap), which is the next event.
// Along one curved contact the stretch is put back on it; where boxes covering its curved piece
// are proven to hold that contact alone (provenPart), nothing else can be met on it, so it is
// not traced and need not keep to the chord rule (docs/cspace.md "Exact on analytic maps").
// Invariant: every state kept has potential ≥ −tolerance/4 (docs/maps.md: within the contact band,
// never inside the obstacle by more than its tolerance).
#include "orienteer/mapmakers/motion/drive.hpp"

#include "orienteer/mapmakers/periodic.hpp"
#include "orienteer/mapmakers/precise/contact_constraint.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/kernel/cancelled.hpp"
#include "orienteer/kernel/line_hit.hpp"
#include "orienteer/kernel/query_tape.hpp"
#include "orienteer/kernel/tape.hpp"

#include "drive_contact.hpp"
#include "drive_request.hpp"
#include "least_change.hpp"
#include "local_tape.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <optional>

namespace orienteer::mapmakers {

namespace {

using detail::ActiveConstraint;
using detail::Cone;

constexpr double kLocalPad = 0.01;
/// Along one curved term alone (Driver::provenPart): the greatest dip of a stretch's
/// tangent from the term, as a part of the stretch's length, and how many lengths are tried
/// (halving) before the chord rule is taken.
constexpr double kLongDip = 0.03;
constexpr int kLongTries = 4;
/// How far every other constraint must be from such a stretch, in curve tolerances: a stretch
/// proven alone ends no nearer another contact than that, so the last way to it is traced as
/// before, from where the FCL route (`cspace drive --scene`, contact within 1e-6 × the scene's
/// size, 1000 × the map's tolerance) does not yet see the bodies touch: the event's pair is new.
constexpr double kClearance = 4;
/// Halvings of a piece of such a stretch not proven (to 1/256 of it), before only the part
/// proven is taken.
constexpr int kProofDepth = 8;
/// How many halvings of a chord firstProhibited() may leave out or read off a smaller tape.
constexpr unsigned kChordHalvings = 3;

std::vector<kernel::Dimension> dimensions(const std::vector<Dof>& dofs) {
    std::vector<kernel::Dimension> dims;
    for (const Dof& d : dofs)
        dims.push_back(kernel::Dimension::named(d.fullName));
    return dims;
}

/// The least margin of the drive's local tape (local_tape.hpp) past the boxes it prunes to: a
/// hundredth of each moving DOF's range, enough for the stretches near one contact; for a DOF the
/// drive keeps fixed twice the contact analyser's box (`analysed`: its half widths), the widest
/// box the drive asks for there (a chord and the band are points in it): a box thin in the
/// fixed DOFs leaves the few clauses of the contact at their values (a 6-DOF catch at fixed
/// angles).
std::vector<double> localPad(const std::vector<Dof>& dofs, const std::vector<DriveRole>& roles,
                             const std::vector<double>& analysed) {
    std::vector<double> pad;
    for (std::size_t k = 0; k < dofs.size(); ++k)
        pad.push_back(roles[k] == DriveRole::Fixed ? 2 * analysed[k]
                                                   : kLocalPad * (dofs[k].hi - dofs[k].lo));
    return pad;
}

std::vector<kernel::Interval> dofRanges(const std::vector<Dof>& dofs) {
    std::vector<kernel::Interval> out;
    for (const Dof& d : dofs)
        out.emplace_back(d.lo, d.hi);
    return out;
}

/// This thread's contact analyser for its local tape `local` of `map`: kept with it, so that a
/// drive starting where the last ended reads its start's analysis again (drive_contact.hpp).
detail::ContactAnalyser& analyserFor(detail::LocalTape& local, const PreciseMap& map) {
    thread_local std::optional<detail::ContactAnalyser> kept;
    thread_local std::uint64_t generation = 0;
    thread_local double tolerance = 0;
    if (!kept || generation != local.generation() || tolerance != map.tolerance()) {
        kept.emplace(local, map.dofs(), 16 * map.tolerance(), 0.25 * map.tolerance());
        generation = local.generation();
        tolerance = map.tolerance();
    }
    return *kept;
}

/// This thread's local tape for the map (local_tape.hpp).
detail::LocalTape& localTape(const PreciseMap& map) {
    return detail::LocalTape::forMap(map.tape(), dimensions(map.dofs()), dofRanges(map.dofs()));
}

struct Motion {
    std::vector<double> velocity; ///< per DOF, per unit of t
    Cone cone;
    double change = 0; ///< |free part|²
};

class Driver {
  public:
    Driver(const PreciseMap& map, const DriveRequest& request, const DriveOptions& options,
           detail::LocalTape& local)
        : map_(map), dofs_(map.dofs()), request_(request), tol_(map.tolerance()),
          curveTol_(options.curveTolerance > 0 ? options.curveTolerance : 1000 * map.tolerance()),
          options_(options), local_(local), analyser_(analyserFor(local_, map)),
          piece_(local_, map.dofs(), 16 * map.tolerance(), 0.25 * map.tolerance()) {
        n_ = dofs_.size();
        local_.setPad(localPad(dofs_, request.roles, analyser_.halfWidths()));
        for (std::size_t k = 0; k < n_; ++k) {
            dims_.push_back(kernel::Dimension::named(dofs_[k].fullName));
            if (request.roles[k] == DriveRole::Free) {
                free_.push_back(k);
                freeRanges_.push_back({dofs_[k].lo, dofs_[k].hi, wraps(dofs_[k])});
            }
        }
        rate_.assign(n_, 0.0);
        for (std::size_t k = 0; k < n_; ++k)
            if (request.roles[k] == DriveRole::Driven)
                rate_[k] = wraps(dofs_[k]) ? shortWayEnd(std::span(&dofs_[k], 1),
                                                         std::span(&request.from[k], 1),
                                                         std::span(&request.target[k], 1))[0] -
                                                 request.from[k]
                                           : request.target[k] - request.from[k];
    }

    DriveResult run();

  private:
    /// Within the contact band; read off the local tape where it holds (the band bisection's
    /// points are near the last contact), else the map's potential (its own query cache).
    bool ok(std::span<const double> q) const {
        if (!inRange(q)) return map_.potential(q) >= -0.25 * tol_;
        if (inBand(q)) return bandCode_.eval(q.data(), bandSlots_) >= -0.25 * tol_;
        if (local_.holds(q)) return local_.value(q) >= -0.25 * tol_;
        // Far from every contact the lattice cell round q decides it (local_tape.hpp).
        return local_.floor(q) >= -0.25 * tol_ || map_.potential(q) >= -0.25 * tol_;
    }
    bool inBand(std::span<const double> q) const {
        if (bandBox_.empty()) return false;
        for (std::size_t k = 0; k < n_; ++k)
            if (!(q[k] >= bandBox_[k].lo() && q[k] <= bandBox_[k].hi())) return false;
        return true;
    }
    void makeBand(const std::vector<double>& a, const std::vector<double>& b);
    bool inRange(std::span<const double> q) const {
        for (std::size_t k = 0; k < n_; ++k)
            if (!(q[k] >= dofs_[k].lo && q[k] <= dofs_[k].hi)) return false;
        return true;
    }
    std::optional<Motion> motion(const std::vector<Cone>& cones, std::span<const double> q) const;
    bool correct(std::vector<double>& q, Cone cone, double limit,
                 const std::vector<double>& predicted);
    double provenPart(const std::vector<double>& q, const std::vector<double>& v, double s,
                      const Cone& cone);
    double firstProhibited(const std::vector<double>& q, const std::vector<double>& q1,
                           bool curved);
    bool collect(const std::vector<double>& q, const std::vector<double>& q1, unsigned depth,
                 std::uint64_t index, const kernel::Tape& tape, double clear);
    std::vector<double> along(const std::vector<double>& q, const std::vector<double>& v,
                              double s) const {
        std::vector<double> out(n_);
        for (std::size_t k = 0; k < n_; ++k) {
            out[k] = q[k] + s * v[k];
            // Rounding must not carry a driven DOF past the end of its range.
            if (!wraps(dofs_[k])) out[k] = std::clamp(out[k], dofs_[k].lo, dofs_[k].hi);
        }
        return out;
    }
    std::vector<double> wrapped(std::vector<double> q) const {
        wrapConfiguration(dofs_, q);
        return q;
    }
    double stretchLimit(const std::vector<double>& q, const std::vector<double>& v, double s) const;

    const PreciseMap& map_;
    const std::vector<Dof>& dofs_;
    const DriveRequest& request_;
    double tol_, curveTol_;
    DriveOptions options_;
    detail::LocalTape& local_;          ///< this thread's (kept across drives); before analyser_
    detail::ContactAnalyser& analyser_; ///< this thread's, kept with local_ (analyserFor)
    detail::ContactAnalyser piece_;     ///< for the boxes round a curved piece (provenPart)
    /// The tape pruned to the box of the last band bisection (its points: makeBand).
    std::vector<kernel::Interval> bandBox_;
    kernel::QueryTape bandCode_;
    mutable std::vector<double> bandSlots_;
    kernel::LineTracer chord_;
    std::vector<kernel::Interval> chordBox_; ///< per DOF (scratch)
    std::vector<kernel::LinePiece> pieces_;  ///< the chord's (scratch)
    std::size_t n_ = 0;
    std::vector<kernel::Dimension> dims_;
    std::vector<std::size_t> free_;
    std::vector<detail::FreeRange> freeRanges_; ///< free_'s ranges
    std::vector<double> rate_; ///< driven DOFs' velocity per unit t (short way round)
};

std::optional<Motion> Driver::motion(const std::vector<Cone>& cones,
                                     std::span<const double> q) const {
    std::optional<Motion> best;
    const Eigen::Index f = static_cast<Eigen::Index>(free_.size());
    for (const Cone& cone : cones) {
        std::vector<std::span<const double>> normals;
        for (const ActiveConstraint& c : cone)
            normals.emplace_back(c.normal);
        const auto x = detail::leastFreeChange(normals, rate_, free_, freeRanges_, q);
        if (!x || (best && x->squaredNorm() >= best->change)) continue;
        Motion m{rate_, cone, x->squaredNorm()};
        for (Eigen::Index j = 0; j < f; ++j)
            m.velocity[free_[j]] = (*x)(j);
        best = std::move(m);
    }
    return best;
}

// Newton steps of the free DOFs, least norm, back onto the cone's terms that a chord across a
// curved surface has left off them: below their thresholds, or above them where the stretch
// kept them (predicted, to first order, still on their thresholds): a chord along a contact
// that curves away lifts the free DOFs off it, ahead of where the least change would have them
// (the wheel turned past the bar that turns it), and the stretch would end in a release half
// way along each chord. A chord's dip is second order in its length, so a step longer than
// `limit` (the stretch's own length) is no correction: it is a term past the end of its face
// (a release), whose linearisation sends the free DOFs far round (a wheel swung back through
// the bar that pushed it); such a step is not taken. `predicted`: per cone term, its value
// linearised along the stretch to q. True when it ends with no term left off (within a tenth
// of the tolerance).
bool Driver::correct(std::vector<double>& q, Cone cone, double limit,
                     const std::vector<double>& predicted) {
    if (free_.empty() || cone.empty()) return true;
    for (int iteration = 0; iteration < 6; ++iteration) {
        analyser_.refresh(q, cone);
        std::vector<const ActiveConstraint*> low;
        for (std::size_t i = 0; i < cone.size(); ++i) {
            const ActiveConstraint& c = cone[i];
            if (c.value < -0.1 * tol_ || (predicted[i] < 0.1 * tol_ && c.value > 0.1 * tol_))
                low.push_back(&c);
        }
        if (low.empty()) return true;
        Eigen::MatrixXd J(low.size(), free_.size());
        Eigen::VectorXd r(low.size());
        for (std::size_t i = 0; i < low.size(); ++i) {
            for (std::size_t j = 0; j < free_.size(); ++j)
                J(i, j) = low[i]->normal[free_[j]];
            r(i) = -low[i]->value;
        }
        const Eigen::VectorXd dq = J.completeOrthogonalDecomposition().solve(r);
        if (!(dq.norm() <= limit)) return false;
        for (std::size_t j = 0; j < free_.size(); ++j) {
            const Dof& d = dofs_[free_[j]];
            q[free_[j]] += dq(j);
            if (!wraps(d)) q[free_[j]] = std::clamp(q[free_[j]], d.lo, d.hi);
        }
    }
    return false;
}

// A stretch along one curved term, put back on it, need not follow the chord rule (the chord's
// trace stands for the curved piece only within curveTolerance of it) where the curved piece is
// proven to meet nothing but that term: boxes covering it hold the term alone
// (ContactAnalyser::alone). The box of a piece from τa to τb of the stretch: its driven DOFs'
// chord; its free DOFs' corrected values at both ends, widened on both sides by that part of
// the correction at the stretch's end (the dip of its tangent) and a few tolerances: an arc of
// even curvature leaves the chord of a part p of it by p²/4 of that dip, so the margin is 4/p
// at least. A piece not proven is halved (kProofDepth
// times). The part of the stretch (from its start) proven so; 0: none. Every
// correction must converge.
double Driver::provenPart(const std::vector<double>& q, const std::vector<double>& v, double s,
                          const Cone& cone) {
    double length = 0;
    for (std::size_t k = 0; k < n_; ++k)
        length += v[k] * v[k];
    length = s * std::sqrt(length);
    auto corrected = [&](double tau, std::vector<double>& p) {
        p = along(q, v, tau * s); // unwrapped: the boxes span the piece without a jump
        std::vector<double> predicted;
        for (const ActiveConstraint& c : cone) {
            double value = c.value;
            for (std::size_t k = 0; k < n_; ++k)
                value += c.normal[k] * tau * s * v[k];
            predicted.push_back(value);
        }
        return correct(p, cone, length, predicted);
    };
    std::vector<double> end;
    if (!corrected(1, end)) return 0;
    const std::vector<double> q1 = along(q, v, s);
    double dip = 0;
    for (std::size_t j : free_)
        dip = std::max(dip, std::abs(end[j] - q1[j]));
    auto box = [&](double ta, const std::vector<double>& pa, double tb,
                   const std::vector<double>& pb) {
        std::vector<kernel::Interval> b(n_);
        for (std::size_t k = 0; k < n_; ++k) {
            double lo = std::min(pa[k], pb[k]), hi = std::max(pa[k], pb[k]);
            if (request_.roles[k] == DriveRole::Free) {
                const double widen = dip * (tb - ta) + 4 * tol_;
                lo -= widen, hi += widen;
            }
            b[k] = kernel::Interval(lo, hi);
        }
        return b;
    };
    const std::vector<double> start = along(q, v, 0);
    if (!piece_.prepareAlone(box(0, start, 1, end), q, cone.front(), kClearance * curveTol_))
        return 0;
    // How far from ta the piece ta → tb is proven.
    std::function<double(double, const std::vector<double>&, double, const std::vector<double>&,
                         int)>
        reach = [&](double ta, const std::vector<double>& pa, double tb,
                    const std::vector<double>& pb, int depth) -> double {
        if (piece_.alone(box(ta, pa, tb, pb))) return tb;
        std::vector<double> pm;
        const double tm = 0.5 * (ta + tb);
        if (depth == 0 || !corrected(tm, pm)) return ta;
        const double r = reach(ta, pa, tm, pm, depth - 1);
        return r < tm ? r : reach(tm, pm, tb, pb, depth - 1);
    };
    return reach(0, start, 1, end, kProofDepth);
}

// The parameter on the chord q → q1 of its first point of potential ≤ −tolerance (1: none),
// by the kernel's exact first hit along a line (thesis §9.6.1; kernel/line_hit.hpp) on the tape
// pruned to the chord's box: each flat term is a + b·u over the chord parameter u, with
// b = normal · (q1 − q) summed before interval arithmetic sees it. A term the chord slides along
// is then a constant, so the bisection does not grind along a contact it keeps (over the DOF box
// it would: every box there reaches the surface). Across a curved contact the obstacle is
// lowered by curveTolerance, so that the chord's own dip is not a new contact.
double Driver::firstProhibited(const std::vector<double>& q, const std::vector<double>& q1,
                               bool curved) {
    chordBox_.resize(n_);
    for (std::size_t k = 0; k < n_; ++k)
        chordBox_[k] = kernel::Interval(std::min(q[k], q1[k]), std::max(q[k], q1[k]));
    const double raise = curved ? curveTol_ : 2 * tol_;
    // The first hit is where potential + raise ≤ tolerance: none where a lattice cell round the
    // chord bounds the potential above that by a tolerance (free C-space; local_tape.hpp).
    const double clear = 2 * tol_ - raise;
    if (local_.floor(chordBox_) > clear) return 1.0;
    // The line tracer folds what the chord does not move and prunes per piece itself, so the
    // tape is not pruned to the chord's box first (over the box, a pass of the whole tape); the
    // chord's parts that kept cells prove clear are left out, and each other part is read off
    // the smallest tape known there (a chord through free C-space into a contact: the cells
    // near the contact).
    pieces_.clear();
    // A copy (tapes share their data): the lattice may drop its cells while the halves are
    // looked up, and a piece keeps its tape.
    const kernel::Tape whole = local_.around(chordBox_);
    collect(q, q1, 0, 0, whole, clear);
    double length2 = 0;
    for (std::size_t k = 0; k < n_; ++k)
        length2 += (q1[k] - q[k]) * (q1[k] - q[k]);
    kernel::FirstHitOptions o;
    o.tolerance = length2 > 0 ? std::max(tol_ / std::sqrt(length2), 1e-15) : 1.0;
    o.surfaceTolerance = tol_;
    const auto hit = chord_.firstHit(pieces_, o, raise);
    return hit ? std::min(1.0, hit->t) : 1.0;
}

// Node (depth, index) of the chord q → q1, u ∈ [index·2^−depth, (index + 1)·2^−depth], not known
// to be clear, read off `tape` (equal to the map's over it): its halves down to kChordHalvings,
// a half left out where a kept lattice cell round it is above `clear`, and read off that cell's
// tape where it is smaller. Appends the node's pieces to pieces_; true when that is the node
// itself on `tape` (nothing left out, no smaller tape), so that a parent can be one piece.
bool Driver::collect(const std::vector<double>& q, const std::vector<double>& q1, unsigned depth,
                     std::uint64_t index, const kernel::Tape& tape, double clear) {
    const std::size_t first = pieces_.size();
    if (depth < kChordHalvings) {
        bool whole = true;
        for (const std::uint64_t half : {2 * index, 2 * index + 1}) {
            const double width = std::ldexp(1.0, -static_cast<int>(depth + 1));
            const double u0 = static_cast<double>(half) * width, u1 = u0 + width;
            std::vector<kernel::Interval> part(n_);
            for (std::size_t k = 0; k < n_; ++k) {
                const double a = q[k] + u0 * (q1[k] - q[k]), b = q[k] + u1 * (q1[k] - q[k]);
                // A few rounding errors' margin: the tracer's own points, rounded outward.
                const double lo = std::min(a, b), hi = std::max(a, b);
                part[k] = kernel::Interval(lo - 1e-14 * (1 + std::abs(lo)),
                                           hi + 1e-14 * (1 + std::abs(hi)));
            }
            const auto cell = local_.cell(part);
            if (cell && cell->second.lo() > clear) {
                whole = false;
                continue;
            }
            const bool smaller = cell && cell->first.size() < tape.size();
            const bool one = collect(q, q1, depth + 1, half, smaller ? cell->first : tape, clear);
            whole = whole && one && !smaller;
        }
        if (!whole) return false;
        pieces_.resize(first);
    }
    kernel::LinePiece piece{depth, index, tape, {}, {}};
    // Inputs that are not DOFs read 0 (Point semantics), as everywhere in the map.
    const auto inputs = tape.inputs();
    piece.origin.assign(inputs.size(), 0.0);
    piece.direction.assign(inputs.size(), 0.0);
    for (std::size_t r = 0; r < inputs.size(); ++r)
        for (std::size_t k = 0; k < n_; ++k)
            if (inputs[r] == dims_[k]) piece.origin[r] = q[k], piece.direction[r] = q1[k] - q[k];
    pieces_.push_back(std::move(piece));
    return true;
}

// The band bisection's points are between a (at `back`) and b (the hit), where the next
// stretch starts: the drive's local tape is made round them (it is where the drive stays), and
// pruned again to their box, widened by its own width and a few tolerances for the corrections
// of a curved stretch, so the bisection reads a tape of the few clauses there (values exact).
void Driver::makeBand(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<kernel::Interval> hull(n_);
    for (std::size_t k = 0; k < n_; ++k)
        hull[k] = kernel::Interval(std::min(a[k], b[k]), std::max(a[k], b[k]));
    local_.settle(hull);
    bandBox_.resize(n_);
    for (std::size_t k = 0; k < n_; ++k) {
        const double widen = hull[k].width() + 4 * tol_;
        bandBox_[k] = kernel::Interval(hull[k].lo() - widen, hull[k].hi() + widen);
    }
    bandCode_ = kernel::QueryTape(local_.prune(bandBox_).second, dims_);
}

// How far along v (in t) a stretch may go: to t = 1, no non-periodic free DOF out of its range,
// no periodic DOF more than a quarter turn (the short way round stays the way it is driven).
double Driver::stretchLimit(const std::vector<double>& q, const std::vector<double>& v,
                            double s) const {
    for (std::size_t k = 0; k < n_; ++k) {
        if (v[k] == 0) continue;
        const Dof& d = dofs_[k];
        if (wraps(d))
            s = std::min(s, 0.5 * std::numbers::pi / std::abs(v[k]));
        else if (request_.roles[k] == DriveRole::Free)
            s = std::min(s, std::max(0.0, (v[k] > 0 ? d.hi - q[k] : q[k] - d.lo) / std::abs(v[k])));
    }
    return s;
}

bool sameNormal(const std::vector<double>& a, const std::vector<double>& b) {
    double na = 0, nb = 0, dot = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
        na += a[k] * a[k], nb += b[k] * b[k], dot += a[k] * b[k];
    // Within about 8°: a curved contact's normal turns a little from one stretch to the next.
    return dot > 0.99 * std::sqrt(na * nb);
}

DriveResult Driver::run() {
    DriveResult result;
    std::vector<double> q = wrapped(request_.from);
    double t = 0;
    result.trajectory.push_back(q);
    Cone previous; // the constraints active before the last stretch
    bool eventPending = false;
    std::vector<double> lastVelocity;
    std::size_t stalls = 0;
    // The analysis needsLess made last, where: at the end of a stretch with no release it is
    // where the next stretch starts (the same tape pruned round the same q: the same answer).
    std::vector<double> analysedAt;
    std::vector<Cone> analysed;
    std::optional<Motion> analysedMotion;
    while (t < 1) {
        if (options_.cancel && options_.cancel->load()) throw kernel::Cancelled();
        if (++result.steps > options_.maxSteps) break;
        const bool known = !analysedAt.empty() && analysedAt == q;
        analysedAt.clear();
        const std::vector<Cone> cones = known ? std::move(analysed) : analyser_.at(q);
        const std::optional<Motion> m = known           ? std::move(analysedMotion)
                                        : cones.empty() ? std::nullopt
                                                        : motion(cones, q);
        if (eventPending) {
            // The DOFs of the constraints that are new since the stretch that met them.
            DriveEvent& e = result.events.back();
            const Cone& now = m ? m->cone : (cones.empty() ? Cone{} : cones.front());
            for (const ActiveConstraint& c : now) {
                bool seen = false;
                for (const ActiveConstraint& p : previous)
                    seen = seen || sameNormal(c.normal, p.normal);
                if (seen) continue;
                for (std::size_t k = 0; k < n_; ++k)
                    if (std::abs(c.normal[k]) > 1e-9 &&
                        std::find(e.dofs.begin(), e.dofs.end(), k) == e.dofs.end())
                        e.dofs.push_back(k);
            }
            std::sort(e.dofs.begin(), e.dofs.end());
            // A curved contact's own chord meeting it again is no new contact.
            if (e.dofs.empty() && m) {
                result.events.pop_back();
            } else {
                // The same bodies still touching: a constraint on exactly the DOFs of one that
                // was active, or of the last event when the stretch began on the surface (within
                // a chord's dip: it slid along a curved contact and met it again).
                for (const ActiveConstraint& p : previous) {
                    std::vector<std::size_t> involved;
                    for (std::size_t k = 0; k < n_; ++k)
                        if (std::abs(p.normal[k]) > 1e-9) involved.push_back(k);
                    e.continuing = e.continuing || involved == e.dofs;
                }
                const std::size_t count = result.events.size();
                if (!e.continuing && count >= 2 && result.events[count - 2].dofs == e.dofs)
                    e.continuing = map_.potential(e.from) <= curveTol_;
            }
            eventPending = false;
        }
        if (!m) {
            result.jammed = true;
            break;
        }
        const std::vector<double>& v = m->velocity;
        double s = stretchLimit(q, v, 1 - t);
        // Along a curved active term the stretch is shortened until its linearisation error
        // (the chord's dip) is within a quarter of the curve tolerance; along one curved term
        // alone (provenPart) only until the dip is a small part of the stretch's length.
        bool curved = false, alone = false;
        Cone probe = m->cone;
        double speed = 0;
        for (std::size_t k = 0; k < n_; ++k)
            speed += v[k] * v[k];
        speed = std::sqrt(speed);
        int longTries = m->cone.size() == 1 && !free_.empty() ? kLongTries : 0;
        for (int halvings = 0; halvings < 60 && !probe.empty(); ++halvings) {
            analyser_.refresh(along(q, v, s), probe);
            double error = 0;
            for (std::size_t i = 0; i < probe.size(); ++i) {
                double predicted = m->cone[i].value;
                for (std::size_t k = 0; k < n_; ++k)
                    predicted += m->cone[i].normal[k] * s * v[k];
                error = std::max(error, std::abs(probe[i].value - predicted));
            }
            if (error <= 0.1 * tol_) break;
            curved = true;
            const bool chord = error <= 0.25 * curveTol_; // the chord rule holds
            // The dip grows as the square of the stretch, the allowance as the stretch. At the
            // chord rule's length too a proof is tried: a part of it proven (approaching a
            // constraint the box finds) leaves the chord's trace less of the way to that.
            const double allowed = kLongDip * speed * s;
            if (longTries > 0 && error <= allowed) {
                --longTries;
                if (const double part = provenPart(q, v, s, m->cone); part > 0) {
                    s *= part;
                    alone = true;
                    break;
                }
                if (chord) break;
                s *= 0.5;
                continue;
            }
            if (chord) break;
            s *= longTries > 0 ? std::clamp(0.9 * allowed / error, 0.1, 0.5)
                               : std::clamp(std::sqrt(0.25 * curveTol_ / error), 0.1, 0.5);
        }
        const std::vector<double> q1 = along(q, v, s); // unwrapped: the terms' sin/cos wrap
        const double h = alone ? 1.0 : firstProhibited(q, q1, curved);
        double length = 0;
        for (std::size_t k = 0; k < n_; ++k)
            length += v[k] * v[k];
        length = s * std::sqrt(length);
        auto at = [&](double tau) {
            std::vector<double> p = wrapped(along(q, v, tau * s));
            if (curved) {
                std::vector<double> predicted;
                for (const ActiveConstraint& c : m->cone) {
                    double value = c.value;
                    for (std::size_t k = 0; k < n_; ++k)
                        value += c.normal[k] * tau * s * v[k];
                    predicted.push_back(value);
                }
                correct(p, m->cone, length, predicted);
            }
            return p;
        };
        double tau = h;
        std::vector<double> next = at(tau);
        if (!ok(next)) {
            // Back to the last point within the contact band (q itself is one), by bisection.
            // The band's edge is a few tolerances before the hit unless the stretch grazes the
            // surface: once a point `back` there is in the band, the halvings that only close in
            // on it from q are taken without evaluating (the same points, the same end), and an
            // end reached so is checked, with the full bisection if it is not in the band.
            const double back = tau - (length > 0 ? 16 * tol_ / length : 1.0);
            // The bisection's points are between `back` and the hit, where the next stretch
            // starts: the local tape is made round them, so they are read off it.
            const std::vector<double> backPoint = back > 0 ? at(back) : q;
            makeBand(backPoint, next);
            const bool backOk = back > 0 && ok(backPoint);
            auto bisect = [&](bool skip) {
                double lo = 0, hi = tau;
                bool checked = true;
                for (int i = 0; i < 50 && hi - lo > 1e-15; ++i) {
                    const double mid = 0.5 * (lo + hi);
                    if (skip && mid <= back) {
                        lo = mid, checked = false;
                    } else if (ok(at(mid))) {
                        lo = mid, checked = true;
                    } else {
                        hi = mid;
                    }
                }
                return checked || ok(at(lo)) ? std::optional<double>(lo) : std::nullopt;
            };
            const std::optional<double> fast = backOk ? bisect(true) : std::nullopt;
            const double lo = fast ? *fast : *bisect(false);
            tau = lo;
            next = at(tau);
        }
        bool released = false;
        if (m->change > 0 && tau > 0) {
            // A release: where the free DOFs stop having to move as fast (a contact slid off the
            // end of a face, or gave way to an alternative needing less), the stretch ends, or
            // they would keep moving on their own. The least change is found again at `next`;
            // if it needs less, the point where it starts to is found by bisection.
            auto needsLess = [&](const std::vector<double>& p) {
                analysed = analyser_.at(p);
                analysedMotion = analysed.empty() ? std::nullopt : motion(analysed, p);
                analysedAt = p;
                // Along a curved contact the need changes continuously; a release is a drop.
                return analysedMotion &&
                       analysedMotion->change < m->change * (curved ? 0.5 : 1 - 1e-9);
            };
            if (needsLess(next)) {
                double lo = 0, hi = tau;
                for (int i = 0; i < 60 && hi - lo > 1e-15; ++i) {
                    const double mid = 0.5 * (lo + hi);
                    (needsLess(at(mid)) ? hi : lo) = mid;
                }
                tau = hi;
                released = true;
                next = at(tau);
                if (!ok(next)) tau = lo, next = at(tau);
            }
        }
        const double advance = tau * s;
        const bool whole = h >= 1 && tau == h;
        t = whole ? std::min(1.0, t + s) : t + advance;
        if (lastVelocity != v) result.trajectory.push_back(q);
        lastVelocity = v;
        std::vector<double> stretchStart = std::move(q);
        q = next;
        if (h < 1 && !released) {
            if (advance <= 1e-14) {
                // Met the same constraint again without moving: the cone missed a term within
                // the band; after a few tries this is a jam.
                if (++stalls > 8) {
                    result.jammed = true;
                    break;
                }
                continue;
            }
            stalls = 0;
            result.events.push_back({t, q, {}, std::move(stretchStart)});
            previous = m->cone;
            eventPending = true;
        }
    }
    const bool reached = t >= 1; // else jammed, or stopped at maxSteps
    if (reached) t = 1;
    // A stretch ended exactly at t = 1 puts the driven DOFs at their targets, rounding aside.
    if (reached && !result.jammed)
        for (std::size_t k = 0; k < n_; ++k)
            if (request_.roles[k] == DriveRole::Driven)
                q[k] = wrapValue(dofs_[k], request_.target[k]);
    // Kept for the next drive's start check (local_tape.hpp): within the band, not prohibited.
    local_.setLastEnd(ok(q) ? q : std::vector<double>{});
    result.end = q;
    result.t = t;
    result.trajectory.push_back(q);
    return result;
}

} // namespace

DriveResult drive(const PreciseMap& map, const DriveRequest& request, const DriveOptions& options) {
    std::vector<detail::DriveDofRange> ranges;
    for (const Dof& d : map.dofs())
        ranges.push_back({d.fullName, d.lo, d.hi, wraps(d)});
    const DriveRequest r = detail::checkedDriveRequest(request, ranges);
    detail::LocalTape& local = localTape(map);
    // A start where the last drive on this map ended was checked there (potential ≥ −tolerance/4,
    // so not prohibited: potential ≤ −tolerance).
    if (r.from != local.lastEnd() && map.classify(r.from) == Classification::Prohibited)
        throw DriveInputError("--from: the start configuration is prohibited");
    return Driver(map, r, options, local).run();
}

} // namespace orienteer::mapmakers
