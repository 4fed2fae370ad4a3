#pragma once
// Planar polygon helpers for 2-D scenes (points are 3-vectors with z = 0).
#include <Eigen/Core>

#include <string>
#include <vector>

namespace orienteer::mapmakers {

/// Twice the signed area (positive for counter-clockwise).
double signedArea2(const std::vector<Eigen::Vector3d>& polygon);

/// "" when `polygon` is a simple polygon of non-zero area; otherwise why not (repeated vertex,
/// edges i and j cross, collinear, ...).
std::string simplePolygonProblem(const std::vector<Eigen::Vector3d>& polygon);

/// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
std::vector<Eigen::Vector3d> convexHull2d(std::vector<Eigen::Vector3d> points);

/// A simple polygon (either winding) as convex pieces, each counter-clockwise without collinear
/// vertices: ear clipping, then Hertel–Mehlhorn removal of inessential diagonals (at most 4× the
/// optimal number of pieces).
std::vector<std::vector<Eigen::Vector3d>>
convexDecomposition(const std::vector<Eigen::Vector3d>& polygon);

} // namespace orienteer::mapmakers
