#pragma once
// Known scenes for the rendering tests, with the pixel geometry worked out independently of VTK:
// a parallel camera looking down -z at (cx, cy) with parallel scale s shows world y in
// [cy - s, cy + s] over the image height H, so k = H / (2 s) pixels a unit, and world (x, y)
// lands at column W/2 + k (x - cx), row H/2 - k (y - cy) (rows counted from the top).
#include "orienteer/ui/offscreen_renderer.hpp"

#include <QColor>
#include <QImage>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace orienteer::test {

struct FlatSquare {
    double x0, y0, x1, y1; ///< world rectangle at z = 0
    QColor colour;
};

/// Adds an unlit (ambient 1, diffuse 0) rectangle so its pixels have exactly its colour.
inline vtkActor* addFlatSquare(vtkRenderer* renderer, const FlatSquare& square) {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(square.x0, square.y0, 0);
    plane->SetPoint1(square.x1, square.y0, 0);
    plane->SetPoint2(square.x0, square.y1, 0);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    property->SetColor(square.colour.redF(), square.colour.greenF(), square.colour.blueF());
    property->SetAmbient(1);
    property->SetDiffuse(0);
    property->SetSpecular(0);
    renderer->AddActor(actor);
    return actor;
}

/// Looks head-on down -z at (cx, cy), showing world y in [cy - scale, cy + scale].
inline void lookHeadOn(vtkRenderer* renderer, double cx, double cy, double scale) {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(cx, cy, 0);
    camera->SetPosition(cx, cy, 10);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelScale(scale);
    renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
}

inline void setBackground(vtkRenderer* renderer, const QColor& colour) {
    renderer->SetBackground(colour.redF(), colour.greenF(), colour.blueF());
}

/// The pixel rectangle [left, right) x [top, bottom) that a world rectangle covers under
/// lookHeadOn(cx, cy, scale) in a W x H image (edges must fall on pixel boundaries).
struct PixelRect {
    int left, top, right, bottom;
    int area() const { return (right - left) * (bottom - top); }
    bool contains(int col, int row) const {
        return col >= left && col < right && row >= top && row < bottom;
    }
};

inline PixelRect expectedPixels(const FlatSquare& s, QSize image, double cx, double cy,
                                double scale) {
    const double k = image.height() / (2 * scale);
    auto boundary = [](double v) {
        if (std::abs(v - std::round(v)) > 1e-9)
            throw std::logic_error("test scene edge falls inside a pixel: " + std::to_string(v));
        return static_cast<int>(std::lround(v));
    };
    auto col = [&](double x) { return boundary(image.width() / 2.0 + k * (x - cx)); };
    auto row = [&](double y) { return boundary(image.height() / 2.0 - k * (y - cy)); };
    return {col(s.x0), row(s.y1), col(s.x1), row(s.y0)};
}

/// Colour of a pixel, alpha ignored.
inline QColor rgbAt(const QImage& image, int col, int row) {
    return QColor(image.pixel(col, row)).toRgb();
}

} // namespace orienteer::test
