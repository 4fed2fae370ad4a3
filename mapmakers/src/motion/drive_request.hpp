#pragma once
// A drive request checked against its map's DOFs (docs/cspace.md "drive"), shared by the drive
// over precise maps and the drive over cell-tree maps. Private to motion/.
#include "orienteer/mapmakers/motion/drive.hpp"

#include <string>
#include <vector>

namespace orienteer::mapmakers::detail {

/// One DOF of the map driven over: its full name, range, and whether its values wrap (modulo
/// 2π, periodic.hpp).
struct DriveDofRange {
    std::string name;
    double lo = 0, hi = 0;
    bool wraps = false;
};

/// `request` with its start and its driven targets wrapped into range; DriveInputError for a
/// request without one value per DOF, a start outside a range, or a driven target outside one.
DriveRequest checkedDriveRequest(const DriveRequest& request,
                                 const std::vector<DriveDofRange>& dofs);

} // namespace orienteer::mapmakers::detail
