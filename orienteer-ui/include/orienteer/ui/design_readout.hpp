#pragma once
// The Design group's safe-interval readout (docs/scene-format.md "Design parameters", thesis
// §9.7): for the current configuration and each design parameter, the interval of that parameter
// — every other value held — over which the configuration stays safe. "For which catch depths
// does this pose still clear the catch?" is read off the map by two exact traces along the
// parameter's axis, from the configuration to each end of the parameter's range (CSpaceMap::trace:
// the first non-safe point, never fixed-step sampling). Without a map there is no exact trace,
// and the readout says so.
#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <QWidget>

#include <cstddef>
#include <vector>

class QLabel;

namespace orienteer::ui {

class ConfigurationModel;

/// The safe interval through q along DOF `dof` (any DOF; the readout asks for parameters).
struct SafeInterval {
    mapmakers::Classification here = mapmakers::Classification::Safe; ///< the map's answer at q
    /// When `here` is Safe: q stays safe for the DOF's value in (lo, hi), and at an end that is
    /// the range's end (loIsRangeEnd / hiIsRangeEnd) up to it; an end that is not is the first
    /// non-safe value (the map's contact or prohibited region begins there). Otherwise lo = hi =
    /// q's value.
    double lo = 0, hi = 0;
    bool loIsRangeEnd = false, hiIsRangeEnd = false;
};

/// Traces from q to each end of DOF `dof`'s range with everything else held (std::out_of_range
/// for a bad index or a q of the wrong size).
SafeInterval safeInterval(const mapmakers::CSpaceMap& map, const std::vector<mapmakers::Dof>& dofs,
                          const mapmakers::Configuration& q, std::size_t dof);

/// One line a design parameter, under its slider: "safe for w in [0.5, 2]", "not safe here
/// (prohibited)", or that a map is needed. Follows the model's configuration and map.
class DesignReadout : public QWidget {
    Q_OBJECT
  public:
    /// `model` must outlive the readout; a scene without parameters gives an empty widget.
    explicit DesignReadout(ConfigurationModel* model, QWidget* parent = nullptr);

    /// The line of parameter k (Scene::parameters order); its object name is
    /// "param.<name>.safe".
    QLabel* label(std::size_t k) const { return labels_.at(k); }
    /// The interval shown for parameter k (meaningless without a map: hasInterval() false).
    const SafeInterval& interval(std::size_t k) const { return intervals_.at(k); }
    bool hasInterval() const { return shown_; }

    /// Recomputes from the model (done on every configuration and map change).
    void refresh();

  private:
    ConfigurationModel* model_;
    std::vector<QLabel*> labels_;
    std::vector<SafeInterval> intervals_;
    bool shown_ = false;
};

} // namespace orienteer::ui
