#pragma once
// The bodies that begin to touch at each event of a drive (docs/cspace.md "cspace drive"), as
// `cspace drive` prints them and the application's Drive mode logs them: with the scene's
// interference test (the FCL route), each pair touching at the event and not where the stretch
// that met it began; without it, the moving bodies whose DOFs the new constraint involves (a
// fixed obstacle named "obstacle"), and a continuing contact is no event.
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <string>
#include <vector>

namespace orienteer::mapmakers {

class InterferenceChecker;

struct DriveContact {
    double t = 0;  ///< the event's drive parameter
    std::string a; ///< body names (the checker's, e.g. "bar", "arm.l1"; or "obstacle")
    std::string b;
};

/// The body a DOF belongs to: its full name up to the last '.' (docs/scene-format.md
/// "Configuration names").
std::string bodyOfDof(const Dof& dof);

/// One entry per pair of bodies that begins to touch, in event order. `dofScene` gives the DOF
/// names; `truth` (may be null) is the scene's checker.
std::vector<DriveContact> driveContacts(const std::vector<DriveEvent>& events,
                                        const Scene& dofScene, const InterferenceChecker* truth);

} // namespace orienteer::mapmakers
