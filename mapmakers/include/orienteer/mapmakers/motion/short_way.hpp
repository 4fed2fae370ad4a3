#pragma once
// Straight segments in a C-space with periodic rotate DOFs (docs/scene-format.md "Periodic
// DOFs"; docs/cspace.md "cspace plan"). A segment between two configurations a and b moves
// every DOF linearly by its difference; for a periodic DOF that difference is taken the short
// way round, b − a reduced modulo 2π into [−π, π] (when both ways are exactly equally long, the
// direct one). Such a segment may leave the DOF's range at one end and come back at the other:
// shortWayPieces splits it there into sub-segments that each lie inside the C-space box, which
// is what a map can trace.
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <span>
#include <vector>

namespace orienteer::mapmakers {

/// One DOF as motion sees it: its range, and whether it wraps round.
struct MotionDof {
    double lo = 0, hi = 0;
    bool periodic = false; ///< a rotate DOF whose range spans at least a full turn
};

/// The motion view of a map's DOFs. A DOF is periodic when its file says so, or when it is a
/// rotate DOF spanning a full turn (hi − lo ≥ 2π): maps made before DOF files recorded the flag
/// still wrap where the scene meant them to. The one place the planner decides periodicity.
std::vector<MotionDof> motionDofs(const std::vector<Dof>& dofs);

/// b − a, for a periodic DOF reduced modulo 2π into [−π, π].
double shortWayDelta(const MotionDof& dof, double a, double b);
/// v moved by whole turns into [lo, hi] (periodic DOFs; others unchanged).
double wrapInto(const MotionDof& dof, double v);
/// Euclidean length of the short-way segment, in DOF units (radians and scene units mixed).
double shortWayDistance(std::span<const MotionDof> dofs, std::span<const double> a,
                        std::span<const double> b);

/// A piece of a short-way segment inside the C-space box: parameters [t0, t1] of the whole.
struct SegmentPiece {
    std::vector<double> from, to;
    double t0 = 0, t1 = 1;
};
/// The short-way segment a → b (both inside the box) cut where it crosses a periodic DOF's
/// seam: on the cut a piece ends at one end of the range and the next starts at the value a
/// whole turn away. A segment that crosses no seam is one piece, a → b.
std::vector<SegmentPiece> shortWayPieces(std::span<const MotionDof> dofs, std::span<const double> a,
                                         std::span<const double> b);

/// The map's trace of the short-way segment a → b, piece by piece: the first non-safe point
/// as a parameter of the whole segment, or t = 1 safe.
TraceResult traceShortWay(const CSpaceMap& map, std::span<const MotionDof> dofs,
                          std::span<const double> a, std::span<const double> b);

/// The point a + t·(short-way difference), wrapped into the box.
std::vector<double> shortWayPoint(std::span<const MotionDof> dofs, std::span<const double> a,
                                  std::span<const double> b, double t);

} // namespace orienteer::mapmakers
