#pragma once
// The C-space obstacle over three chosen DOFs as a contoured surface (thesis Figure 6.7): the
// map is sampled on a regular grid over the three DOFs' whole ranges, every other DOF fixed at
// the current configuration, and the zero level of the sampled field is contoured by VTK
// (flying edges) and rendered off-screen with an orbiting camera.
//
// The field is the obstacle's potential for a PreciseMap (negative inside, so the surface is the
// contact surface, linearly interpolated between samples) and, for any other map, the
// classification coded +1 safe, −1/3 contact, −1 prohibited (the surface then separates safe
// samples from the rest). The grid is padded with one layer of "far outside" values so the
// surface is closed by caps where the obstacle meets the edge of the DOF box.
//
// Drawn in the unit cube: DOF axis k's range [lo, hi] maps to [0, 1] (so a rotation and a
// translation get the same length on screen); u along x, v along y, w along z (up). A marker
// ball and three crosshair lines through it show the current configuration.
#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <QColor>
#include <QImage>
#include <QPoint>
#include <QPointF>
#include <QSize>

#include <Eigen/Core>

#include <vtkSmartPointer.h>

#include <array>
#include <functional>
#include <memory>
#include <span>
#include <vector>

class vtkActor;
class vtkPolyData;

namespace orienteer::ui {

class OffscreenRenderer;

/// Classifies configurations back to back (as CSpaceMap::classifyBatch).
using BatchClassifier =
    std::function<void(std::span<const double>, std::span<mapmakers::Classification>)>;

/// A field sampled at n^3 grid points over three DOFs, u fastest: point (a, b, c) is at
/// lo + a (hi − lo) / (n − 1) on each axis.
struct SampledField {
    std::array<std::size_t, 3> dofs{};
    std::size_t n = 0;
    std::vector<double> values;
    double at(std::size_t a, std::size_t b, std::size_t c) const {
        return values[(c * n + b) * n + a];
    }
};

/// The potential of a PreciseMap (negative inside), or the coded classification of any other
/// map. The potential is sampled by interval pruning (an octree over the grid): it is exact at
/// every point next to a point of the other sign (all the contour reads); elsewhere the value is
/// a bound of the right sign beyond the contact band, so classify's answer follows from every
/// value either way.
SampledField sampleField(const mapmakers::CSpaceMap& map, const std::vector<mapmakers::Dof>& dofs,
                         std::span<const double> base, std::array<std::size_t, 3> axes,
                         std::size_t n);
/// The coded classification through an arbitrary classifier (e.g. the interference test).
SampledField sampleField(const BatchClassifier& classify, const std::vector<mapmakers::Dof>& dofs,
                         std::span<const double> base, std::array<std::size_t, 3> axes,
                         std::size_t n);

class CSpaceSurface {
  public:
    /// Throws RenderError when off-screen rendering is unavailable.
    explicit CSpaceSurface(QSize size);
    ~CSpaceSurface();
    CSpaceSurface(const CSpaceSurface&) = delete;
    CSpaceSurface& operator=(const CSpaceSurface&) = delete;

    /// Contours `field` (its DOFs' ranges come from `dofs`, the scene's).
    void setField(const SampledField& field, const std::vector<mapmakers::Dof>& dofs);
    /// Moves the marker and crosshair to q (the scene's full configuration).
    void setMarker(std::span<const double> q);

    /// The oblique view of the whole cube.
    void resetCamera();
    /// Looks head-on along DOF axis 0, 1 or 2 of the field (parallel projection; the cube fills
    /// 1/1.1 of the image height, centred). Along axis 2, axis 0 runs right and axis 1 up.
    void viewAlong(int axis);
    /// Orbits by a mouse drag in pixels; zooms by a factor (> 1 magnifies).
    void orbit(QPoint pixels);
    void zoom(double factor);

    /// Renders at `size`, with the DOF names written at the ends of the axes.
    QImage render(QSize size);

    /// Where a unit-cube point appears in the last rendered image (pixels, top-left origin).
    QPointF project(const Eigen::Vector3d& unit) const;
    /// The unit-cube point of a value on field axis k.
    double unitOf(int k, double value) const;
    std::size_t triangles() const;

    static QColor surfaceColour();
    static QColor backgroundColour();

  private:
    std::unique_ptr<OffscreenRenderer> renderer_;
    vtkSmartPointer<vtkActor> surface_, marker_, crosshair_, cube_;
    vtkSmartPointer<vtkPolyData> crosshairLines_;
    std::array<double, 3> lo_{0, 0, 0}, hi_{1, 1, 1};
    std::array<std::size_t, 3> dofs_{0, 1, 2};
    std::array<std::string, 3> names_;
    std::size_t triangles_ = 0;
};

} // namespace orienteer::ui
