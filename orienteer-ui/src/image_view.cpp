#include "orienteer/ui/image_view.hpp"

#include <QPaintEvent>
#include <QPainter>

namespace orienteer::ui {

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
    // paintEvent covers every pixel it owns; the area beyond the image gets the palette's window
    // colour.
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void ImageView::setImage(const QImage& image) {
    const bool resized = image.size() != image_.size();
    image_ = image;
    if (resized) updateGeometry();
    update();
}

QSize ImageView::sizeHint() const {
    return image_.isNull() ? QSize(0, 0) : image_.size();
}

void ImageView::paintEvent(QPaintEvent* event) {
    QPainter painter(this);
    const QRect area = event->rect();
    painter.fillRect(area, palette().window());
    if (!image_.isNull()) painter.drawImage(QPoint(0, 0), image_);
}

} // namespace orienteer::ui
