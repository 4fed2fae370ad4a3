#pragma once
// Where a straight step first enters a map's *prohibited* region, not merely its contact
// region. CSpaceMap::trace reports the first non-safe point, so from a configuration in contact
// it answers t = 0 whichever way the step goes; act solid (ConfigurationModel) needs this trace
// to let the bodies slide along a contact or leave it, and still stop them before they enter.
//
// Exact for precise maps (thesis ch. 6): the kernel first hit (§9.6.1) of the obstacle raised
// by twice the contact tolerance, whose non-AIR points are those of potential ≤ −tolerance,
// i.e. the prohibited ones (boundary included).
//
// Not for the omnimodel cell trees (ch. 5): their contact cells are an unknown layer, not a
// tolerance-thin skin — a wall thinner than a workspace cell is contact cells through and
// through, never prohibited — so "slide until prohibited" would let the bodies through it.
// ConfigurationModel treats them (and any other map) by probing either side of the start.
#include "orienteer/mapmakers/cspace_map.hpp"

#include <functional>
#include <memory>
#include <span>

namespace orienteer::ui {

/// (from, to) → first point of the segment in the prohibited region (t = 1, Safe when none;
/// otherwise classification Prohibited, or Contact on its boundary).
using ProhibitedTrace =
    std::function<mapmakers::TraceResult(std::span<const double>, std::span<const double>)>;

/// The trace for `map`, sharing its data; an empty function for a kind of map it does not know.
ProhibitedTrace prohibitedTrace(std::shared_ptr<const mapmakers::CSpaceMap> map);

} // namespace orienteer::ui
