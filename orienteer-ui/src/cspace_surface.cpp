#include "orienteer/ui/cspace_surface.hpp"

#include "orienteer/ui/classification_indicator.hpp"
#include "orienteer/ui/offscreen_renderer.hpp"

#include <QFontMetrics>
#include <QPainter>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

namespace {
const double kUnitMargin = 1.1; // viewAlong: the cube's side is 1/1.1 of the image height
} // namespace

mm::FieldGrid fieldGrid(const std::vector<mm::Dof>& dofs, std::array<std::size_t, 3> axes,
                        std::size_t n) {
    mm::FieldGrid grid{axes, {}, {}, n};
    for (std::size_t k = 0; k < 3; ++k)
        if (axes[k] < dofs.size()) {
            grid.lo[k] = dofs[axes[k]].lo;
            grid.hi[k] = dofs[axes[k]].hi;
        }
    return grid;
}

SampledField sampleField(const mm::CSpaceMap& map, const std::vector<mm::Dof>& dofs,
                         std::span<const double> base, std::array<std::size_t, 3> axes,
                         std::size_t n) {
    return map.sampleField(base, fieldGrid(dofs, axes, n));
}

SampledField sampleField(const BatchClassifier& classify, const std::vector<mm::Dof>& dofs,
                         std::span<const double> base, std::array<std::size_t, 3> axes,
                         std::size_t n) {
    return mm::sampleClassificationField(classify, dofs.size(), base, fieldGrid(dofs, axes, n));
}

CSpaceSurface::CSpaceSurface(QSize size) : renderer_(std::make_unique<OffscreenRenderer>(size)) {
    vtkRenderer* r = renderer_->renderer();
    const QColor bg = backgroundColour();
    r->SetBackground(bg.redF(), bg.greenF(), bg.blueF());

    auto flat = [](vtkActor* a, double grey, double width) {
        a->GetProperty()->SetColor(grey, grey, grey);
        a->GetProperty()->SetAmbient(1);
        a->GetProperty()->SetDiffuse(0);
        a->GetProperty()->SetLineWidth(width);
    };
    vtkNew<vtkOutlineSource> box;
    box->SetBounds(0, 1, 0, 1, 0, 1);
    vtkNew<vtkPolyDataMapper> boxMapper;
    boxMapper->SetInputConnection(box->GetOutputPort());
    cube_ = vtkSmartPointer<vtkActor>::New();
    cube_->SetMapper(boxMapper);
    flat(cube_, 0.25, 1.5);
    r->AddActor(cube_);

    surface_ = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> surfaceMapper;
    surfaceMapper->SetInputData(vtkNew<vtkPolyData>());
    surface_->SetMapper(surfaceMapper);
    const QColor c = surfaceColour();
    surface_->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
    surface_->GetProperty()->SetAmbient(0.25);
    surface_->GetProperty()->SetDiffuse(0.75);
    surface_->GetProperty()->SetSpecular(0.15);
    r->AddActor(surface_);

    vtkNew<vtkSphereSource> ball;
    ball->SetRadius(0.022);
    ball->SetThetaResolution(24);
    ball->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> ballMapper;
    ballMapper->SetInputConnection(ball->GetOutputPort());
    marker_ = vtkSmartPointer<vtkActor>::New();
    marker_->SetMapper(ballMapper);
    marker_->GetProperty()->SetColor(0.05, 0.05, 0.05);
    r->AddActor(marker_);

    crosshairLines_ = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPolyDataMapper> lineMapper;
    lineMapper->SetInputData(crosshairLines_);
    crosshair_ = vtkSmartPointer<vtkActor>::New();
    crosshair_->SetMapper(lineMapper);
    flat(crosshair_, 0.08, 1);
    r->AddActor(crosshair_);
    resetCamera();
}

CSpaceSurface::~CSpaceSurface() = default;

QColor CSpaceSurface::surfaceColour() {
    return ClassificationIndicator::colour(mm::Classification::Prohibited);
}

QColor CSpaceSurface::backgroundColour() {
    return QColor(236, 240, 236);
}

double CSpaceSurface::unitOf(int k, double value) const {
    const double lo = lo_[static_cast<std::size_t>(k)], hi = hi_[static_cast<std::size_t>(k)];
    return hi > lo ? (value - lo) / (hi - lo) : 0.5;
}

std::size_t CSpaceSurface::triangles() const {
    return triangles_;
}

void CSpaceSurface::setField(const SampledField& field, const std::vector<mm::Dof>& dofs) {
    const std::size_t n = field.n;
    if (n < 2 || field.values.size() != n * n * n)
        throw std::invalid_argument("CSpaceSurface: the field must hold n^3 values, n >= 2");
    dofs_ = field.dofs;
    for (std::size_t k = 0; k < 3; ++k) {
        lo_[k] = dofs.at(dofs_[k]).lo;
        hi_[k] = dofs.at(dofs_[k]).hi;
        names_[k] = dofs.at(dofs_[k]).fullName;
    }
    // One padding layer all round, far outside: the surface closes at the DOF box's faces
    // (interpolation puts the cap within a hair of the face).
    double scale = 0;
    for (double v : field.values)
        if (std::isfinite(v)) scale = std::max(scale, std::abs(v));
    const double outside = 1e6 * (scale > 0 ? scale : 1);
    const std::size_t p = n + 2;
    vtkNew<vtkDoubleArray> values;
    values->SetNumberOfTuples(static_cast<vtkIdType>(p * p * p));
    double* out = values->GetPointer(0);
    for (std::size_t c = 0; c < p; ++c)
        for (std::size_t b = 0; b < p; ++b)
            for (std::size_t a = 0; a < p; ++a) {
                const bool pad =
                    a == 0 || b == 0 || c == 0 || a == p - 1 || b == p - 1 || c == p - 1;
                double v = pad ? outside : field.at(a - 1, b - 1, c - 1);
                if (!std::isfinite(v)) v = outside;
                *out++ = v;
            }
    vtkNew<vtkImageData> image;
    const int pi = static_cast<int>(p);
    image->SetDimensions(pi, pi, pi);
    const double h = 1.0 / static_cast<double>(n - 1);
    image->SetSpacing(h, h, h);
    image->SetOrigin(-h, -h, -h);
    image->GetPointData()->SetScalars(values);
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputData(image);
    contour->SetValue(0, 0);
    // Normals from the triangles, not the field's gradient: a map's field may be exact only near
    // the surface (PreciseMap::sampleField), and the caps meet the surface at a crease.
    contour->ComputeNormalsOff();
    contour->ComputeGradientsOff();
    contour->ComputeScalarsOff();
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(contour->GetOutputPort());
    normals->SetFeatureAngle(60);
    normals->SplittingOn();
    normals->ConsistencyOn();
    normals->Update();
    vtkNew<vtkPolyData> mesh;
    mesh->ShallowCopy(normals->GetOutput());
    triangles_ = static_cast<std::size_t>(mesh->GetNumberOfPolys());
    static_cast<vtkPolyDataMapper*>(surface_->GetMapper())->SetInputData(mesh);
}

void CSpaceSurface::setMarker(std::span<const double> q) {
    Eigen::Vector3d m;
    for (int k = 0; k < 3; ++k)
        m[k] = unitOf(k, q[dofs_[static_cast<std::size_t>(k)]]);
    marker_->SetPosition(m.data());
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d a = m, b = m;
        a[k] = 0;
        b[k] = 1;
        const vtkIdType ids[2] = {points->InsertNextPoint(a.data()),
                                  points->InsertNextPoint(b.data())};
        lines->InsertNextCell(2, ids);
    }
    crosshairLines_->SetPoints(points);
    crosshairLines_->SetLines(lines);
    crosshairLines_->Modified();
}

void CSpaceSurface::resetCamera() {
    vtkRenderer* r = renderer_->renderer();
    vtkCamera* camera = r->GetActiveCamera();
    camera->ParallelProjectionOff();
    camera->SetFocalPoint(0.5, 0.5, 0.5);
    camera->SetPosition(0.5 + 1.7, 0.5 - 2.6, 0.5 + 1.6);
    camera->SetViewUp(0, 0, 1);
    double bounds[6] = {-0.05, 1.05, -0.05, 1.05, -0.05, 1.05};
    r->ResetCamera(bounds);
}

void CSpaceSurface::viewAlong(int axis) {
    if (axis < 0 || axis > 2) throw std::invalid_argument("viewAlong: axis must be 0, 1 or 2");
    vtkCamera* camera = renderer_->renderer()->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(0.5, 0.5, 0.5);
    double eye[3] = {0.5, 0.5, 0.5};
    eye[axis] += 4;
    camera->SetPosition(eye);
    if (axis == 2)
        camera->SetViewUp(0, 1, 0);
    else
        camera->SetViewUp(0, 0, 1);
    camera->SetParallelScale(kUnitMargin / 2);
}

void CSpaceSurface::orbit(QPoint pixels) {
    vtkCamera* camera = renderer_->renderer()->GetActiveCamera();
    camera->Azimuth(-0.4 * pixels.x());
    camera->Elevation(0.4 * pixels.y());
    camera->OrthogonalizeViewUp();
}

void CSpaceSurface::zoom(double factor) {
    if (!(factor > 0)) return;
    vtkCamera* camera = renderer_->renderer()->GetActiveCamera();
    if (camera->GetParallelProjection())
        camera->SetParallelScale(camera->GetParallelScale() / factor);
    else
        camera->Dolly(factor);
}

QPointF CSpaceSurface::project(const Eigen::Vector3d& unit) const {
    vtkRenderer* r = renderer_->renderer();
    r->SetWorldPoint(unit.x(), unit.y(), unit.z(), 1);
    r->WorldToDisplay();
    double d[3];
    r->GetDisplayPoint(d);
    return QPointF(d[0], renderer_->size().height() - d[1]);
}

QImage CSpaceSurface::render(QSize size) {
    size = QSize(std::max(1, size.width()), std::max(1, size.height()));
    if (renderer_->size() != size) renderer_->resize(size);
    renderer_->renderer()->ResetCameraClippingRange(-0.1, 1.1, -0.1, 1.1, -0.1, 1.1);
    QImage image = renderer_->render().convertToFormat(QImage::Format_RGB32);
    QPainter painter(&image);
    painter.setPen(QColor(0, 0, 0));
    const QFontMetrics metrics = painter.fontMetrics();
    for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d end = Eigen::Vector3d::Zero();
        end[k] = 1.04;
        const QString name = QString::fromStdString(names_[static_cast<std::size_t>(k)]);
        // Kept inside the image, whatever the camera.
        QRect box = metrics.boundingRect(name);
        const QPointF at = project(end);
        box.moveTo(static_cast<int>(at.x()), static_cast<int>(at.y()) - box.height());
        box.moveLeft(std::clamp(box.left(), 2, std::max(2, image.width() - box.width() - 2)));
        box.moveTop(std::clamp(box.top(), 2, std::max(2, image.height() - box.height() - 2)));
        painter.drawText(box, Qt::AlignLeft | Qt::AlignTop, name);
    }
    painter.end();
    return image;
}

} // namespace orienteer::ui
