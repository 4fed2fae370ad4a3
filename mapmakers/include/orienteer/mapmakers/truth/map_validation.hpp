#pragma once
// A map judged by ground truth (`cspace validate`, docs/cspace.md): N uniformly random
// configurations in the DOF ranges, each classified by the map (classifyBatch) and by the
// InterferenceChecker (independent of the kernel; its queries run on all cores).
//
// Each sample with map answer a and ground truth t falls in exactly one class. Its gap is the
// checker's distance when t is safe or contact, its penetration depth when t is prohibited:
//   agree            a == t;
//   within band      a != t and gap ≤ band (t == contact always is);
//   wrong safe /     a is safe / prohibited, a != t, gap > band;
//   wrong prohibited
//   spurious contact a is contact, t is safe or prohibited with gap > band.
// What contact means decides whether a spurious contact is wrong (docs/maps.md): a precise map
// (ContactMeaning::Surface) promises contact only on the C-space obstacle's surface, so for it a
// spurious contact is a wrong answer; an approximate map (Undecided) answers contact for an
// undecided cell, so for it the contact and spurious fractions measure how much it leaves open.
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
    /// Disagreements kept for the report: the wrong ones first, then the others, each in sample
    /// order.
    std::size_t keep = 20;
};

/// The class of a sample whose map answer differs from the ground truth (see the file comment).
enum class DisagreementKind { WithinBand, WrongSafe, WrongProhibited, SpuriousContact };

struct Disagreement {
    Configuration q;
    Classification map = Classification::Safe, truth = Classification::Safe;
    double gap = 0;   ///< checker penetration (truth prohibited) or distance (otherwise)
    std::string body; ///< the obstacle / body the checker names for the worst pair
    DisagreementKind kind = DisagreementKind::WithinBand;
    /// Whether this disagreement makes the map wrong (wrong safe / prohibited, and a spurious
    /// contact of a precise map).
    bool wrong = false;
};

struct ValidationReport {
    std::size_t samples = 0, agree = 0;
    std::size_t prohibited = 0;     ///< truth prohibited (so a test can see both answers occur)
    std::size_t contactAnswers = 0; ///< samples the map answered contact, agreeing or not
    std::size_t withinBand = 0, wrongSafe = 0, wrongProhibited = 0, spuriousContact = 0;
    double largestBandGap = 0; ///< largest gap among the within-band disagreements
    double largestGap = 0;     ///< largest gap among all disagreements
    ContactMeaning contactMeaning = ContactMeaning::Surface; ///< the judged map's
    bool conservative = true;                                ///< the judged map's
    std::vector<Disagreement> kept;

    std::size_t disagreements() const { return samples - agree; }
    /// Wrong answers: wrong safe and prohibited, plus spurious contacts of a precise map.
    std::size_t wrong() const {
        return wrongSafe + wrongProhibited +
               (contactMeaning == ContactMeaning::Surface ? spuriousContact : 0);
    }
    bool valid() const { return wrong() == 0; }
    /// `cspace validate` exits 1: a conservative map gave a wrong answer.
    bool fails() const { return conservative && !valid(); }
    double contactFraction() const { return samples ? double(contactAnswers) / samples : 0; }
    double spuriousFraction() const { return samples ? double(spuriousContact) / samples : 0; }
    /// Share of samples the map decides (answers safe or prohibited).
    double decidedFraction() const { return samples ? 1 - contactFraction() : 0; }
};

/// `map` must have scene.dofs.size() DOFs, in the scene's configuration order.
ValidationReport validateMap(const Scene& scene, const CSpaceMap& map,
                             const InterferenceChecker& checker,
                             const ValidationOptions& options = {});

} // namespace orienteer::mapmakers
