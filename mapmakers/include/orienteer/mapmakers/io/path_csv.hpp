#pragma once
// A planned path as CSV (docs/cspace.md "cspace plan", the `-o PATH.csv` file): a header row of
// the DOFs' full names, then one row a waypoint, values in C-space order at full precision
// (17 significant digits, so a path read back is the path written).
#include "orienteer/mapmakers/scene/scene.hpp"

#include <string>
#include <vector>

namespace orienteer::mapmakers {

/// The CSV text of `path`; every waypoint must have dofs.size() values
/// (std::invalid_argument otherwise).
std::string pathCsv(const std::vector<Dof>& dofs, const std::vector<std::vector<double>>& path);

} // namespace orienteer::mapmakers
