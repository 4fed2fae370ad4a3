#pragma once
// The face planes of a cell across which its neighbours lie, in one DOF, seams included
// (docs/scene-format.md "Periodic DOFs"; thesis §9.6.2: planning over the cells of a global map).
// Shared by CellGraph (a cell tree's leaves) and PreciseDivision (the planner's interval
// division), so that both glue the same faces in the same order. Private to motion/.
#include "orienteer/mapmakers/periodic.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <cmath>
#include <numbers>

namespace orienteer::mapmakers::detail {

/// For a cell spanning [lk, hk] in DOF d, calls across(myValue, planeAt, accept) once per face
/// plane: myValue is where the cell's face is, planeAt where the neighbour's lies (the same
/// value, or the glued one a turn away), accept(bl, bh) whether a cell spanning [bl, bh] in d
/// has its face there.
template <class Across> void forEachGluedFace(const Dof& d, double lk, double hk, Across across) {
    constexpr double kTurn = 2 * std::numbers::pi;
    // Ordinary faces: the neighbour's opposite face lies on the same split plane.
    if (lk > d.lo) across(lk, lk, [lk](double, double bh) { return bh == lk; });
    if (hk < d.hi) across(hk, hk, [hk](double bl, double) { return bl == hk; });
    if (!wraps(d)) return;
    if (std::abs((d.hi - d.lo) - kTurn) <= 1e-9 * kTurn) {
        // One turn (to rounding): the two end faces are one plane of configurations.
        if (lk == d.lo) across(lk, d.hi, [&d](double, double bh) { return bh == d.hi; });
        if (hk == d.hi) across(hk, d.lo, [&d](double bl, double) { return bl == d.lo; });
        return;
    }
    // Longer than a turn: the lo face is glued to the plane lo + 2π, the hi face to hi − 2π,
    // both inside the range; a cell may hold the plane or touch the end face.
    const double up = d.lo + kTurn, down = d.hi - kTurn;
    auto holds = [](double at) {
        return [at](double bl, double bh) { return bl <= at && at <= bh; };
    };
    if (lk == d.lo) across(lk, up, holds(up));
    if (lk <= up && up <= hk) across(up, d.lo, [&d](double bl, double) { return bl == d.lo; });
    if (hk == d.hi) across(hk, down, holds(down));
    if (lk <= down && down <= hk)
        across(down, d.hi, [&d](double, double bh) { return bh == d.hi; });
}

} // namespace orienteer::mapmakers::detail
