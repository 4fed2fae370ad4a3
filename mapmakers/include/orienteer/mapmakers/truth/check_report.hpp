#pragma once
// What the ground-truth interference checkers (InterferenceChecker, PieceInterferenceChecker)
// report about one configuration.
#include "orienteer/mapmakers/classification.hpp"

#include <cstddef>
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
    /// Cell pairs at this configuration where FCL's two GJK solvers disagreed, so the checker's
    /// own exact test decided (InterferenceChecker only).
    std::size_t solverDisagreements = 0;
};

} // namespace orienteer::mapmakers
