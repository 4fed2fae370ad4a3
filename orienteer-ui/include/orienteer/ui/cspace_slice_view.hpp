#pragma once
// The C-space slice view (issue 8; no thesis anchor): the map sliced through the current
// configuration over two chosen DOFs (CSpaceMap::sampleSlice), drawn as an image of safe /
// prohibited / contact colours (those of the ClassificationIndicator, lightened for safe) with
// a crosshair at the current configuration. u runs left to right, v bottom to top, each over
// its DOF's whole range. A click requests a move there through the ConfigurationModel, so act
// solid is respected.
//
// Without a map the view samples the direct interference test instead (clearly labelled, and
// at a coarser resolution: every sample is an FCL query).
#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/configuration.hpp"
#include "orienteer/ui/image_view.hpp"

#include <QPoint>

#include <cstddef>
#include <vector>

namespace orienteer::ui {

class ConfigurationModel;

class CSpaceSliceView : public ImageView {
    Q_OBJECT
  public:
    /// Follows `model` (which must outlive the view); axes default to DOFs 0 and 1.
    explicit CSpaceSliceView(ConfigurationModel* model, QWidget* parent = nullptr);

    /// Chooses the two DOFs (distinct, < dimension; std::invalid_argument otherwise).
    void setAxes(std::size_t u, std::size_t v);
    std::size_t uDof() const { return u_; }
    std::size_t vDof() const { return v_; }
    /// Samples along each axis: with a map up to 512, without one up to 128.
    std::size_t samplesU() const { return nu_; }
    std::size_t samplesV() const { return nv_; }
    /// The sampled classification at sample (i, j), j counted from v's lo end.
    mapmakers::Classification sample(std::size_t i, std::size_t j) const {
        return grid_[j * nu_ + i];
    }

    /// Pixel of (u, v) values in the current image, and back.
    QPoint pixelOf(double u, double v) const;
    void valuesAt(QPoint pixel, double& u, double& v) const;

    static QColor colour(mapmakers::Classification c);

  protected:
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

  private:
    /// Resamples when the slice plane (DOFs other than u, v), the map or the size changed.
    void refreshSlice();
    void resample();
    void draw();

    ConfigurationModel* model_;
    std::size_t u_ = 0, v_ = 1;
    std::size_t nu_ = 0, nv_ = 0;
    std::vector<mapmakers::Classification> grid_;
    mapmakers::Configuration plane_; ///< the configuration the grid was sampled through
    const void* sampledMap_ = nullptr;
    bool sampled_ = false;
};

} // namespace orienteer::ui
