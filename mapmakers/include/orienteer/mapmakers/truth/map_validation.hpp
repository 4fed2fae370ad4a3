#pragma once
// A map judged by ground truth (SPEC §3 `cspace validate`): N uniformly random configurations in
// the DOF ranges, each classified by the map (classifyBatch) and by the FCL InterferenceChecker
// (independent of the kernel; the checker's queries run on all cores). A disagreement is "near
// contact" when FCL puts the configuration within `band` of contact — its distance (FCL safe /
// contact) or penetration depth (FCL prohibited) is ≤ band — or either side answered contact;
// any other disagreement is wrong.
#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

struct ValidationOptions {
    std::size_t samples = 100000;
    std::uint64_t seed = 1; ///< std::mt19937_64, values drawn configuration by configuration
    double band = 1e-6;
    std::size_t keep = 20; ///< disagreements kept for the report, in sample order
};

struct Disagreement {
    Configuration q;
    Classification map = Classification::Safe, truth = Classification::Safe;
    double gap = 0;   ///< FCL penetration (truth prohibited) or distance (otherwise)
    std::string body; ///< the obstacle / body FCL names for the worst pair
    bool near = false;
};

struct ValidationReport {
    std::size_t samples = 0, agree = 0;
    std::size_t prohibited = 0; ///< FCL prohibited (so a test can see both answers occur)
    std::size_t nearContact = 0, wrongSafe = 0, wrongProhibited = 0, wrongOther = 0;
    double largestNearGap = 0; ///< largest FCL gap among the near-contact disagreements
    double largestGap = 0;     ///< largest FCL gap among all disagreements
    std::vector<Disagreement> kept;

    std::size_t disagreements() const { return samples - agree; }
    std::size_t wrong() const { return wrongSafe + wrongProhibited + wrongOther; }
};

/// `map` must have scene.dofs.size() DOFs, in the scene's configuration order.
ValidationReport validateMap(const Scene& scene, const CSpaceMap& map,
                             const InterferenceChecker& checker,
                             const ValidationOptions& options = {});

} // namespace orienteer::mapmakers
