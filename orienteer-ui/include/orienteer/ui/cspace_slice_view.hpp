#pragma once
// The C-space slice view (issue 8; no thesis anchor): the map sliced through the current
// configuration over two chosen DOFs (CSpaceMap::sampleSlice), drawn as an image of safe /
// prohibited / contact colours (those of the ClassificationIndicator, lightened for safe) with
// a crosshair at the current configuration. u runs left to right, v bottom to top, each over
// its DOF's whole range. A click requests a move there through the ConfigurationModel, so act
// solid is respected.
//
// The map samples the slice itself (CSpaceMap::sampleSlice: a precise map by interval pruning,
// a quadtree of pixel blocks identical to per-pixel classification).
// Without a map the view samples the direct interference test instead (clearly labelled, and
// at a coarser resolution: every sample is an FCL query); without either it says so.
//
// Optionally (context menu, or setSurfaceDof) the view shows the map over three DOFs — u, v and
// a third w — as the contoured C-obstacle surface of thesis Figure 6.7 (CSpaceSurface), with a
// marker at the current configuration; dragging then orbits the camera, the wheel zooms.
//
// Over the 2-D slice the Plan panel draws a planned path — each short-way segment projected onto
// (u, v), cut where it crosses a periodic seam (periodic.hpp splitAtSeams) so a path round
// through ±π leaves at one edge and comes back at the other — and, after a proof that no path
// exists, the wall of the proof: its prohibited cells that meet the slice plane. Drive mode
// (docs/ui.md "Drive mode") draws the drive's trajectory the same way in its own colour.
#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/motion/plan.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/ui/image_view.hpp"

#include <QPoint>
#include <QPointF>

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

class QPainter;

namespace orienteer::ui {

class ConfigurationModel;
class CSpaceSurface;

class CSpaceSliceView : public ImageView {
    Q_OBJECT
  public:
    /// Follows `model` (which must outlive the view); axes default to DOFs 0 and 1.
    explicit CSpaceSliceView(ConfigurationModel* model, QWidget* parent = nullptr);
    ~CSpaceSliceView() override;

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

    /// Pixel of (u, v) values in the current image (inside it: a value at its range's end is on
    /// the edge pixel), and back.
    QPoint pixelOf(double u, double v) const;
    void valuesAt(QPoint pixel, double& u, double& v) const;

    static QColor colour(mapmakers::Classification c);

    /// The path overlay (waypoints in C-space order; fewer than two: none).
    void setPath(std::vector<std::vector<double>> path);
    const std::vector<std::vector<double>>& path() const { return path_; }
    /// The wall overlay: boxes of C-space, drawn where they meet the slice plane (empty: none).
    void setWall(std::vector<mapmakers::CellBox> wall);
    const std::vector<mapmakers::CellBox>& wall() const { return wall_; }
    static QColor pathColour();
    static QColor wallColour();
    /// The Drive mode trajectory overlay: the states a drive passed through, in order (fewer
    /// than two: none).
    void setTrajectory(std::vector<std::vector<double>> states);
    const std::vector<std::vector<double>>& trajectory() const { return trajectory_; }
    static QColor trajectoryColour();

    /// Shows the 3-D surface over u, v and w (w distinct from both, < dimension;
    /// std::invalid_argument otherwise), or the 2-D slice again for nullopt. setAxes keeps the
    /// mode (a w equal to the new u or v leaves it).
    void setSurfaceDof(std::optional<std::size_t> w);
    std::optional<std::size_t> surfaceDof() const { return w_; }
    /// The surface picture while in 3-D mode (null otherwise), e.g. to point its camera.
    CSpaceSurface* surface() const { return surface_.get(); }
    /// Samples a side of the 3-D grid: with a map 56, without one (FCL queries) 20.
    std::size_t surfaceSamples() const;
    /// Renders the 3-D picture again (after moving its camera).
    void redrawSurface();

  protected:
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

  private:
    /// Resamples when the slice plane (DOFs other than u, v), the map or the size changed.
    void refreshSlice();
    void resample();
    void draw();
    void drawOverlays(QPainter& painter) const;
    /// A polyline through C-space states, each short-way segment projected onto (u, v) and cut
    /// at periodic seams; `markPoints`: a dot at each state (a plan's waypoints).
    void drawPolyline(QPainter& painter, const std::vector<std::vector<double>>& points,
                      const QColor& colour, bool markPoints) const;
    /// Pixel position (not rounded) of (u, v) in the current image.
    QPointF pointOf(double u, double v) const;
    void refreshSurface();
    bool canClassify() const;

    ConfigurationModel* model_;
    std::size_t u_ = 0, v_ = 1;
    std::size_t nu_ = 0, nv_ = 0;
    std::vector<mapmakers::Classification> grid_;
    mapmakers::Configuration plane_; ///< the configuration the grid was sampled through
    const void* sampledMap_ = nullptr;
    bool sampled_ = false;
    bool messageShown_ = false; ///< the image is the "nothing to classify with" message
    // 3-D mode.
    std::optional<std::size_t> w_;
    std::unique_ptr<CSpaceSurface> surface_;
    mapmakers::Configuration surfacePlane_;
    const void* surfaceMap_ = nullptr;
    bool surfaceSampled_ = false;
    QPoint lastMouse_;
    std::vector<std::vector<double>> path_;
    std::vector<mapmakers::CellBox> wall_;
    std::vector<std::vector<double>> trajectory_;
};

} // namespace orienteer::ui
