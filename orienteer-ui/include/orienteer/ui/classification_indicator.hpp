#pragma once
// The membership-test indicator of thesis ch. 4 / Figure 7.1: the word of the current
// configuration's classification on its colour — safe green, prohibited red, contact amber.
#include "orienteer/mapmakers/classification.hpp"

#include <QColor>
#include <QLabel>

namespace orienteer::ui {

class ClassificationIndicator : public QLabel {
    Q_OBJECT
  public:
    explicit ClassificationIndicator(QWidget* parent = nullptr);

    void setClassification(mapmakers::Classification c);
    /// Nothing can classify the configuration (no map, and the scene has shapes the direct
    /// interference test cannot represent): grey "unknown" — never a guess of "safe".
    void setUnknown();
    bool known() const { return known_; }
    mapmakers::Classification classification() const { return classification_; }

    /// The fill colour of each classification (the widget's background).
    static QColor colour(mapmakers::Classification c);

  private:
    mapmakers::Classification classification_ = mapmakers::Classification::Safe;
    bool known_ = true;
};

} // namespace orienteer::ui
