#pragma once
// Edit ▸ Obstacle placement…: an obstacle's placement typed as numbers (for 3-D scenes, where the
// view does not drag obstacles; 2-D ones too). The fields are the obstacle's outermost transform
// as docs/scene-format.md "Shapes" writes it, p ↦ t + R p with R = R_x R_y R_z about the world
// origin (mapmakers::Placement); angles in degrees, as everywhere in the application.
#include "orienteer/mapmakers/io/scene_edit.hpp"

#include <QDialog>

#include <array>
#include <functional>
#include <optional>
#include <string>

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace orienteer::ui {

class PlacementDialog : public QDialog {
    Q_OBJECT
  public:
    /// `placementOf(i)` reads obstacle i's placement (nullopt: it holds expressions).
    PlacementDialog(const mapmakers::Scene& scene,
                    std::function<std::optional<mapmakers::Placement>(std::size_t)> placementOf,
                    std::size_t obstacle, QWidget* parent = nullptr);

    std::size_t obstacle() const;
    /// The typed placement (radians); nullopt when the obstacle cannot be placed by numbers.
    std::optional<mapmakers::Placement> placement() const;

    /// x, y, z, then the rotations about x, y, z (degrees); in 2-D z and the x, y rotations are
    /// hidden.
    QDoubleSpinBox* field(std::size_t i) const { return fields_[i]; }
    QComboBox* obstacleBox() const { return obstacles_; }

  private:
    void load();

    int dims_;
    std::function<std::optional<mapmakers::Placement>(std::size_t)> placementOf_;
    QComboBox* obstacles_;
    QLabel* note_;
    std::array<QDoubleSpinBox*, 6> fields_{};
    bool editable_ = true;
};

} // namespace orienteer::ui
