#pragma once
// The current configuration of the Orienteer window and the two modes of thesis ch. 4:
// membership test (every configuration is classified) and act solid (a move is carried out only
// if allowed). Beyond the thesis (§9.6.1) act solid traces the whole straight step from the
// current to the requested configuration with CSpaceMap::trace, so a thin wall cannot be jumped:
// the bodies stop at the first contact.
//
// Classification source: the loaded map when there is one, otherwise the FCL interference test
// of the scene (InterferenceChecker). Act solid needs an exact trace, so it needs a map.
#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <QObject>

#include <memory>
#include <optional>
#include <string>

namespace orienteer::ui {

/// What became of a requested move.
struct MoveOutcome {
    enum class Kind {
        Moved,   ///< the whole step was carried out
        Stopped, ///< act solid: stopped at the first contact, fraction `t` of the step
        Refused  ///< act solid: not one bit of the step is allowed
    } kind = Kind::Moved;
    double t = 1; ///< fraction of the step carried out
};

class ConfigurationModel : public QObject {
    Q_OBJECT
  public:
    /// Starts at the scene's initial configuration, act solid off, no map. The checker is built
    /// here; when the scene has geometry FCL cannot take, classification needs a map
    /// (checkerError() says why).
    explicit ConfigurationModel(mapmakers::Scene scene, QObject* parent = nullptr);
    ~ConfigurationModel() override;

    const mapmakers::Scene& scene() const { return scene_; }
    const mapmakers::Configuration& configuration() const { return q_; }
    mapmakers::Classification classification() const { return classification_; }
    /// False when neither a map nor the direct interference test can classify (then
    /// classification() means nothing).
    bool classified() const { return map_ != nullptr || checker_ != nullptr; }
    /// The checker's report at the current configuration (which pairs collide); nullopt
    /// without a checker.
    const std::optional<mapmakers::CheckReport>& report() const { return report_; }
    /// "map <method>", or "direct interference test — no map".
    std::string classificationSource() const;
    const std::string& checkerError() const { return checkerError_; }

    /// Replaces the map (nullptr: none). Its DOF count must be the scene's
    /// (std::invalid_argument otherwise). Turns act solid off when the map goes away.
    void setMap(std::shared_ptr<const mapmakers::CSpaceMap> map);
    const std::shared_ptr<const mapmakers::CSpaceMap>& map() const { return map_; }

    bool actSolidAvailable() const { return map_ != nullptr; }
    bool actSolid() const { return actSolid_; }
    /// Ignored (stays off) without a map.
    void setActSolid(bool on);

    /// Moves towards `to` (clamped into the DOF ranges; a periodic DOF's value wrapped into its
    /// range). With act solid on, the straight step — the short way round for a periodic DOF,
    /// across its seam if that is shorter (mapmakers/periodic.hpp) — is traced through the map: a
    /// safe step is carried out whole; a step that meets an obstacle stops at its first contact.
    /// From a contact configuration:
    /// - maps whose contact is a surface (ContactMeaning::Surface, precise maps): the bodies
    ///   may slide along the contact or leave it (carried out whole) and stop where the step
    ///   would enter the prohibited region (CSpaceMap::traceProhibited); a step that enters it
    ///   at once is refused;
    /// - maps whose contact means undecided (cell trees): a step that leaves the non-safe cells
    ///   is traced from just past the start; one that goes into them from their boundary is
    ///   refused; from inside them (free neither just ahead nor just behind) only the target is
    ///   judged. (Sliding "until prohibited" would pass a wall thinner than a cell: it is
    ///   contact cells through and through.)
    /// From a prohibited configuration (act solid switched on inside an obstacle) only a move
    /// whose target is not prohibited is carried out.
    MoveOutcome requestMove(const mapmakers::Configuration& to);
    /// Straight back to the scene's initial configuration (docs/scene-format.md "The initial
    /// configuration"), act solid or not: a reset is a fresh start, not a move of the bodies, and
    /// the way home from behind a wall.
    void reset();
    /// Puts the bodies at q (clamped and wrapped as requestMove does), act solid or not: a point
    /// of a planned path, whose every segment the planner has already traced safe, is shown
    /// where it is rather than reached by a straight step from wherever the bodies were.
    void placeAt(const mapmakers::Configuration& q);

    /// An edited scene (SceneEditor): the same DOFs, other obstacles. The bodies stay where
    /// they are; the checker is rebuilt for it and `map` (one of the new scene, or nullptr)
    /// replaces the old map, which mapped the old scene. Emits mapChanged and
    /// configurationChanged. std::invalid_argument when the DOF count differs.
    void setScene(mapmakers::Scene scene, std::shared_ptr<const mapmakers::CSpaceMap> map);

    /// Classifies q with the current source (map, else checker). Throws std::runtime_error when
    /// there is neither.
    mapmakers::Classification classify(const mapmakers::Configuration& q) const;

  signals:
    void configurationChanged();
    void mapChanged();
    void actSolidChanged(bool on);

  private:
    mapmakers::Configuration clamped(const mapmakers::Configuration& q) const;
    /// The point at t of the short-way step a → b (wrapped into the ranges).
    mapmakers::Configuration along(const mapmakers::Configuration& a,
                                   const mapmakers::Configuration& b, double t) const;
    void moveTo(const mapmakers::Configuration& q);
    MoveOutcome solidMove(const mapmakers::Configuration& to);
    /// The stop t of the step origin → to near the trace's hit t: not prohibited, and in
    /// contact when rounding left it just short.
    double settle(const mapmakers::Configuration& origin, const mapmakers::Configuration& to,
                  double t) const;

    mapmakers::Scene scene_;
    std::unique_ptr<mapmakers::InterferenceChecker> checker_;
    std::string checkerError_;
    std::shared_ptr<const mapmakers::CSpaceMap> map_;
    bool actSolid_ = false;
    mapmakers::Configuration q_;
    mapmakers::Classification classification_ = mapmakers::Classification::Safe;
    std::optional<mapmakers::CheckReport> report_;
};

} // namespace orienteer::ui
