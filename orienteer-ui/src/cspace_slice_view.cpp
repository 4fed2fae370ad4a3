#include "orienteer/ui/cspace_slice_view.hpp"

#include "orienteer/mapmakers/periodic.hpp"
#include "orienteer/ui/classification_indicator.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_surface.hpp"

#include <QContextMenuEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QResizeEvent>
#include <QWheelEvent>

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
        surfaceSampled_ = false;
        refreshSlice();
    });
    setToolTip("C-space slice through the current configuration; click to move there "
               "(right-click: 3-D surface over a third DOF)");
}

CSpaceSliceView::~CSpaceSliceView() = default;

bool CSpaceSliceView::canClassify() const {
    return model_->map() || model_->checkerError().empty();
}

QColor CSpaceSliceView::colour(mm::Classification c) {
    if (c == mm::Classification::Safe) return QColor(200, 235, 200);
    return ClassificationIndicator::colour(c);
}

QColor CSpaceSliceView::pathColour() {
    return QColor(20, 70, 210);
}

QColor CSpaceSliceView::wallColour() {
    return QColor(120, 30, 150);
}

void CSpaceSliceView::setPath(std::vector<std::vector<double>> path) {
    path_ = std::move(path);
    refreshSlice();
}

QColor CSpaceSliceView::trajectoryColour() {
    return QColor(230, 110, 0);
}

void CSpaceSliceView::setTrajectory(std::vector<std::vector<double>> states) {
    trajectory_ = std::move(states);
    refreshSlice();
}

void CSpaceSliceView::setWall(std::vector<mm::CellBox> wall) {
    wall_ = std::move(wall);
    refreshSlice();
}

void CSpaceSliceView::setAxes(std::size_t u, std::size_t v) {
    const std::size_t n = model_->scene().dimension();
    if (u >= n || v >= n || u == v)
        throw std::invalid_argument("slice axes must be two different DOFs of the scene");
    u_ = u;
    v_ = v;
    if (w_ && (*w_ == u || *w_ == v)) w_.reset();
    sampled_ = false;
    surfaceSampled_ = false;
    refreshSlice();
}

void CSpaceSliceView::setSurfaceDof(std::optional<std::size_t> w) {
    if (w && (*w >= model_->scene().dimension() || *w == u_ || *w == v_))
        throw std::invalid_argument("the 3-D slice's third axis must be a DOF other than the two "
                                    "across and up");
    w_ = w;
    surfaceSampled_ = false;
    sampled_ = false;
    if (!w_) surface_.reset();
    refreshSlice();
}

std::size_t CSpaceSliceView::surfaceSamples() const {
    return model_->map() ? 56 : 20;
}

void CSpaceSliceView::resizeEvent(QResizeEvent* event) {
    ImageView::resizeEvent(event);
    sampled_ = false;
    refreshSlice();
}

void CSpaceSliceView::refreshSlice() {
    if (u_ == v_ || width() < 2 || height() < 2) return;
    if (w_) return refreshSurface();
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
    if (const auto& map = model_->map()) {
        map->sampleSlice(plane_.values, u, v, grid_);
    } else if (canClassify()) {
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
    // A value at its range's end (a periodic DOF on its seam, ±π) is on the image's last pixel.
    return QPoint(std::clamp(static_cast<int>(std::floor(fu * width())), 0, width() - 1),
                  std::clamp(static_cast<int>(std::floor((1 - fv) * height())), 0, height() - 1));
}

QPointF CSpaceSliceView::pointOf(double u, double v) const {
    const mm::Dof& du = model_->scene().dofs[u_];
    const mm::Dof& dv = model_->scene().dofs[v_];
    const double fu = du.hi > du.lo ? (u - du.lo) / (du.hi - du.lo) : 0.5;
    const double fv = dv.hi > dv.lo ? (v - dv.lo) / (dv.hi - dv.lo) : 0.5;
    return QPointF(fu * width(), (1 - fv) * height());
}

void CSpaceSliceView::drawOverlays(QPainter& painter) const {
    const mm::Configuration& q = model_->configuration();
    // The wall's cells that meet the slice plane: every DOF but u and v inside the cell.
    painter.setPen(Qt::NoPen);
    painter.setBrush(wallColour());
    for (const mm::CellBox& box : wall_) {
        if (box.lo.size() != q.size()) continue;
        bool meets = true;
        for (std::size_t k = 0; k < q.size() && meets; ++k)
            if (k != u_ && k != v_) meets = box.lo[k] <= q[k] && q[k] <= box.hi[k];
        if (meets)
            painter.drawRect(
                QRectF(pointOf(box.lo[u_], box.hi[v_]), pointOf(box.hi[u_], box.lo[v_])));
    }
    painter.setBrush(Qt::NoBrush);
    drawPolyline(painter, trajectory_, trajectoryColour(), false);
    drawPolyline(painter, path_, pathColour(), true);
}

void CSpaceSliceView::drawPolyline(QPainter& painter,
                                   const std::vector<std::vector<double>>& points,
                                   const QColor& colour, bool markPoints) const {
    if (points.size() < 2) return;
    const std::vector<mm::Dof>& dofs = model_->scene().dofs;
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.setPen(QPen(colour, 3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
        for (const mm::SegmentPiece& piece : mm::splitAtSeams(dofs, points[i], points[i + 1]))
            painter.drawLine(pointOf(piece.from[u_], piece.from[v_]),
                             pointOf(piece.to[u_], piece.to[v_]));
    if (!markPoints) return;
    painter.setBrush(colour);
    for (const auto& w : points)
        painter.drawEllipse(pointOf(w[u_], w[v_]), 3, 3);
    painter.setBrush(Qt::NoBrush);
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
    if (!canClassify()) {
        // The message does not depend on the configuration: drawn once a size.
        if (image().size() == size() && messageShown_) return;
        messageShown_ = true;
        QImage image(size(), QImage::Format_RGB32);
        image.fill(QColor(210, 210, 210));
        QPainter painter(&image);
        painter.setPen(QColor(0, 0, 0));
        painter.drawText(image.rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
                         "No C-space slice: this scene has no map and no interference test "
                         "(" +
                             QString::fromStdString(model_->checkerError()) +
                             "). Build a map to see it.");
        painter.end();
        setImage(image);
        return;
    }
    messageShown_ = false;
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
    drawOverlays(painter);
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

void CSpaceSliceView::refreshSurface() {
    if (!canClassify()) {
        draw(); // the "nothing to show" message
        return;
    }
    const mm::Scene& scene = model_->scene();
    const mm::Configuration& q = model_->configuration();
    bool same =
        surfaceSampled_ && surfaceMap_ == model_->map().get() && surfacePlane_.size() == q.size();
    for (std::size_t i = 0; same && i < q.size(); ++i)
        if (i != u_ && i != v_ && i != *w_ && surfacePlane_[i] != q[i]) same = false;
    if (!surface_) surface_ = std::make_unique<CSpaceSurface>(size());
    if (!same) {
        const std::array<std::size_t, 3> axes{u_, v_, *w_};
        surfacePlane_ = q;
        if (const auto& map = model_->map()) {
            surface_->setField(sampleField(*map, scene.dofs, q.values, axes, surfaceSamples()),
                               scene.dofs);
        } else {
            const std::size_t n = scene.dimension();
            const BatchClassifier direct = [this, n](std::span<const double> configs,
                                                     std::span<mm::Classification> out) {
                mm::Configuration c = model_->configuration();
                for (std::size_t i = 0; i < out.size(); ++i) {
                    std::copy_n(configs.begin() + static_cast<std::ptrdiff_t>(i * n), n,
                                c.values.begin());
                    out[i] = model_->classify(c);
                }
            };
            surface_->setField(sampleField(direct, scene.dofs, q.values, axes, surfaceSamples()),
                               scene.dofs);
        }
        surfaceMap_ = model_->map().get();
        surfaceSampled_ = true;
    }
    surface_->setMarker(q.values);
    redrawSurface();
}

void CSpaceSliceView::redrawSurface() {
    if (!surface_) return;
    messageShown_ = false;
    QImage image = surface_->render(size());
    QPainter painter(&image);
    painter.setPen(QColor(0, 0, 0));
    painter.drawText(6, image.height() - 6,
                     QString(model_->map() ? "C-obstacle surface (drag to orbit)"
                                           : "C-obstacle surface, no map: direct test, coarse"));
    painter.end();
    setImage(image);
}

void CSpaceSliceView::mouseMoveEvent(QMouseEvent* event) {
    if (!w_ || !surface_ || !(event->buttons() & Qt::LeftButton)) return;
    const QPoint now = event->position().toPoint();
    surface_->orbit(now - lastMouse_);
    lastMouse_ = now;
    redrawSurface();
    event->accept();
}

void CSpaceSliceView::wheelEvent(QWheelEvent* event) {
    if (!w_ || !surface_) return;
    const double notches = event->angleDelta().y() / 120.0;
    if (notches != 0) {
        surface_->zoom(std::pow(1.15, notches));
        redrawSurface();
    }
    event->accept();
}

void CSpaceSliceView::contextMenuEvent(QContextMenuEvent* event) {
    const mm::Scene& scene = model_->scene();
    QMenu menu(this);
    QAction* flat = menu.addAction("2-D slice");
    flat->setCheckable(true);
    flat->setChecked(!w_);
    connect(flat, &QAction::triggered, this, [this] { setSurfaceDof(std::nullopt); });
    for (std::size_t w = 0; w < scene.dimension(); ++w) {
        if (w == u_ || w == v_) continue;
        QAction* a =
            menu.addAction(QString::fromStdString("3-D surface with " + scene.dofs[w].fullName));
        a->setCheckable(true);
        a->setChecked(w_ == w);
        connect(a, &QAction::triggered, this, [this, w] {
            try {
                setSurfaceDof(w);
            } catch (const std::exception& e) {
                // No off-screen rendering: stay with (or go back to) the 2-D slice, and say why.
                setSurfaceDof(std::nullopt);
                setToolTip(QString("3-D surface unavailable: ") + e.what());
            }
        });
    }
    if (w_ && surface_) {
        menu.addSeparator();
        connect(menu.addAction("Reset view"), &QAction::triggered, this, [this] {
            surface_->resetCamera();
            redrawSurface();
        });
        const std::string names[3] = {scene.dofs[u_].fullName, scene.dofs[v_].fullName,
                                      scene.dofs[*w_].fullName};
        for (int k = 0; k < 3; ++k)
            connect(menu.addAction(QString::fromStdString("Look along " + names[k])),
                    &QAction::triggered, this, [this, k] {
                        surface_->viewAlong(k);
                        redrawSurface();
                    });
    }
    menu.exec(event->globalPos());
    event->accept();
}

void CSpaceSliceView::mousePressEvent(QMouseEvent* event) {
    lastMouse_ = event->position().toPoint();
    if (w_ || event->button() != Qt::LeftButton) {
        event->accept();
        return;
    }
    double u = 0, v = 0;
    valuesAt(event->position().toPoint(), u, v);
    mm::Configuration q = model_->configuration();
    q[u_] = u;
    q[v_] = v;
    model_->requestMove(q);
    event->accept();
}

} // namespace orienteer::ui
