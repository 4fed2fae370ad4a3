#pragma once
// Ground truth (docs/scene-format.md "Collisions", `cspace check`): poses every body at a
// configuration and tests every pair that may collide with FCL, independently of the kernel and
// of the mapmakers. Its geometry is its own: each body decomposed into convex cells from the
// scene's shapes (truth/convex_cell.hpp, src/truth/body_cells.*), its own poses and pair list
// (src/truth/body_poses.*). 2-D cells become prisms over one z interval, so 2-D overlap ⇔ prism
// overlap. PieceInterferenceChecker is the second opinion built on the mapmakers' pieces.
//
// Thread safety: classify() and the other queries are const; every FCL object is built once in
// the constructor and only read, and the disagreement total is atomic, so one checker may be
// used from many threads at once.
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"
#include "orienteer/mapmakers/truth/check_report.hpp"

#include <cstddef>
#include <memory>

namespace orienteer::mapmakers {

class InterferenceChecker {
  public:
    /// `tolerance` ≤ 0 selects the default 1e-9 · Scene::size(). Throws CheckerError.
    explicit InterferenceChecker(const Scene& scene, double tolerance = 0);
    ~InterferenceChecker();
    InterferenceChecker(InterferenceChecker&&) noexcept;
    InterferenceChecker& operator=(InterferenceChecker&&) noexcept;

    /// Prohibited: the interiors of some pair overlap by more than the tolerance (the overlap
    /// contains a ball of that diameter: the cells eroded by tolerance/2 meet); contact: some
    /// pair is within the tolerance of touching (GJK distance); safe otherwise. Whether eroded
    /// cells meet is asked of both of FCL's GJK solvers (libccd and FCL's own); where they
    /// disagree the separating-axis theorem on the two cells decides (never "no collision" by
    /// default), and the disagreement is counted. q must have Scene::dimension() values.
    Classification classify(const Configuration& q) const;
    /// classify() plus which pairs and how far.
    CheckReport check(const Configuration& q) const;
    double tolerance() const;
    /// Cell pairs on which the two GJK solvers disagreed, over every classify() and check() so
    /// far.
    std::size_t solverDisagreements() const;
    /// 3-D meshes: pairs found overlapping only because one solid holds the other while their
    /// surfaces do not cross (FCL's surface test alone misses these), over every query so far.
    std::size_t containmentsFound() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace orienteer::mapmakers
