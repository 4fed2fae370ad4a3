#pragma once
// The omnimodel of thesis §5.2–5.3: one model over the workspace dimensions plus one dimension
// per DOF, holding every interaction that occurs as the bodies exercise their DOFs.
//
// Membership invariant: a point (p, q) of the omnimodel box is SOLID in examined() exactly when
// the world point p lies inside two bodies of one collision pair (docs/scene-format.md
// "Collisions") posed at configuration q (pose.hpp), so projecting examined() along the workspace
// dimensions gives the C-space obstacles (§5.2, Figure 5.1 (d)).
//
// Sweeps (kernel/sweep.hpp): a nomad's body set is swept by its rotate DOFs first (§5.3.2: the
// rotation is about the body's reference point), then by its translate DOFs; a manipulator link
// is swept outward along the frame chain of docs/scene-format.md "Manipulators" (thesis ch. 8):
// joint i, then the fixed offset next_(i-1), joint i-1, ... joint 0, base. A planar link with two
// or more revolute joints (and no prismatic one) on its chain is written in closed form instead,
// B(R(−Σq)(p − o_i(q))): the same set, but interval evaluation wraps the box once, not per joint.
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/set.hpp"

#include <string>
#include <vector>

namespace orienteer::mapmakers {

/// One C-space dimension of the omnimodel.
struct OmniDof {
    std::string name; ///< full DOF name ("slider.x"); the dimension is Dimension::named(name)
    kernel::Dimension dim;
    DofType type = DofType::Translate;
    double lo = 0, hi = 0;
    bool periodic = false; ///< Dof::periodic (the cell tree's classify wraps it)
};

class Omnimodel {
  public:
    /// Builds the omnimodel of a scene (every nomad and manipulator, every collision pair
    /// (docs/scene-format.md "Collisions")). The workspace box is the scene's, grown to contain
    /// every moving body at every configuration when two moving bodies can collide (they may meet
    /// outside the scene box; obstacles are clipped to it).
    static Omnimodel fromScene(const Scene& scene);

    /// An omnimodel from its parts (tests, hand-built cases). `examined` must depend only on
    /// `workspace` and the DOF dimensions.
    Omnimodel(std::vector<kernel::Dimension> workspace, kernel::Box workspaceBox,
              std::vector<OmniDof> dofs, kernel::Set examined);

    const std::vector<kernel::Dimension>& workspaceDims() const { return workspace_; }
    const kernel::Box& workspaceBox() const { return workspaceBox_; }
    const std::vector<OmniDof>& dofs() const { return dofs_; }
    /// The C-space box (DOF dimensions only).
    kernel::Box cspaceBox() const;
    /// The whole omnimodel box (workspace × C-space).
    kernel::Box box() const;
    /// Union over the collision pairs of the intersection of the two swept bodies.
    const kernel::Set& examined() const { return examined_; }

  private:
    std::vector<kernel::Dimension> workspace_;
    kernel::Box workspaceBox_;
    std::vector<OmniDof> dofs_;
    kernel::Set examined_;
};

/// The swept set of one moving body over the world dimensions "x", "y"(, "z") and the
/// dimensions of its DOFs (named by full DOF name).
kernel::Set sweptMovingSet(const Scene& scene, const MovingRef& ref);

} // namespace orienteer::mapmakers
