#pragma once
// Periodic rotate DOFs (docs/scene-format.md "Periodic DOFs"): a rotate DOF whose range spans a
// full turn wraps round. Its values are taken modulo 2π, and a straight segment between two
// configurations turns it the short way round, across the seam (the range's ends, one and the
// same orientation) when that is shorter.
//
// Every map answers for configurations inside its DOF ranges; what here is shared by every map
// kind is the step from the wrapping world to that one: wrapping a value into its range, the
// short-way segment, and splitting that segment at the seams into in-range pieces whose trace
// results are read back as parameters of the whole segment (traceShortWay).
//
// The short way: for a periodic DOF the segment from a to b moves by b − a when
// |b − a| ≤ π (a tie stays on the straight way), else by b − a ∓ 2π, so it leaves the range
// through one end and comes back through the other. Non-periodic DOFs move by b − a, as ever.
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <numbers>
#include <span>
#include <vector>

namespace orienteer::mapmakers {

inline constexpr double kFullTurn = 2 * std::numbers::pi;

/// The default rule of docs/scene-format.md: a rotate DOF whose range spans a full turn
/// (hi − lo ≥ 2π) is periodic unless the file says otherwise.
bool spansFullTurn(DofType type, double lo, double hi);

/// Whether the DOF wraps: Dof::periodic, and its range still spans a full turn. (A program that
/// narrows a periodic DOF's range, to map a window of the C-space, leaves an interval with two
/// ends; every function here, every map and the map files go by this, not the bare flag.)
bool wraps(const Dof& dof);

/// v itself when it lies in [lo, hi]; otherwise lo + (v − lo) mod 2π, which lies in
/// [lo, lo + 2π) ⊆ [lo, hi] (the range spans a full turn). For a periodic DOF's range only.
double wrapTurn(double v, double lo, double hi);

/// wrapTurn for a DOF that wraps(), v unchanged for any other.
double wrapValue(const Dof& dof, double v);

/// Every periodic value of q wrapped into its range (q.size() must be dofs.size()).
void wrapConfiguration(std::span<const Dof> dofs, std::span<double> q);

/// The end of the short-way segment from `from` to `to` as one straight line from `from`: `to`
/// itself in every non-periodic DOF and where the straight way is the short one; to ± 2π (outside
/// the range) where the short way crosses the seam. `from` is expected wrapped.
std::vector<double> shortWayEnd(std::span<const Dof> dofs, std::span<const double> from,
                                std::span<const double> to);

/// The point at parameter t of the short-way segment (wrapped into the ranges): from at t = 0,
/// to (wrapped) at t = 1.
std::vector<double> shortWayPoint(std::span<const Dof> dofs, std::span<const double> from,
                                  std::span<const double> to, double t);

/// Euclidean length of the short-way segment (radians and scene units alike, as the DOF values).
double shortWayLength(std::span<const Dof> dofs, std::span<const double> from,
                      std::span<const double> to);

/// One piece of a short-way segment between two seam crossings: the parameters [t0, t1] of the
/// whole segment it covers, and its ends, every value inside its DOF range (a periodic DOF that
/// has crossed its seam reads on the far side: hi just before the crossing, lo just after).
struct SegmentPiece {
    double t0 = 0, t1 = 1;
    std::vector<double> from, to;
};

/// The short-way segment from `from` to `to` (periodic values of both wrapped first) cut at
/// every seam it crosses, pieces in order, none of zero length unless the whole segment is a
/// point. Without a crossing: one piece {0, 1, from, to}, the ends exactly as given (wrapped),
/// except that a segment ending on the seam from the far side ends at that side's end (lo and
/// hi of a 2π range are one orientation). A non-periodic value outside its range is passed
/// through, for the map to refuse.
std::vector<SegmentPiece> splitAtSeams(std::span<const Dof> dofs, std::span<const double> from,
                                       std::span<const double> to);

/// CSpaceMap::trace along the short-way segment: each piece of splitAtSeams traced in order, the
/// first non-safe answer's t read back as the whole segment's parameter t0 + t (t1 − t0).
/// `dofs` are the map's DOFs (the scene's, or a map file's header). std::invalid_argument when
/// the sizes differ from dofs.size().
TraceResult traceShortWay(const CSpaceMap& map, std::span<const Dof> dofs,
                          std::span<const double> from, std::span<const double> to);

/// The same with CSpaceMap::traceProhibited (act solid sliding along a contact).
TraceResult traceProhibitedShortWay(const CSpaceMap& map, std::span<const Dof> dofs,
                                    std::span<const double> from, std::span<const double> to);

} // namespace orienteer::mapmakers
