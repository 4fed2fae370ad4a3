#pragma once
// The active constraints of a precise map at a configuration (private to drive.cpp).
//
// The map's potential is a min/max skeleton (union = min, intersection = max, thesis §3.2.7) over
// differentiable terms: the contact constraints of ch. 6. Near q the configurations that are not
// prohibited are those where potential ≥ 0; pushed down the skeleton this becomes a formula over
// the terms: min(a, b) ≥ θ ⇔ a ≥ θ ∧ b ≥ θ, max(a, b) ≥ θ ⇔ a ≥ θ ∨ b ≥ θ, −a ≥ θ ⇔ a ≤ −θ,
// a + c ≥ θ ⇔ a ≥ θ − c. A term well above its threshold is true nearby, one well below false;
// one at its threshold is active and, to first order, the half-space normal · dq ≥ −value.
// The formula in disjunctive normal form lists the alternative tangent cones: a face contact is
// one half-space, the concave corner of two pieces a conjunction, sliding off a convex edge of
// one piece a disjunction.
//
// The tape is first pruned to a small box around q (thesis §3.2.10, PruneMode::Exact), which
// drops every min/max branch that cannot win there (from the drive's LocalTape, local_tape.hpp);
// the terms' normals are their exact gradients, by forward differentiation over the tape (the chain
// rule clause by clause, the same derivative kernel::derivative builds symbolically).
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/kernel/tape.hpp"

#include "local_tape.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace orienteer::mapmakers::detail {

/// sign · term(q) − threshold ≥ 0, linearised: value + normal · dq ≥ 0.
struct ActiveConstraint {
    std::uint32_t clause = 0;
    double sign = 1, threshold = 0;
    double value = 0;
    std::vector<double> normal; ///< per DOF
};

using Cone = std::vector<ActiveConstraint>; ///< a conjunction

class ContactAnalyser {
  public:
    /// `dofs` are the map's; a term from `below` under its threshold to `above` over it is
    /// active. `below` is the depth a kept state may have (drive.cpp: a quarter tolerance): an
    /// alternative deeper than that is false, or a motion chosen on it would start prohibited.
    /// `local` prunes the map's tape (the analyser keeps a reference to it).
    ContactAnalyser(LocalTape& local, std::span<const Dof> dofs, double above, double below);

    /// The alternatives at q (empty: q is prohibited; one empty cone: nothing is active).
    /// At most `maxCones` alternatives (the rest dropped, so the motion is the least of those).
    /// The last call's answer again for the same q (drive.cpp keeps an analyser per thread with
    /// its LocalTape, so a drive starting where the last ended does not analyse its start again).
    std::vector<Cone> at(std::span<const double> q, std::size_t maxCones = 64);
    /// The values and normals of the cone's terms at q (a term is the same expression anywhere;
    /// the tape at() last pruned is evaluated).
    void refresh(std::span<const double> q, Cone& cone);
    /// Prepares alone() over boxes inside `box` (per DOF; q inside it) for the term of `c`
    /// (active at q, as at() found it): prunes the tape to the box (as at() does, replacing
    /// what refresh() reads) and analyses it at q. False when the term is not there the only
    /// alternative, or is read more than once (it is held at one value below). `clearance`:
    /// how far above its threshold every other constraint must be in alone()'s boxes (at least
    /// the active band).
    bool prepareAlone(const std::vector<kernel::Interval>& box, std::span<const double> q,
                      const ActiveConstraint& c, double clearance);
    /// Whether over all of `box` (inside prepareAlone's) the map is the prepared term and
    /// nothing else: by interval arithmetic over the box, with the term held satisfied the
    /// potential is above the clearance (no other constraint comes near) and with the term
    /// held violated below it (no alternative opens: no release). Inside such a box a state is
    /// admissible exactly when the term is, so a path kept on the term meets nothing else there.
    bool alone(const std::vector<kernel::Interval>& box);

    /// Per DOF, the half width of the box round q that at() prunes to.
    const std::vector<double>& halfWidths() const { return halfWidth_; }

  private:
    std::vector<Cone> analyse(std::span<const double> q, std::size_t maxCones);
    std::vector<Cone> over(std::span<const double> q, const std::vector<kernel::Interval>& box,
                           std::size_t maxCones);
    void forward(std::span<const double> q);
    /// The pruned tape's range over `box` with clause `held`'s value replaced by `first`, and
    /// by `second` (one pass: only the clauses that read it differ).
    std::pair<kernel::Interval, kernel::Interval>
    rangesHolding(const std::vector<kernel::Interval>& box, std::uint32_t held, double first,
                  double second);
    std::vector<Cone> formula(std::uint32_t clause, double sign, double threshold,
                              std::size_t maxCones);
    ActiveConstraint term(std::uint32_t clause, double sign, double threshold) const;

    LocalTape& local_;
    kernel::Tape pruned_;
    std::vector<kernel::Dimension> dims_; ///< per DOF
    std::vector<double> halfWidth_;       ///< of the pruning box, per DOF
    std::vector<kernel::Interval> box_;   ///< the pruning box (scratch)
    double above_, below_;
    std::vector<int> rowDof_;             ///< pruned tape input row → DOF index (−1: not a DOF)
    std::vector<double> value_;           ///< per clause
    std::vector<double> gradient_;        ///< per clause × DOF
    std::vector<std::uint8_t> smooth_;    ///< per clause: no min/max below it
    std::vector<kernel::Interval> range_; ///< per clause (rangesHolding's scratch)
    std::vector<kernel::Interval> second_;  ///< per clause (rangesHolding's scratch)
    std::vector<std::uint8_t> reads_;       ///< per clause: reads the held one (scratch)
    std::optional<ActiveConstraint> held_;  ///< prepareAlone's term, in pruned_
    std::vector<kernel::Interval> heldBox_; ///< prepareAlone's box
    std::vector<double> heldQ_;             ///< prepareAlone's q
    double clearance_ = 0;                  ///< prepareAlone's
    /// The last at(): its q, maxCones and answer.
    std::vector<double> lastQ_;
    std::size_t lastMax_ = 0;
    std::vector<Cone> lastCones_;
    bool lastValid_ = false;
};

} // namespace orienteer::mapmakers::detail
