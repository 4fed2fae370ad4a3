#pragma once
// Simple polygons as convex cells for the ground-truth checker: ear clipping, then merging
// triangles across diagonals while the union stays convex (Hertel–Mehlhorn), so a body has few
// cells. Written for the checker alone; the mapmakers' own decomposition is not used.
#include <Eigen/Core>

#include <array>
#include <vector>

namespace orienteer::mapmakers::truth {

/// Twice the signed area of a polygon in the plane z = 0 (positive when counter-clockwise).
double signedArea2(const std::vector<Eigen::Vector3d>& polygon);

/// The triangles of a simple polygon (either winding) as index triples into `polygon`, each
/// counter-clockwise; a straight corner (collinear with its neighbours to rounding) yields none.
/// Their union is the polygon and their interiors are disjoint. Throws std::invalid_argument when
/// the polygon is not simple enough to have an ear.
std::vector<std::array<int, 3>> earClip(const std::vector<Eigen::Vector3d>& polygon);

/// Convex pieces of a simple polygon as counter-clockwise index rings into `polygon`: the
/// triangles of earClip() merged across shared diagonals wherever the merged ring stays convex.
std::vector<std::vector<int>> convexPolygonPieces(const std::vector<Eigen::Vector3d>& polygon);

} // namespace orienteer::mapmakers::truth
