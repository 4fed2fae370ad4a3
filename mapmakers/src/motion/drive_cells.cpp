// drive() over a cell tree (see drive_cells.hpp): stretches traced through safe cells, a normal
// estimated from the cells at each blocking cell, the least change of the free DOFs.
// Invariant: every state kept is in a safe cell (classify says Safe).
#include "orienteer/mapmakers/motion/drive_cells.hpp"

#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/periodic.hpp"

#include "orienteer/kernel/cancelled.hpp"

#include "drive_request.hpp"
#include "least_change.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

namespace orienteer::mapmakers {

namespace {

using Kind = CellTree::Kind;
using Vec = std::vector<double>;

/// Half-width of the box the normal is estimated over, in finest cells of each DOF.
constexpr double kReach = 3;
/// A normal component below this fraction of the normal's size is smoothing noise (a flat wall
/// of cells must not read as a steep slope that sends the free DOFs far along it).
constexpr double kNoise = 0.05;
/// Sliding, a stretch goes at most this many finest cells before the normal is estimated again.
constexpr double kSlideCells = 2;

// Calls leaf(node, lo, hi) for every leaf of the tree whose cell [lo, hi] meets the box
// [boxLo, boxHi] (closed: a cell touching the box counts).
template <class Leaf>
void forLeavesMeeting(const CellTree& tree, const Vec& boxLo, const Vec& boxHi, Leaf&& leaf) {
    const auto& dofs = tree.dofs();
    const std::size_t n = dofs.size();
    Vec lo(n), hi(n);
    for (std::size_t k = 0; k < n; ++k)
        lo[k] = dofs[k].lo, hi[k] = dofs[k].hi;
    const auto& nodes = tree.nodes();
    auto visit = [&](auto&& self, std::size_t i) -> void {
        for (std::size_t k = 0; k < n; ++k)
            if (hi[k] < boxLo[k] || lo[k] > boxHi[k]) return;
        const CellTree::Node& node = nodes[i];
        if (node.kind != Kind::Split) {
            leaf(node, lo, hi);
            return;
        }
        const double a = lo[node.dof], b = hi[node.dof];
        hi[node.dof] = node.at;
        self(self, i + 1);
        hi[node.dof] = b;
        lo[node.dof] = node.at;
        self(self, node.upper);
        lo[node.dof] = a;
    };
    visit(visit, 0);
}

class CellDriver {
  public:
    CellDriver(const CellTree& tree, const DriveRequest& request, const DriveOptions& options)
        : tree_(tree), dofs_(tree.dofs()), n_(dofs_.size()), request_(request), options_(options),
          fine_(finestCellSides(tree)) {
        rate_.assign(n_, 0.0);
        for (std::size_t k = 0; k < n_; ++k) {
            if (request.roles[k] == DriveRole::Free) {
                free_.push_back(k);
                freeRanges_.push_back({dofs_[k].lo, dofs_[k].hi, dofs_[k].periodic});
            }
            if (request.roles[k] != DriveRole::Driven) continue;
            double d = request.target[k] - request.from[k];
            // A periodic DOF is driven the short way round.
            if (dofs_[k].periodic) d = std::remainder(d, kFullTurn);
            rate_[k] = d;
        }
    }

    DriveResult run();

  private:
    bool safe(const Vec& q) const { return tree_.classify(q) == Classification::Safe; }
    Vec along(const Vec& q, const Vec& v, double s) const {
        Vec out(n_);
        for (std::size_t k = 0; k < n_; ++k)
            out[k] = std::clamp(q[k] + s * v[k], dofs_[k].lo, dofs_[k].hi);
        return out;
    }
    std::optional<Vec> normalAt(const Vec& p, double reach = kReach) const;
    std::optional<Vec> motion(const std::vector<Vec>& active, const Vec& q) const;
    double stretchLimit(const Vec& q, const Vec& v, double s) const;
    /// The parameter of the stretch's last safe point before `h` (q, at 0, is safe).
    double backOff(const Vec& q, const Vec& v, double s, double h) const;
    /// The length of s·v in finest cells (the largest over the DOFs).
    double cells(const Vec& v, double s) const {
        double c = 0;
        for (std::size_t k = 0; k < n_; ++k)
            if (fine_[k] > 0) c = std::max(c, std::abs(s * v[k]) / fine_[k]);
        return c;
    }

    const CellTree& tree_;
    const std::vector<CellTree::DofRange>& dofs_;
    std::size_t n_;
    const DriveRequest& request_;
    DriveOptions options_;
    Vec fine_;
    Vec rate_;
    std::vector<std::size_t> free_;
    std::vector<detail::FreeRange> freeRanges_; ///< free_'s ranges
};

// The centroid of the safe volume less that of the non-safe within the box p ± kReach finest
// cells, each leaf clipped to the box; none when the box holds no non-safe cell. For a plane
// through p the difference points along the plane's normal in box-scaled coordinates, so each
// component is divided by the box's half-width squared to give the normal in DOF units.
std::optional<Vec> CellDriver::normalAt(const Vec& p, double reach) const {
    // The box, in pieces: a periodic DOF's part past an end of its range is the other end's
    // (docs/scene-format.md "Periodic DOFs"), looked up there and shifted back by a turn; any
    // other DOF's box is clipped to its range.
    struct Piece {
        Vec lo, hi, shift;
    };
    Vec half(n_);
    std::vector<Piece> pieces(1, Piece{Vec(n_), Vec(n_), Vec(n_, 0.0)});
    for (std::size_t k = 0; k < n_; ++k) {
        half[k] = reach * fine_[k];
        const double lo = p[k] - half[k], hi = p[k] + half[k];
        const double a = dofs_[k].lo, b = dofs_[k].hi, turn = b - a;
        const bool wraps = dofs_[k].periodic && 2 * half[k] < turn;
        for (Piece& piece : pieces)
            piece.lo[k] = std::max(a, lo), piece.hi[k] = std::min(b, hi);
        if (!wraps || (lo >= a && hi <= b)) continue;
        const std::size_t count = pieces.size();
        for (std::size_t i = 0; i < count; ++i) {
            Piece other = pieces[i];
            other.lo[k] = lo < a ? lo + turn : a;
            other.hi[k] = lo < a ? b : hi - turn;
            other.shift[k] = lo < a ? -turn : turn;
            pieces.push_back(std::move(other));
        }
    }
    Vec sumSafe(n_, 0.0), sumBlocked(n_, 0.0);
    double volSafe = 0, volBlocked = 0;
    for (const Piece& piece : pieces) {
        const Vec &lo = piece.lo, &hi = piece.hi;
        forLeavesMeeting(
            tree_, lo, hi, [&](const CellTree::Node& node, const Vec& cellLo, const Vec& cellHi) {
                // Volume in units of the box (any fixed scale does: only centroids are used).
                double vol = 1;
                Vec centre(n_);
                for (std::size_t k = 0; k < n_; ++k) {
                    const double a = std::max(lo[k], cellLo[k]), b = std::min(hi[k], cellHi[k]);
                    if (half[k] > 0) vol *= (b - a) / (2 * half[k]);
                    centre[k] = 0.5 * (a + b) + piece.shift[k];
                }
                if (vol <= 0) return;
                const bool blocked = node.kind != Kind::Safe;
                Vec& sum = blocked ? sumBlocked : sumSafe;
                for (std::size_t k = 0; k < n_; ++k)
                    sum[k] += vol * centre[k];
                (blocked ? volBlocked : volSafe) += vol;
            });
    }
    if (volBlocked <= 0) return std::nullopt;
    Vec normal(n_, 0.0);
    double size = 0;
    for (std::size_t k = 0; k < n_; ++k) {
        if (half[k] <= 0) continue;
        const double safeCentre = volSafe > 0 ? sumSafe[k] / volSafe : p[k];
        normal[k] = (safeCentre - sumBlocked[k] / volBlocked) / (half[k] * half[k]);
        size += normal[k] * normal[k];
    }
    size = std::sqrt(size);
    if (!(size > 0)) return std::nullopt;
    for (double& c : normal)
        c = std::abs(c) < kNoise * size ? 0.0 : c / size;
    return normal;
}

// As drive.cpp's Driver::motion with one cone: the least change x of the free DOFs with
// normal · (rate + x) ≥ 0 for each active normal, a free DOF at an end of its range held there.
std::optional<Vec> CellDriver::motion(const std::vector<Vec>& active, const Vec& q) const {
    const Eigen::Index f = static_cast<Eigen::Index>(free_.size());
    std::vector<std::span<const double>> normals(active.begin(), active.end());
    const auto x = detail::leastFreeChange(normals, rate_, free_, freeRanges_, q);
    if (!x) return std::nullopt;
    Vec v = rate_;
    for (Eigen::Index j = 0; j < f; ++j)
        v[free_[j]] = (*x)(j);
    return v;
}

// To t = 1, and no DOF past an end of its range: a periodic one stops at its seam (and is
// wrapped there before the next stretch), since the tree's trace does not wrap.
double CellDriver::stretchLimit(const Vec& q, const Vec& v, double s) const {
    for (std::size_t k = 0; k < n_; ++k) {
        if (v[k] == 0) continue;
        const auto& d = dofs_[k];
        if (d.periodic || request_.roles[k] == DriveRole::Free)
            s = std::min(s, std::max(0.0, (v[k] > 0 ? d.hi - q[k] : q[k] - d.lo) / std::abs(v[k])));
    }
    return s;
}

double CellDriver::backOff(const Vec& q, const Vec& v, double s, double h) const {
    // A thousandth of a finest cell short of the blocking cell's face, then back to safe.
    const double c = cells(v, s);
    double tau = c > 0 ? std::max(0.0, h - 1e-3 / c) : 0.0;
    if (safe(along(q, v, tau * s))) return tau;
    double lo = 0, hi = tau;
    for (int i = 0; i < 60 && hi - lo > 1e-16; ++i) {
        const double mid = 0.5 * (lo + hi);
        (safe(along(q, v, mid * s)) ? lo : hi) = mid;
    }
    return lo;
}

bool similar(const Vec& a, const Vec& b) {
    double dot = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
        dot += a[k] * b[k];
    return dot > std::cos(std::numbers::pi / 6); // both unit: within 30°
}

// The DOFs a normal involves (its non-zero components).
std::vector<std::size_t> support(const Vec& normal) {
    std::vector<std::size_t> dofs;
    for (std::size_t k = 0; k < normal.size(); ++k)
        if (normal[k] != 0) dofs.push_back(k);
    return dofs;
}

DriveResult CellDriver::run() {
    DriveResult result;
    Vec q = request_.from;
    double t = 0;
    result.trajectory.push_back(q);
    std::vector<Vec> active; // the estimated normals of the contact being slid along
    Vec reference;           // the normal of the last event
    Vec lastVelocity;
    std::size_t stalls = 0;
    while (t < 1) {
        if (options_.cancel && options_.cancel->load()) throw kernel::Cancelled();
        if (++result.steps > options_.maxSteps) break;
        const std::optional<Vec> m = motion(active, q);
        if (!m) {
            result.jammed = true;
            break;
        }
        const Vec& v = *m;
        for (std::size_t k = 0; k < n_; ++k)
            if (dofs_[k].periodic) {
                if (v[k] > 0 && q[k] >= dofs_[k].hi) q[k] = dofs_[k].lo;
                if (v[k] < 0 && q[k] <= dofs_[k].lo) q[k] = dofs_[k].hi;
            }
        double s = stretchLimit(q, v, 1 - t);
        if (!active.empty() && cells(v, s) > kSlideCells) s *= kSlideCells / cells(v, s);
        const Vec q1 = along(q, v, s);
        const double h = tree_.trace(q, q1).t;
        if (lastVelocity != v) result.trajectory.push_back(q);
        lastVelocity = v;
        if (h >= 1) {
            const Vec from = q;
            q = q1;
            t = std::min(1.0, t + s);
            // Sliding: the contact is estimated again where the stretch ended (gone once no
            // non-safe cell is near: a release).
            if (!active.empty()) {
                const auto normal = normalAt(q);
                active = normal ? std::vector<Vec>{*normal} : std::vector<Vec>{};
                // Slid into another face (a corner the box's normal turns through as it nears
                // it, or far round a curved one): an event, continuing when it involves the
                // same DOFs as the contact's last event.
                if (normal && !reference.empty() && !similar(reference, *normal)) {
                    // Its DOFs from the one-cell box, which sees the new face alone.
                    const Vec face = normalAt(q, 1).value_or(*normal);
                    DriveEvent e{t, q, support(face), from};
                    e.continuing = e.dofs == support(reference);
                    result.events.push_back(std::move(e));
                    reference = *normal;
                }
            }
            continue;
        }
        const double tau = backOff(q, v, s, h);
        const Vec next = along(q, v, tau * s);
        std::optional<Vec> normal = normalAt(along(q, v, h * s));
        if (!normal) { // no non-safe cell by the hit: cannot be, but oppose the motion then
            Vec opposed(n_);
            double size = 0;
            for (std::size_t k = 0; k < n_; ++k)
                opposed[k] = -v[k], size += v[k] * v[k];
            for (double& c : opposed)
                c /= std::sqrt(size);
            normal = opposed;
        }
        auto known = [&](const Vec& n) {
            return std::any_of(active.begin(), active.end(),
                               [&](const Vec& a) { return similar(a, n); });
        };
        if (known(*normal)) {
            // A new face met beside the one slid along (a corner) blends into the wide box's
            // normal; a box of one cell about the hit sees it alone.
            const std::optional<Vec> near = normalAt(along(q, v, h * s), 1);
            if (near && !known(*near)) normal = near;
        }
        const bool isNew = !known(*normal);
        std::erase_if(active, [&](const Vec& a) { return similar(a, *normal); });
        active.push_back(*normal);
        if (active.size() > 4) active.erase(active.begin());
        const double advance = tau * s;
        if (isNew) {
            result.events.push_back(DriveEvent{t + advance, next, support(*normal), q});
            reference = *normal;
        }
        t += advance;
        if (cells(v, advance) < 1e-2) {
            // Stalled at a step of the cells' staircase the estimated tangent runs into: lift
            // the free DOFs off it along the normal by up to one finest cell.
            if (++stalls > 16) {
                result.jammed = true;
                q = next;
                break;
            }
            Vec lift(n_, 0.0);
            double size = 0;
            for (std::size_t k : free_)
                size += (*normal)[k] * (*normal)[k];
            if (size > 0) {
                for (std::size_t k : free_)
                    lift[k] = (*normal)[k] / std::sqrt(size) * fine_[k];
                const Vec l1 = along(next, lift, 1);
                const double hl = tree_.trace(next, l1).t;
                q = along(next, lift, hl >= 1 ? 1.0 : backOff(next, lift, 1, hl));
                continue;
            }
        } else {
            stalls = 0;
        }
        q = next;
    }
    if (t >= 1) t = 1;
    if (!result.jammed && t >= 1)
        for (std::size_t k = 0; k < n_; ++k)
            if (request_.roles[k] == DriveRole::Driven) {
                double target = request_.target[k];
                if (dofs_[k].periodic) target = wrapTurn(target, dofs_[k].lo, dofs_[k].hi);
                q[k] = target;
            }
    result.end = q;
    result.t = result.jammed ? t : 1.0;
    result.trajectory.push_back(q);
    return result;
}

} // namespace

std::vector<double> finestCellSides(const CellTree& map) {
    const auto& dofs = map.dofs();
    std::vector<double> side(dofs.size()), lo(dofs.size()), hi(dofs.size());
    for (std::size_t k = 0; k < dofs.size(); ++k) {
        side[k] = dofs[k].hi - dofs[k].lo;
        lo[k] = dofs[k].lo, hi[k] = dofs[k].hi;
    }
    forLeavesMeeting(map, lo, hi, [&](const CellTree::Node&, const Vec& cellLo, const Vec& cellHi) {
        for (std::size_t k = 0; k < dofs.size(); ++k)
            side[k] = std::min(side[k], cellHi[k] - cellLo[k]);
    });
    return side;
}

int cellDepth(const CellTree& map) {
    const auto side = finestCellSides(map);
    int depth = 0;
    for (std::size_t k = 0; k < side.size(); ++k) {
        const double range = map.dofs()[k].hi - map.dofs()[k].lo;
        if (side[k] > 0 && range > 0)
            depth = std::max(depth, static_cast<int>(std::lround(std::log2(range / side[k]))));
    }
    return depth;
}

std::string cellDriveNote(const CellTree& map) {
    std::ostringstream s;
    s << "cell-tree map (" << map.method() << ", depth " << cellDepth(map)
      << "): approximate, within one cell of the contact: every state is in a safe cell, a "
         "slide follows a contact normal estimated from the cells around it";
    if (!map.conservative()) s << "; this method's safe cells are not promises";
    return s.str();
}

DriveResult drive(const CellTree& map, const DriveRequest& request, const DriveOptions& options) {
    std::vector<detail::DriveDofRange> ranges;
    for (const CellTree::DofRange& d : map.dofs())
        ranges.push_back({d.name, d.lo, d.hi, d.periodic});
    const DriveRequest r = detail::checkedDriveRequest(request, ranges);
    switch (map.classify(r.from)) {
    case Classification::Prohibited:
        throw DriveInputError("--from: the start configuration is prohibited");
    case Classification::Contact:
        throw DriveInputError("--from: the start configuration is in a contact cell of the "
                              "cell-tree map; a drive over cells starts in a safe one");
    default:
        break;
    }
    return CellDriver(map, r, options).run();
}

} // namespace orienteer::mapmakers
