#include "orienteer/ui/cspace_slice_view.hpp"

#include "orienteer/ui/classification_indicator.hpp"
#include "orienteer/ui/configuration_model.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QResizeEvent>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

CSpaceSliceView::CSpaceSliceView(ConfigurationModel* model, QWidget* parent)
    : ImageView(parent), model_(model) {
    setMinimumSize(160, 160);
    const std::size_t n = model_->scene().dimension();
    u_ = 0;
    v_ = n > 1 ? 1 : 0;
    connect(model_, &ConfigurationModel::configurationChanged, this,
            &CSpaceSliceView::refreshSlice);
    connect(model_, &ConfigurationModel::mapChanged, this, [this] {
        sampled_ = false;
        refreshSlice();
    });
    setToolTip("C-space slice through the current configuration; click to move there");
}

QColor CSpaceSliceView::colour(mm::Classification c) {
    if (c == mm::Classification::Safe) return QColor(200, 235, 200);
    return ClassificationIndicator::colour(c);
}

void CSpaceSliceView::setAxes(std::size_t u, std::size_t v) {
    const std::size_t n = model_->scene().dimension();
    if (u >= n || v >= n || u == v)
        throw std::invalid_argument("slice axes must be two different DOFs of the scene");
    u_ = u;
    v_ = v;
    sampled_ = false;
    refreshSlice();
}

void CSpaceSliceView::resizeEvent(QResizeEvent* event) {
    ImageView::resizeEvent(event);
    sampled_ = false;
    refreshSlice();
}

void CSpaceSliceView::refreshSlice() {
    if (u_ == v_ || width() < 2 || height() < 2) return;
    const mm::Configuration& q = model_->configuration();
    bool same = sampled_ && sampledMap_ == model_->map().get() && plane_.size() == q.size();
    for (std::size_t i = 0; same && i < q.size(); ++i)
        if (i != u_ && i != v_ && plane_[i] != q[i]) same = false;
    if (!same) resample();
    draw();
}

void CSpaceSliceView::resample() {
    const mm::Scene& scene = model_->scene();
    const std::size_t cap = model_->map() ? 512 : 128;
    nu_ = std::min<std::size_t>(cap, static_cast<std::size_t>(width()));
    nv_ = std::min<std::size_t>(cap, static_cast<std::size_t>(height()));
    grid_.assign(nu_ * nv_, mm::Classification::Safe);
    plane_ = model_->configuration();
    const mm::Dof& du = scene.dofs[u_];
    const mm::Dof& dv = scene.dofs[v_];
    const mm::SliceAxis u{u_, du.lo, du.hi, nu_}, v{v_, dv.lo, dv.hi, nv_};
    if (model_->map()) {
        model_->map()->sampleSlice(plane_.values, u, v, grid_);
    } else {
        mm::Configuration p = plane_;
        for (std::size_t j = 0; j < nv_; ++j)
            for (std::size_t i = 0; i < nu_; ++i) {
                p[u_] = du.lo + (i + 0.5) * (du.hi - du.lo) / nu_;
                p[v_] = dv.lo + (j + 0.5) * (dv.hi - dv.lo) / nv_;
                grid_[j * nu_ + i] = model_->classify(p);
            }
    }
    sampledMap_ = model_->map().get();
    sampled_ = true;
}

QPoint CSpaceSliceView::pixelOf(double u, double v) const {
    const mm::Dof& du = model_->scene().dofs[u_];
    const mm::Dof& dv = model_->scene().dofs[v_];
    const double fu = du.hi > du.lo ? (u - du.lo) / (du.hi - du.lo) : 0.5;
    const double fv = dv.hi > dv.lo ? (v - dv.lo) / (dv.hi - dv.lo) : 0.5;
    return QPoint(static_cast<int>(std::floor(fu * width())),
                  static_cast<int>(std::floor((1 - fv) * height())));
}

void CSpaceSliceView::valuesAt(QPoint pixel, double& u, double& v) const {
    const mm::Dof& du = model_->scene().dofs[u_];
    const mm::Dof& dv = model_->scene().dofs[v_];
    u = du.lo + (pixel.x() + 0.5) / width() * (du.hi - du.lo);
    v = dv.lo + (1 - (pixel.y() + 0.5) / height()) * (dv.hi - dv.lo);
    u = std::clamp(u, du.lo, du.hi);
    v = std::clamp(v, dv.lo, dv.hi);
}

void CSpaceSliceView::draw() {
    QImage grid(static_cast<int>(nu_), static_cast<int>(nv_), QImage::Format_RGB32);
    const QRgb colours[3] = {colour(mm::Classification::Safe).rgb(),
                             colour(mm::Classification::Prohibited).rgb(),
                             colour(mm::Classification::Contact).rgb()};
    for (std::size_t j = 0; j < nv_; ++j) {
        auto* row = reinterpret_cast<QRgb*>(grid.scanLine(static_cast<int>(nv_ - 1 - j)));
        for (std::size_t i = 0; i < nu_; ++i)
            row[i] = colours[static_cast<int>(grid_[j * nu_ + i])];
    }
    QImage image = grid.scaled(size(), Qt::IgnoreAspectRatio, Qt::FastTransformation);
    QPainter painter(&image);
    const mm::Configuration& q = model_->configuration();
    const QPoint c = pixelOf(q[u_], q[v_]);
    painter.setPen(QPen(QColor(20, 20, 20), 1));
    painter.drawLine(0, c.y(), image.width(), c.y());
    painter.drawLine(c.x(), 0, c.x(), image.height());
    painter.setPen(QPen(QColor(20, 20, 20), 2));
    painter.drawEllipse(c, 5, 5);
    const mm::Scene& scene = model_->scene();
    painter.setPen(QColor(0, 0, 0));
    painter.drawText(6, image.height() - 6,
                     QString::fromStdString(scene.dofs[u_].fullName + " →   ↑ " +
                                            scene.dofs[v_].fullName +
                                            (model_->map() ? "" : "   (no map: direct test)")));
    painter.end();
    setImage(image);
}

void CSpaceSliceView::mousePressEvent(QMouseEvent* event) {
    double u = 0, v = 0;
    valuesAt(event->position().toPoint(), u, v);
    mm::Configuration q = model_->configuration();
    q[u_] = u;
    q[v_] = v;
    model_->requestMove(q);
    event->accept();
}

} // namespace orienteer::ui
