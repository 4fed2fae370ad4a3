#pragma once
// The DOF controller panel of thesis ch. 4: a group per nomad and manipulator, a row per DOF
// with a slider and a spin box over the DOF's range. Translations are in scene units;
// rotations are shown in degrees (the configuration itself is in radians, docs/scene-format.md).
//
// A periodic DOF (docs/scene-format.md "Periodic DOFs") wraps: dragging its slider on past an
// end, typing a value beyond its range and stepping past an end all go on from the other end.
//
// Modes: absolute (slider / spin box set the value) and relative step (−/+ buttons move by the
// step size). In both, the keyboard nudges: Up/Down pick the DOF row, Left/Right step it by the
// step size (PageUp/PageDown by ten steps). The panel only *requests* moves (moveRequested); the
// owner decides (act solid, Drive mode) and shows the outcome with setConfiguration().
//
// Drive mode (thesis §9.6.1; docs/ui.md "Drive mode"): each row also gets a role selector —
// driven, free or fixed — which the owner reads to drive the mechanism (mapmakers drive()).
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <QWidget>

#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QSlider;

namespace orienteer::ui {

class DofPanel : public QWidget {
    Q_OBJECT
  public:
    enum class Mode { Absolute, RelativeStep };

    explicit DofPanel(const mapmakers::Scene& scene, QWidget* parent = nullptr);

    /// Shows q (no moveRequested is emitted).
    void setConfiguration(const mapmakers::Configuration& q);
    const mapmakers::Configuration& configuration() const { return q_; }

    void setMode(Mode mode);
    Mode mode() const { return mode_; }
    /// Step sizes of the relative mode: scene units for translations, degrees for rotations.
    void setSteps(double translate, double rotateDegrees);
    double translateStep() const;
    double rotateStepDegrees() const;
    /// The row Left/Right nudge.
    void setCurrentDof(std::size_t dof);
    std::size_t currentDof() const { return current_; }

    /// Steps DOF `dof` by `steps` step sizes (requests the move).
    void nudge(std::size_t dof, double steps);

    /// The "Design" group of the parameters' rows (null without design parameters); the window
    /// adds the safe-interval readout (DesignReadout) below its rows with addToDesignGroup.
    QGroupBox* designGroup() const { return designGroup_; }
    void addToDesignGroup(QWidget* widget);

    QSlider* slider(std::size_t dof) const { return rows_[dof].slider; }
    QDoubleSpinBox* spinBox(std::size_t dof) const { return rows_[dof].spin; }
    static constexpr int kSliderTicks = 1000;

    /// Drive mode: shows (or hides) the per-row role selectors.
    void setRolesVisible(bool on);
    bool rolesVisible() const { return rolesVisible_; }
    /// One role per DOF (all fixed at first).
    const std::vector<mapmakers::DriveRole>& roles() const { return roles_; }
    void setRole(std::size_t dof, mapmakers::DriveRole role);
    QComboBox* roleBox(std::size_t dof) const { return rows_[dof].role; }

  signals:
    void moveRequested(const mapmakers::Configuration& q);
    void resetRequested();
    void rolesChanged();

  protected:
    void keyPressEvent(QKeyEvent* event) override;

  private:
    struct Row {
        QSlider* slider = nullptr;
        QDoubleSpinBox* spin = nullptr;
        QPushButton* minus = nullptr;
        QPushButton* plus = nullptr;
        QLabel* name = nullptr;
        QComboBox* role = nullptr;
    };
    /// Value shown for a DOF value (degrees for rotations) and back.
    double shown(std::size_t dof, double value) const;
    double internal(std::size_t dof, double shownValue) const;
    int tick(std::size_t dof, double value) const;
    void request(std::size_t dof, double value);
    void refreshRows();

    mapmakers::Scene scene_;
    mapmakers::Configuration q_;
    std::vector<Row> rows_;
    Mode mode_ = Mode::Absolute;
    std::size_t current_ = 0;
    QComboBox* modeBox_ = nullptr;
    QDoubleSpinBox* translateStep_ = nullptr;
    QDoubleSpinBox* rotateStep_ = nullptr;
    QGroupBox* designGroup_ = nullptr;
    std::vector<mapmakers::DriveRole> roles_;
    bool rolesVisible_ = false;
};

} // namespace orienteer::ui
