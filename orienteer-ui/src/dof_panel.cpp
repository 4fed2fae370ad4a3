#include "orienteer/ui/dof_panel.hpp"

#include "orienteer/mapmakers/periodic.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLayout>
#include <QMouseEvent>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

namespace {

constexpr int kSliderMinWidth = 100; // pixels: enough to drag through a range

QString ownerName(const mm::Scene& scene, const mm::DofRef& ref) {
    if (ref.owner == mm::DofRef::Owner::Nomad)
        return QString::fromStdString("nomad " + scene.nomads[ref.body].name);
    // docs/scene-format.md "Design parameters": the parameters' sliders, apart from the DOFs.
    if (ref.owner == mm::DofRef::Owner::Parameter) return QStringLiteral("Design");
    return QString::fromStdString("manipulator " + scene.manipulators[ref.body].name);
}

/// The slider of a periodic DOF (docs/scene-format.md "Periodic DOFs"): stepping past an end
/// (arrow keys, page steps) and dragging the handle on beyond the groove's end go on from the
/// other end, the value taken modulo a full turn. Dragging follows the mouse's motion rather than
/// its position, so that it can go round and round: once wrapped, the handle no longer sits under
/// the pointer.
class WrappingSlider : public QSlider {
  public:
    /// `turnTicks`: the ticks of one full turn (the whole slider for a range of exactly 2π).
    WrappingSlider(double turnTicks, QWidget* parent)
        : QSlider(Qt::Horizontal, parent), turn_(turnTicks) {
        // Emitted after a step has moved (and clamped) the position, before value() follows.
        connect(this, &QAbstractSlider::actionTriggered, this, [this](int a) { wrapStep(a); });
    }

  protected:
    void mousePressEvent(QMouseEvent* event) override {
        QSlider::mousePressEvent(event);
        dragX_ = event->position().x();
        dragTicks_ = sliderPosition();
    }
    void mouseMoveEvent(QMouseEvent* event) override {
        if (!isSliderDown()) return QSlider::mouseMoveEvent(event);
        const double x = event->position().x();
        const int groove =
            std::max(1, width() - style()->pixelMetric(QStyle::PM_SliderLength, nullptr, this));
        dragTicks_ = wrapTicks(dragTicks_ + (x - dragX_) * (maximum() - minimum()) / groove);
        dragX_ = x;
        setSliderPosition(static_cast<int>(std::lround(dragTicks_)));
        event->accept();
    }

  private:
    /// t in [minimum, maximum], modulo a turn (mapmakers wrapTurn, in ticks).
    double wrapTicks(double t) const {
        const double lo = minimum(), hi = maximum();
        if (t >= lo && t <= hi) return t;
        double r = std::fmod(t - lo, turn_);
        if (r < 0) r += turn_;
        return std::clamp(lo + r, lo, hi);
    }
    void wrapStep(int action) {
        int delta = 0;
        switch (action) {
        case SliderSingleStepAdd:
            delta = singleStep();
            break;
        case SliderSingleStepSub:
            delta = -singleStep();
            break;
        case SliderPageStepAdd:
            delta = pageStep();
            break;
        case SliderPageStepSub:
            delta = -pageStep();
            break;
        default:
            return;
        }
        const double wanted = static_cast<double>(value()) + delta; // value(): before the step
        if (wanted < minimum() || wanted > maximum())
            setSliderPosition(static_cast<int>(std::lround(wrapTicks(wanted))));
    }

    double turn_;
    double dragX_ = 0, dragTicks_ = 0;
};

/// The role selector's items, in order (thesis §9.6.1: an input drives, contact moves the rest).
constexpr mm::DriveRole kRoles[] = {mm::DriveRole::Fixed, mm::DriveRole::Driven,
                                    mm::DriveRole::Free};

QComboBox* makeRoleBox(const mm::Dof& dof, QWidget* parent) {
    auto* box = new QComboBox(parent);
    box->addItem("fixed");
    box->addItem("driven");
    box->addItem("free");
    box->setObjectName(QString::fromStdString(dof.fullName) + ".role");
    box->setToolTip(QString::fromStdString(dof.fullName) +
                    " in Drive mode: driven (its slider drives the mechanism), free (moves only "
                    "as contact pushes it) or fixed");
    box->setVisible(false);
    return box;
}

} // namespace

DofPanel::DofPanel(const mm::Scene& scene, QWidget* parent)
    : QWidget(parent), scene_(scene), q_(mm::initialConfiguration(scene_)) {
    setFocusPolicy(Qt::StrongFocus);
    auto* outer = new QVBoxLayout(this);
    // Compact (issue #13 item 5): with 6-12 DOFs and more, rows stay a line high and the panel
    // scrolls (MainWindow puts it in a scroll area) instead of growing the window.
    outer->setContentsMargins(4, 4, 4, 4);
    outer->setSpacing(4);

    auto* modeRow = new QFormLayout;
    modeBox_ = new QComboBox(this);
    modeBox_->addItem("absolute");
    modeBox_->addItem("relative step");
    modeBox_->setObjectName("mode");
    modeRow->addRow("Mode", modeBox_);
    translateStep_ = new QDoubleSpinBox(this);
    translateStep_->setObjectName("translateStep");
    translateStep_->setDecimals(4);
    translateStep_->setRange(1e-4, std::max(1.0, scene_.size()));
    translateStep_->setValue(std::max(1e-4, scene_.size() / 100));
    modeRow->addRow("Step (scene units)", translateStep_);
    rotateStep_ = new QDoubleSpinBox(this);
    rotateStep_->setObjectName("rotateStep");
    rotateStep_->setDecimals(3);
    rotateStep_->setRange(1e-3, 180);
    rotateStep_->setValue(2);
    rotateStep_->setSuffix(" °");
    modeRow->addRow("Step (rotations)", rotateStep_);
    outer->addLayout(modeRow);
    connect(modeBox_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this](int i) { setMode(i == 0 ? Mode::Absolute : Mode::RelativeStep); });
    connect(translateStep_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this] { refreshRows(); });
    connect(rotateStep_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this] { refreshRows(); });

    rows_.resize(scene_.dimension());
    roles_.assign(scene_.dimension(), mm::DriveRole::Fixed);
    QGroupBox* group = nullptr;
    QGridLayout* grid = nullptr;
    QString groupName;
    int line = 0;
    for (std::size_t i = 0; i < scene_.dimension(); ++i) {
        const mm::Dof& dof = scene_.dofs[i];
        const QString owner = ownerName(scene_, scene_.dofRefs[i]);
        if (!group || owner != groupName) {
            group = new QGroupBox(owner, this);
            grid = new QGridLayout(group);
            grid->setContentsMargins(6, 2, 6, 2);
            grid->setVerticalSpacing(1);
            grid->setHorizontalSpacing(4);
            grid->setColumnStretch(2, 1); // the slider takes the width
            outer->addWidget(group);
            if (scene_.dofRefs[i].owner == mm::DofRef::Owner::Parameter) designGroup_ = group;
            groupName = owner;
            line = 0;
        }
        Row& row = rows_[i];
        const bool rotate = dof.type == mm::DofType::Rotate;
        row.name = new QLabel(QString::fromStdString(dof.name) + (rotate ? " (°)" : ""), group);
        row.name->setToolTip(QString::fromStdString(dof.fullName) +
                             (rotate ? ": rotation, shown in degrees (radians inside)"
                              : dof.type == mm::DofType::Parameter
                                  ? ": design parameter, in scene units"
                                  : ": translation, in scene units"));
        row.slider =
            mm::wraps(dof)
                ? new WrappingSlider(kSliderTicks * mm::kFullTurn / (dof.hi - dof.lo), group)
                : new QSlider(Qt::Horizontal, group);
        row.slider->setRange(0, kSliderTicks);
        row.slider->setMinimumWidth(kSliderMinWidth);
        row.slider->setObjectName(QString::fromStdString(dof.fullName) + ".slider");
        row.spin = new QDoubleSpinBox(group);
        row.spin->setObjectName(QString::fromStdString(dof.fullName) + ".spin");
        row.spin->setDecimals(rotate ? 2 : 4);
        // A periodic DOF's box takes a turn beyond either end, so that typing or stepping past
        // one is a value to wrap (internal()) rather than one to clamp.
        const double beyond = mm::wraps(dof) ? 360 : 0;
        row.spin->setRange(shown(i, dof.lo) - beyond, shown(i, dof.hi) + beyond);
        row.spin->setKeyboardTracking(false);
        if (rotate) row.spin->setSuffix(" °");
        const QString range = QString("%1: range [%2, %3] %4")
                                  .arg(QString::fromStdString(dof.fullName))
                                  .arg(shown(i, dof.lo), 0, 'g', 6)
                                  .arg(shown(i, dof.hi), 0, 'g', 6)
                                  .arg(rotate ? "degrees" : "scene units");
        row.slider->setToolTip(range);
        row.spin->setToolTip(range);
        row.minus = new QPushButton("−", group);
        row.plus = new QPushButton("+", group);
        for (QPushButton* b : {row.minus, row.plus}) {
            b->setFixedWidth(28);
            b->setAutoRepeat(true);
        }
        grid->addWidget(row.name, line, 0);
        grid->addWidget(row.minus, line, 1);
        grid->addWidget(row.slider, line, 2);
        grid->addWidget(row.plus, line, 3);
        grid->addWidget(row.spin, line, 4);
        row.role = makeRoleBox(dof, group);
        grid->addWidget(row.role, line, 5);
        ++line;
        connect(row.role, qOverload<int>(&QComboBox::currentIndexChanged), this,
                [this, i](int r) { setRole(i, kRoles[r]); });
        connect(row.slider, &QSlider::valueChanged, this, [this, i](int t) {
            const mm::Dof& d = scene_.dofs[i];
            request(i, d.lo + (d.hi - d.lo) * t / kSliderTicks);
        });
        connect(row.spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                [this, i](double v) { request(i, internal(i, v)); });
        connect(row.minus, &QPushButton::clicked, this, [this, i] { nudge(i, -1); });
        connect(row.plus, &QPushButton::clicked, this, [this, i] { nudge(i, 1); });
    }
    auto* reset = new QPushButton("Reset to initial", this);
    reset->setObjectName("reset");
    connect(reset, &QPushButton::clicked, this, &DofPanel::resetRequested);
    outer->addWidget(reset);
    auto* help = new QLabel("Keys: Up/Down pick a DOF, Left/Right step it\n"
                            "(PageUp/PageDown: ten steps).",
                            this);
    help->setEnabled(false);
    outer->addWidget(help);
    outer->addStretch(1);
    setMode(Mode::Absolute);
    setConfiguration(q_);
}

void DofPanel::addToDesignGroup(QWidget* widget) {
    if (!designGroup_) return;
    auto* grid = static_cast<QGridLayout*>(designGroup_->layout());
    widget->setParent(designGroup_);
    grid->addWidget(widget, grid->rowCount(), 0, 1, -1); // a full-width line below the rows
}

double DofPanel::shown(std::size_t dof, double value) const {
    return scene_.dofs[dof].type == mm::DofType::Rotate ? value * 180 / std::numbers::pi : value;
}

double DofPanel::internal(std::size_t dof, double shownValue) const {
    const mm::Dof& d = scene_.dofs[dof];
    const double v =
        d.type == mm::DofType::Rotate ? shownValue * std::numbers::pi / 180 : shownValue;
    return mm::wraps(d) ? mm::wrapValue(d, v) : std::clamp(v, d.lo, d.hi);
}

int DofPanel::tick(std::size_t dof, double value) const {
    const mm::Dof& d = scene_.dofs[dof];
    if (d.hi <= d.lo) return 0;
    return static_cast<int>(std::lround((value - d.lo) / (d.hi - d.lo) * kSliderTicks));
}

void DofPanel::request(std::size_t dof, double value) {
    mm::Configuration q = q_;
    q[dof] = value;
    emit moveRequested(q);
}

void DofPanel::setConfiguration(const mm::Configuration& q) {
    q_ = q;
    for (std::size_t i = 0; i < rows_.size() && i < q.size(); ++i) {
        const QSignalBlocker a(rows_[i].slider), b(rows_[i].spin);
        rows_[i].slider->setValue(tick(i, q[i]));
        rows_[i].spin->setValue(shown(i, q[i]));
    }
}

void DofPanel::setRolesVisible(bool on) {
    rolesVisible_ = on;
    for (Row& row : rows_)
        row.role->setVisible(on);
    // Before the panel is first shown, showing a child does not invalidate the layouts: the
    // rows' minimum width (which the owner sizes the panel's dock by) must count the selectors.
    for (QLayout* l : findChildren<QLayout*>())
        l->invalidate();
    updateGeometry();
}

void DofPanel::setRole(std::size_t dof, mm::DriveRole role) {
    if (dof >= rows_.size() || roles_[dof] == role) return;
    roles_[dof] = role;
    {
        const QSignalBlocker block(rows_[dof].role);
        rows_[dof].role->setCurrentIndex(static_cast<int>(
            std::find(std::begin(kRoles), std::end(kRoles), role) - std::begin(kRoles)));
    }
    emit rolesChanged();
}

void DofPanel::setMode(Mode mode) {
    mode_ = mode;
    {
        const QSignalBlocker block(modeBox_);
        modeBox_->setCurrentIndex(mode == Mode::Absolute ? 0 : 1);
    }
    refreshRows();
}

void DofPanel::setSteps(double translate, double rotateDegrees) {
    translateStep_->setValue(translate);
    rotateStep_->setValue(rotateDegrees);
}

double DofPanel::translateStep() const {
    return translateStep_->value();
}
double DofPanel::rotateStepDegrees() const {
    return rotateStep_->value();
}

void DofPanel::refreshRows() {
    const bool absolute = mode_ == Mode::Absolute;
    for (std::size_t i = 0; i < rows_.size(); ++i) {
        Row& row = rows_[i];
        row.slider->setEnabled(absolute);
        row.spin->setEnabled(absolute);
        row.minus->setEnabled(!absolute);
        row.plus->setEnabled(!absolute);
        const bool rotate = scene_.dofs[i].type == mm::DofType::Rotate;
        row.spin->setSingleStep(rotate ? rotateStep_->value() : translateStep_->value());
        QFont f = row.name->font();
        f.setBold(i == current_);
        row.name->setFont(f);
    }
}

void DofPanel::setCurrentDof(std::size_t dof) {
    if (rows_.empty()) return;
    current_ = std::min(dof, rows_.size() - 1);
    refreshRows();
}

void DofPanel::nudge(std::size_t dof, double steps) {
    if (dof >= rows_.size()) return;
    const bool rotate = scene_.dofs[dof].type == mm::DofType::Rotate;
    const double step =
        rotate ? rotateStep_->value() * std::numbers::pi / 180 : translateStep_->value();
    const mm::Dof& d = scene_.dofs[dof];
    const double v = q_[dof] + steps * step;
    request(dof, mm::wraps(d) ? mm::wrapValue(d, v) : std::clamp(v, d.lo, d.hi));
}

void DofPanel::keyPressEvent(QKeyEvent* event) {
    switch (event->key()) {
    case Qt::Key_Up:
        if (current_ > 0) setCurrentDof(current_ - 1);
        break;
    case Qt::Key_Down:
        setCurrentDof(current_ + 1);
        break;
    case Qt::Key_Left:
        nudge(current_, -1);
        break;
    case Qt::Key_Right:
        nudge(current_, 1);
        break;
    case Qt::Key_PageDown:
        nudge(current_, -10);
        break;
    case Qt::Key_PageUp:
        nudge(current_, 10);
        break;
    default:
        QWidget::keyPressEvent(event);
        return;
    }
    event->accept();
}

} // namespace orienteer::ui
