#include "drive_request.hpp"

#include "orienteer/mapmakers/periodic.hpp"

#include <cmath>

namespace orienteer::mapmakers::detail {

DriveRequest checkedDriveRequest(const DriveRequest& request,
                                 const std::vector<DriveDofRange>& dofs) {
    if (request.from.size() != dofs.size() || request.roles.size() != dofs.size() ||
        request.target.size() != dofs.size())
        throw DriveInputError("drive: the request has not one value per DOF of the map (" +
                              std::to_string(dofs.size()) + ")");
    DriveRequest r = request;
    for (std::size_t k = 0; k < dofs.size(); ++k) {
        const DriveDofRange& d = dofs[k];
        auto inRange = [&d](double v) { return std::isfinite(v) && v >= d.lo && v <= d.hi; };
        if (d.wraps) r.from[k] = wrapTurn(r.from[k], d.lo, d.hi);
        if (!inRange(r.from[k]))
            throw DriveInputError("start: " + d.name + " is outside its range");
        if (r.roles[k] != DriveRole::Driven) continue;
        if (d.wraps) r.target[k] = wrapTurn(r.target[k], d.lo, d.hi);
        if (!inRange(r.target[k]))
            throw DriveInputError("--drive: " + d.name + "=" + std::to_string(request.target[k]) +
                                  " is outside its range [" + std::to_string(d.lo) + ", " +
                                  std::to_string(d.hi) + "]");
    }
    return r;
}

} // namespace orienteer::mapmakers::detail
