#pragma once
// A widget that shows one QImage 1:1 (docs/architecture.md "Rendering": every picture is rendered
// off-screen and shown by a Qt widget). The workspace and C-space slice views build on it.
#include <QImage>
#include <QWidget>

namespace orienteer::ui {

class ImageView : public QWidget {
    Q_OBJECT
  public:
    explicit ImageView(QWidget* parent = nullptr);

    /// Shows `image` from the widget's top-left corner, unscaled; schedules a repaint.
    void setImage(const QImage& image);
    const QImage& image() const { return image_; }

    /// The image's size (a null image asks for nothing).
    QSize sizeHint() const override;

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    QImage image_;
};

} // namespace orienteer::ui
