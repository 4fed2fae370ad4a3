#pragma once
// The second opinion on ground truth: the interference test built on the mapmakers' own convex
// pieces (scene/convex_pieces.hpp), poses and pair list (scene/pose.hpp). It calls an overlap
// prohibited only when both of FCL's GJK solvers report it. InterferenceChecker, with geometry of
// its own, is the ground truth; tests compare the two (truth_agreement_test.cpp).
//
// Thread safety as for InterferenceChecker: const queries on data built in the constructor.
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"
#include "orienteer/mapmakers/truth/check_report.hpp"

#include <memory>

namespace orienteer::mapmakers {

class PieceInterferenceChecker {
  public:
    /// `tolerance` ≤ 0 selects the default 1e-9 · Scene::size(). Throws CheckerError.
    explicit PieceInterferenceChecker(const Scene& scene, double tolerance = 0);
    ~PieceInterferenceChecker();
    PieceInterferenceChecker(PieceInterferenceChecker&&) noexcept;
    PieceInterferenceChecker& operator=(PieceInterferenceChecker&&) noexcept;

    /// As InterferenceChecker::classify, on the mapmakers' pieces.
    Classification classify(const Configuration& q) const;
    CheckReport check(const Configuration& q) const;
    double tolerance() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace orienteer::mapmakers
