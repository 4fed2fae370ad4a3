#pragma once
// Ground truth (SPEC §1 "Collisions", §3 `cspace check`): poses every body at a configuration
// and tests the SPEC pairs with FCL, independently of the kernel. 2-D bodies become prisms
// extruded over the same z interval, so 2-D overlap ⇔ prism overlap.
//
// Thread safety: classify() and the other queries are const and touch no shared mutable state
// (every FCL object is built once in the constructor and only read), so one checker may be used
// from many threads at once.
#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

/// The scene has geometry the checker cannot represent (e.g. a difference with a curved shape).
class CheckerError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct PairReport {
    std::string a, b; ///< body names ("slider", "arm.l1", obstacle "block")
    Classification classification = Classification::Safe;
    double distance = 0;    ///< separation (≥ 0) when safe/contact
    double penetration = 0; ///< penetration depth (≥ 0) when overlapping
};

struct CheckReport {
    Classification classification = Classification::Safe;
    /// The pair that decided it: the deepest overlap if prohibited, else a touching pair, else
    /// the closest pair (empty names when the scene has no pairs).
    PairReport worst;
    std::vector<PairReport> colliding; ///< every non-safe pair
};

class InterferenceChecker {
  public:
    /// `tolerance` ≤ 0 selects the default 1e-9 · Scene::size(). Throws CheckerError.
    explicit InterferenceChecker(const Scene& scene, double tolerance = 0);
    ~InterferenceChecker();
    InterferenceChecker(InterferenceChecker&&) noexcept;
    InterferenceChecker& operator=(InterferenceChecker&&) noexcept;

    /// Prohibited: the interiors of some pair overlap by more than the tolerance (the overlap
    /// contains a ball of that diameter; tested by GJK on the pieces eroded by tolerance/2, so
    /// no EPA); contact: some pair is within the tolerance of touching (GJK distance); safe
    /// otherwise. q must have
    /// Scene::dimension() values.
    Classification classify(const Configuration& q) const;
    /// classify() plus which pairs and how far.
    CheckReport check(const Configuration& q) const;
    double tolerance() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace orienteer::mapmakers
