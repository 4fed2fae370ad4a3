#include "orienteer/ui/design_readout.hpp"

#include "orienteer/ui/configuration_model.hpp"

#include <QLabel>
#include <QVBoxLayout>

#include <stdexcept>
#include <string_view>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

SafeInterval safeInterval(const mm::CSpaceMap& map, const std::vector<mm::Dof>& dofs,
                          const mm::Configuration& q, std::size_t dof) {
    if (dof >= dofs.size() || q.size() != dofs.size() || map.dofCount() != dofs.size())
        throw std::out_of_range("safeInterval: DOF index or configuration size");
    SafeInterval s;
    s.lo = s.hi = q[dof];
    s.here = map.classify(q.values);
    if (s.here != mm::Classification::Safe) return s;
    // From a safe q the trace's t is the first non-safe point of the step q → end (t = 1 and
    // Safe: none), so the configuration is safe on [q, hit) and the hit is the interval's end.
    auto end = [&](double target, bool& isRangeEnd) {
        isRangeEnd = true;
        if (target == q[dof]) return target;
        mm::Configuration to = q;
        to[dof] = target;
        const mm::TraceResult hit = map.trace(q.values, to.values);
        if (hit.classification == mm::Classification::Safe && hit.t >= 1) return target;
        isRangeEnd = false;
        return q[dof] + hit.t * (target - q[dof]);
    };
    s.lo = end(dofs[dof].lo, s.loIsRangeEnd);
    s.hi = end(dofs[dof].hi, s.hiIsRangeEnd);
    return s;
}

DesignReadout::DesignReadout(ConfigurationModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 2, 0, 2);
    layout->setSpacing(1);
    for (const mm::Parameter& p : model_->scene().parameters) {
        auto* label = new QLabel(this);
        label->setObjectName(QString::fromStdString("param." + p.name + ".safe"));
        label->setWordWrap(true);
        layout->addWidget(label);
        labels_.push_back(label);
    }
    intervals_.resize(labels_.size());
    connect(model_, &ConfigurationModel::configurationChanged, this, &DesignReadout::refresh);
    connect(model_, &ConfigurationModel::mapChanged, this, &DesignReadout::refresh);
    refresh();
}

void DesignReadout::refresh() {
    const mm::Scene& scene = model_->scene();
    const auto& map = model_->map();
    shown_ = map != nullptr;
    auto number = [](double v) { return QString::number(v, 'g', 4); };
    for (std::size_t k = 0; k < labels_.size(); ++k) {
        const mm::Parameter& p = scene.parameters[k];
        const QString name = QString::fromStdString(p.name);
        QLabel* label = labels_[k];
        if (!map) {
            label->setText("safe interval of " + name + ": needs a map (File ▸ Build map…)");
            label->setToolTip("The interval is traced exactly through a map; without one there "
                              "is no exact trace.");
            continue;
        }
        const std::size_t dof = scene.firstParameter() + k;
        SafeInterval& s = intervals_[k];
        try {
            s = safeInterval(*map, scene.dofs, model_->configuration(), dof);
        } catch (const std::exception& e) {
            label->setText("safe interval of " + name + ": " + e.what());
            continue;
        }
        if (s.here != mm::Classification::Safe) {
            const std::string_view word = mm::toString(s.here);
            label->setText(QString("not safe here (%1)")
                               .arg(QString::fromUtf8(word.data(), static_cast<int>(word.size()))));
            label->setToolTip("The configuration is not safe at this design: no interval of " +
                              name + " to hold it in.");
            continue;
        }
        label->setText("safe for " + name + " in [" + number(s.lo) + ", " + number(s.hi) + "]");
        auto why = [&](bool rangeEnd, double v) {
            return rangeEnd ? QString("%1 is the end of its range").arg(number(v))
                            : QString("at %1 it stops being safe").arg(number(v));
        };
        label->setToolTip("Every other value held, the configuration is safe for " + name +
                          " between the two ends: " + why(s.loIsRangeEnd, s.lo) + "; " +
                          why(s.hiIsRangeEnd, s.hi) + ".");
    }
}

} // namespace orienteer::ui
