#pragma once
// The drive of thesis §9.6.1 over an approximate map, a cell tree (ch. 5; docs/cspace.md "cspace
// drive"): approximate where the drive over a precise map (drive.hpp) is exact. Contact and
// prohibited cells are the obstacle (conservative: no state of the drive is in a non-safe cell,
// and no stretch crosses one). Driven DOFs move linearly; each straight stretch runs to the first
// non-safe cell by the tree's exact trace. At a blocking cell the constraint normal is estimated
// from the cells around the hit point (the centroid of the safe volume less that of the non-safe,
// within a box a few of the finest cells wide: smoothed, so a staircase of cells along a slope
// reads as the slope), and the remaining motion is projected onto its tangent over the free and
// driven DOFs as drive.hpp does (free DOFs change as little as they must). The drive jams where
// no such motion exists, or where the cells let no stretch advance.
#include "orienteer/mapmakers/motion/drive.hpp"

#include <string>
#include <vector>

namespace orienteer::mapmakers {

class CellTree;

/// The finest cell side of `map` in each DOF (its range where it is never divided).
std::vector<double> finestCellSides(const CellTree& map);

/// The C-space depth of `map`'s finest cells (the most halvings of a DOF's range).
int cellDepth(const CellTree& map);

/// What a drive over `map` can claim, one line without a newline (`cspace drive` prints it as a
/// `note:`; the application's Drive dock shows it).
std::string cellDriveNote(const CellTree& map);

/// Drives `request` over `map`. Events, end, jam and trajectory as drive() over a precise map;
/// an event's state is the last safe one before the blocking cell (not touching: within one cell
/// of the contact), its `dofs` those of the estimated normal. Throws DriveInputError as drive()
/// does, and for a start that is not in a safe cell.
DriveResult drive(const CellTree& map, const DriveRequest& request,
                  const DriveOptions& options = {});

} // namespace orienteer::mapmakers
