#include "orienteer/ui/placement_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>

#include <cmath>
#include <numbers>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

PlacementDialog::PlacementDialog(
    const mm::Scene& scene, std::function<std::optional<mm::Placement>(std::size_t)> placementOf,
    std::size_t obstacle, QWidget* parent)
    : QDialog(parent), dims_(scene.dims), placementOf_(std::move(placementOf)) {
    setWindowTitle("Obstacle placement");
    auto* form = new QFormLayout(this);
    obstacles_ = new QComboBox(this);
    for (const mm::Body& b : scene.obstacles)
        obstacles_->addItem(QString::fromStdString(b.name));
    form->addRow("Obstacle", obstacles_);
    static const char* kLabels[6] = {"x", "y", "z", "rotate x (°)", "rotate y (°)", "rotate z (°)"};
    const double reach = 100 * scene.size();
    for (std::size_t i = 0; i < 6; ++i) {
        auto* f = fields_[i] = new QDoubleSpinBox(this);
        f->setDecimals(i < 3 ? 4 : 2);
        if (i < 3)
            f->setRange(-reach, reach);
        else
            f->setRange(-360, 360);
        const bool shown = dims_ == 3 || i == 0 || i == 1 || i == 5;
        if (shown) form->addRow(kLabels[i], f);
        f->setVisible(shown);
    }
    note_ = new QLabel(this);
    note_->setWordWrap(true);
    form->addRow(note_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(obstacles_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            &PlacementDialog::load);
    obstacles_->setCurrentIndex(static_cast<int>(obstacle));
    load();
}

std::size_t PlacementDialog::obstacle() const {
    return static_cast<std::size_t>(std::max(0, obstacles_->currentIndex()));
}

void PlacementDialog::load() {
    const std::optional<mm::Placement> p = placementOf_(obstacle());
    editable_ = p.has_value();
    for (std::size_t i = 0; i < 6; ++i) {
        fields_[i]->setEnabled(editable_);
        const double v = !p      ? 0
                         : i < 3 ? p->translate[i]
                                 : p->angles[i - 3] * 180 / std::numbers::pi;
        fields_[i]->setValue(v);
    }
    note_->setText(editable_ ? "The obstacle's outermost transform: rotated about the world "
                               "origin (x, then y, then z), then moved by (x, y, z)."
                             : "This obstacle's placement holds design-parameter expressions: "
                               "edit it in the scene file.");
}

std::optional<mm::Placement> PlacementDialog::placement() const {
    if (!editable_) return std::nullopt;
    mm::Placement p;
    for (std::size_t i = 0; i < 3; ++i) {
        p.translate[i] = fields_[i]->value();
        p.angles[i] = fields_[i + 3]->value() * std::numbers::pi / 180;
    }
    if (dims_ == 2) {
        p.translate.z() = 0;
        p.angles.x() = p.angles.y() = 0;
    }
    return p;
}

} // namespace orienteer::ui
