#pragma once
// The C-space obstacle over three chosen DOFs as a contoured surface (thesis Figure 6.7): the
// map is sampled on a regular grid over the three DOFs' whole ranges, every other DOF fixed at
// the current configuration, and the zero level of the sampled field is contoured by VTK
// (flying edges) and rendered off-screen with an orbiting camera.
//
// The field is the map's own (CSpaceMap::sampleField): a precise map's potential (negative
// inside, so the surface is the contact surface, linearly interpolated between samples) or, for
// any other map, the classification coded +1 safe, −1/3 contact, −1 prohibited (the surface then
// separates safe samples from the rest). The grid is padded with one layer of "far outside" values
// so the surface is closed by caps where the obstacle meets the edge of the DOF box.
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

using BatchClassifier = mapmakers::BatchClassifier;
using SampledField = mapmakers::SampledField;

/// The grid over three of the scene's DOFs (`dofs`), each over its whole range, n points a side.
mapmakers::FieldGrid fieldGrid(const std::vector<mapmakers::Dof>& dofs,
                               std::array<std::size_t, 3> axes, std::size_t n);

/// The map's field over that grid (CSpaceMap::sampleField: the potential of a precise map, the
/// coded classification of any other).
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
