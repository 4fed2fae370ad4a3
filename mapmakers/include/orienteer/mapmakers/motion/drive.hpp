#pragma once
// Mechanism behaviour (thesis §9.6.1, Figure 9.2): drive some DOFs linearly toward target values
// and let others comply with contact, quasi-static and frictionless, over a precise map
// (docs/cspace.md "cspace drive"). Each DOF is driven, free or fixed. While no constraint is
// active the driven DOFs move and nothing else does; at a contact the motion is projected onto
// the tangent cone of the active constraints, the free DOFs changing as little as they must
// (least Euclidean change in DOF units: scene units and radians). Motion advances by the map's
// exact first hit along each straight stretch to the next event, never by fixed steps; only where
// an active constraint curves (a rotation) is a stretch shortened so that its chord stays within
// DriveOptions::curveTolerance of the curved surface, and then put back on it; a stretch along
// one curved constraint proven by interval arithmetic to be alone near it is not held to that.
#include "orienteer/mapmakers/scene/scene.hpp"

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

class PreciseMap;

enum class DriveRole { Fixed, Driven, Free };

/// Bad input to drive(), naming the DOF and what was expected.
class DriveInputError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

struct DriveRequest {
    std::vector<double> from;     ///< the start configuration (not prohibited)
    std::vector<DriveRole> roles; ///< one per DOF
    std::vector<double> target;   ///< per DOF; read for driven DOFs only
};

struct DriveOptions {
    /// Greatest depth (in potential units, scene units) a chord across a curved contact surface
    /// may dip below it; ≤ 0 selects 1000 × the map's tolerance.
    double curveTolerance = 0;
    /// Upper bound on straight stretches (a guard against a mechanism that never settles).
    std::size_t maxSteps = 2000000;
    const std::atomic<bool>* cancel = nullptr; ///< polled each stretch; throws kernel::Cancelled
};

/// A contact begins: at drive parameter t (driven DOFs at from + t (target − from)) the motion
/// met a constraint not active before.
struct DriveEvent {
    double t = 0;
    std::vector<double> q;
    /// DOFs the new constraint depends on (its normal's non-zero components): the moving bodies
    /// in contact, for naming them without the scene.
    std::vector<std::size_t> dofs;
    /// Where the stretch that met the constraint began (for telling which bodies began to
    /// touch: those touching at q and not at `from`).
    std::vector<double> from;
    /// The new constraint involves exactly the DOFs of one that was already active: the same
    /// moving bodies, still touching (a stretch's chord meeting a curved contact again, or a
    /// second face of what they already touch). Not a new contact of a pair of bodies.
    bool continuing = false;
};

struct DriveResult {
    std::vector<DriveEvent> events;
    std::vector<double> end; ///< the last configuration (periodic values wrapped)
    bool jammed = false;
    double t = 1; ///< 1 when reached; where it jammed (or stopped at maxSteps) otherwise
    /// Every configuration where the motion changed direction, from first to end (for drawing
    /// the trajectory).
    std::vector<std::vector<double>> trajectory;
    std::size_t steps = 0; ///< straight stretches traced
};

/// Drives `request` over `map`. Throws DriveInputError for sizes that do not match, a driven
/// target outside its DOF's range (a periodic one wraps), or a start that is prohibited.
DriveResult drive(const PreciseMap& map, const DriveRequest& request,
                  const DriveOptions& options = {});

} // namespace orienteer::mapmakers
