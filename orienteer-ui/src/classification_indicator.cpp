#include "orienteer/ui/classification_indicator.hpp"

#include <QString>

namespace orienteer::ui {

ClassificationIndicator::ClassificationIndicator(QWidget* parent) : QLabel(parent) {
    setAlignment(Qt::AlignCenter);
    setMinimumWidth(130);
    setAutoFillBackground(true);
    QFont f = font();
    f.setBold(true);
    f.setPointSizeF(f.pointSizeF() * 1.3);
    setFont(f);
    setClassification(mapmakers::Classification::Safe);
}

QColor ClassificationIndicator::colour(mapmakers::Classification c) {
    switch (c) {
    case mapmakers::Classification::Safe:
        return QColor(40, 160, 60);
    case mapmakers::Classification::Prohibited:
        return QColor(200, 30, 30);
    case mapmakers::Classification::Contact:
        return QColor(240, 170, 0);
    }
    return QColor(128, 128, 128);
}

void ClassificationIndicator::setUnknown() {
    known_ = false;
    setStyleSheet("QLabel { background-color: #808080; color: #ffffff; padding: 4px 12px; "
                  "border-radius: 4px; }");
    setText("unknown");
}

void ClassificationIndicator::setClassification(mapmakers::Classification c) {
    known_ = true;
    classification_ = c;
    const QColor fill = colour(c);
    const QColor ink =
        c == mapmakers::Classification::Contact ? QColor(0, 0, 0) : QColor(255, 255, 255);
    setStyleSheet(QString("QLabel { background-color: %1; color: %2; padding: 4px 12px; "
                          "border-radius: 4px; }")
                      .arg(fill.name(), ink.name()));
    setText(QString::fromUtf8(std::string(mapmakers::toString(c)).c_str()));
}

} // namespace orienteer::ui
