#include "orienteer/ui/cspace_surface.hpp"

#include "orienteer/ui/classification_indicator.hpp"
#include "orienteer/ui/offscreen_renderer.hpp"

#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/kernel/eval_batch.hpp"
#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/tape.hpp"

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

void checkAxes(const std::vector<mm::Dof>& dofs, std::span<const double> base,
               std::array<std::size_t, 3> axes, std::size_t n) {
    if (base.size() != dofs.size())
        throw std::invalid_argument("3-D slice: the configuration has " +
                                    std::to_string(base.size()) + " values for " +
                                    std::to_string(dofs.size()) + " DOFs");
    for (std::size_t k = 0; k < 3; ++k)
        if (axes[k] >= dofs.size() || axes[k] == axes[(k + 1) % 3])
            throw std::invalid_argument("3-D slice: the axes must be three different DOFs");
    if (n < 2) throw std::invalid_argument("3-D slice: at least 2 samples a side");
}

double gridValue(const mm::Dof& d, std::size_t k, std::size_t n) {
    // The last sample is exactly hi: the map accepts it (the ranges are closed).
    return k + 1 == n ? d.hi : d.lo + static_cast<double>(k) * (d.hi - d.lo) / (n - 1);
}

double code(mm::Classification c) {
    switch (c) {
    case mm::Classification::Safe:
        return 1;
    case mm::Classification::Contact:
        return -1.0 / 3;
    case mm::Classification::Prohibited:
        break;
    }
    return -1;
}

const double kUnitMargin = 1.1; // viewAlong: the cube's side is 1/1.1 of the image height

// The potential of a PreciseMap on the grid by interval pruning (as the slice rasteriser, in
// 3-D): an octree over the grid points. A block whose interval over its points' box is beyond
// the contact band keeps only its sign — every point gets the interval bound nearest zero — and
// its pruned tape; other blocks split, down to leaves of at most 64 points evaluated in one
// batch on their pruned tape. Afterwards every filled point next to a point of the other sign is
// evaluated exactly on its block's tape, so every value the contour interpolates is the
// potential itself (and the same bit for bit as the whole tape: PruneMode::Exact).
class PrunedField {
  public:
    PrunedField(const mm::PreciseMap& map, std::span<const double> base,
                std::array<std::size_t, 3> axes, std::size_t n)
        : map_(map), base_(base.begin(), base.end()), axes_(axes),
          n_(n), field_{axes, n, std::vector<double>(n * n * n)}, owner_(n * n * n, kExact) {
        std::uint32_t maxIndex = 0;
        for (const mm::Dof& d : map.dofs()) {
            dims_.push_back(kernel::Dimension::named(d.fullName));
            maxIndex = std::max(maxIndex, dims_.back().index());
        }
        for (std::size_t k = 0; k < 3; ++k) {
            grid_[k].resize(n);
            for (std::size_t i = 0; i < n; ++i)
                grid_[k][i] = gridValue(map.dofs()[axes[k]], i, n);
        }
        columns_.assign(dims_.size(), std::vector<double>(kLeaf));
        for (std::size_t k = 0; k < dims_.size(); ++k)
            std::fill(columns_[k].begin(), columns_[k].end(), base_[k]);
        coords_.assign(maxIndex + 1, nullptr);
        for (std::size_t k = 0; k < dims_.size(); ++k)
            coords_[dims_[k].index()] = columns_[k].data();
        values_.resize(kLeaf);
    }

    SampledField sample() {
        refine(kernel::Tape::compile(map_.obstacle()), Block{{0, 0, 0}, {n_, n_, n_}});
        exactAtSignChanges();
        return std::move(field_);
    }

  private:
    static constexpr std::size_t kLeaf = 64;
    static constexpr std::uint32_t kExact = ~std::uint32_t{0};
    struct Block {
        std::size_t lo[3], hi[3]; ///< grid index ranges [lo, hi)
        std::size_t count() const { return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]); }
    };

    std::size_t index(std::size_t a, std::size_t b, std::size_t c) const {
        return (c * n_ + b) * n_ + a;
    }

    void refine(const kernel::Tape& tape, const Block& b) {
        kernel::Box box;
        for (std::size_t k = 0; k < dims_.size(); ++k)
            box.set(dims_[k], kernel::Interval(base_[k]));
        for (std::size_t k = 0; k < 3; ++k)
            box.set(dims_[axes_[k]], kernel::Interval(grid_[k][b.lo[k]], grid_[k][b.hi[k] - 1]));
        auto [range, pruned] = interval_.evalAndPrune(tape, box, kernel::PruneMode::Exact);
        const double tol = map_.tolerance();
        if (range.lo() > tol || range.hi() < -tol) {
            const double v = range.lo() > tol ? range.lo() : range.hi();
            const auto id = static_cast<std::uint32_t>(tapes_.size());
            tapes_.push_back(pruned);
            for (std::size_t c = b.lo[2]; c < b.hi[2]; ++c)
                for (std::size_t bb = b.lo[1]; bb < b.hi[1]; ++bb)
                    for (std::size_t a = b.lo[0]; a < b.hi[0]; ++a) {
                        field_.values[index(a, bb, c)] = v;
                        owner_[index(a, bb, c)] = id;
                    }
            return;
        }
        if (b.count() <= kLeaf) {
            std::vector<std::size_t> points;
            for (std::size_t c = b.lo[2]; c < b.hi[2]; ++c)
                for (std::size_t bb = b.lo[1]; bb < b.hi[1]; ++bb)
                    for (std::size_t a = b.lo[0]; a < b.hi[0]; ++a)
                        points.push_back(index(a, bb, c));
            evaluate(pruned, points);
            return;
        }
        // Halve every side longer than 1.
        std::size_t mid[3];
        for (std::size_t k = 0; k < 3; ++k)
            mid[k] = b.hi[k] - b.lo[k] >= 2 ? b.lo[k] + (b.hi[k] - b.lo[k]) / 2 : b.hi[k];
        for (int corner = 0; corner < 8; ++corner) {
            Block child;
            bool empty = false;
            for (std::size_t k = 0; k < 3; ++k) {
                const bool upper = (corner >> k) & 1;
                child.lo[k] = upper ? mid[k] : b.lo[k];
                child.hi[k] = upper ? b.hi[k] : mid[k];
                empty = empty || child.lo[k] >= child.hi[k];
            }
            if (!empty) refine(pruned, child);
        }
    }

    // Exact potentials at grid points (indices), kLeaf at a time.
    void evaluate(const kernel::Tape& tape, std::span<const std::size_t> points) {
        for (std::size_t start = 0; start < points.size(); start += kLeaf) {
            const std::size_t m = std::min(kLeaf, points.size() - start);
            for (std::size_t i = 0; i < m; ++i) {
                const std::size_t p = points[start + i];
                columns_[axes_[0]][i] = grid_[0][p % n_];
                columns_[axes_[1]][i] = grid_[1][(p / n_) % n_];
                columns_[axes_[2]][i] = grid_[2][p / (n_ * n_)];
            }
            batch_.eval(tape, coords_, m, values_.data());
            for (std::size_t i = 0; i < m; ++i) {
                field_.values[points[start + i]] = values_[i];
                owner_[points[start + i]] = kExact;
            }
        }
    }

    void exactAtSignChanges() {
        // Flying edges cuts an edge where one end is >= 0 and the other < 0.
        std::vector<std::vector<std::size_t>> wanted(tapes_.size());
        const std::size_t strides[3] = {1, n_, n_ * n_};
        for (std::size_t c = 0; c < n_; ++c)
            for (std::size_t b = 0; b < n_; ++b)
                for (std::size_t a = 0; a < n_; ++a) {
                    const std::size_t p = index(a, b, c);
                    if (owner_[p] == kExact) continue;
                    const bool outside = field_.values[p] >= 0;
                    const std::size_t at[3] = {a, b, c};
                    bool change = false;
                    for (std::size_t k = 0; k < 3 && !change; ++k) {
                        if (at[k] > 0) change = (field_.values[p - strides[k]] >= 0) != outside;
                        if (!change && at[k] + 1 < n_)
                            change = (field_.values[p + strides[k]] >= 0) != outside;
                    }
                    if (change) wanted[owner_[p]].push_back(p);
                }
        for (std::size_t t = 0; t < tapes_.size(); ++t)
            if (!wanted[t].empty()) evaluate(tapes_[t], wanted[t]);
    }

    const mm::PreciseMap& map_;
    std::vector<double> base_;
    std::array<std::size_t, 3> axes_;
    std::size_t n_;
    SampledField field_;
    std::vector<std::uint32_t> owner_; ///< per point: its filled block's tape, or kExact
    std::vector<kernel::Tape> tapes_;  ///< pruned tapes of the filled blocks
    std::array<std::vector<double>, 3> grid_;
    std::vector<kernel::Dimension> dims_;
    std::vector<std::vector<double>> columns_;
    std::vector<const double*> coords_;
    std::vector<double> values_;
    kernel::IntervalEvaluator interval_;
    kernel::BatchEvaluator batch_;
};

} // namespace

SampledField sampleField(const BatchClassifier& classify, const std::vector<mm::Dof>& dofs,
                         std::span<const double> base, std::array<std::size_t, 3> axes,
                         std::size_t n) {
    checkAxes(dofs, base, axes, n);
    const std::size_t m = dofs.size();
    SampledField field{axes, n, std::vector<double>(n * n * n)};
    std::vector<double> configs(n * n * m);
    std::vector<mm::Classification> out(n * n);
    // One w layer at a time: n^2 configurations.
    for (std::size_t c = 0; c < n; ++c) {
        for (std::size_t b = 0; b < n; ++b)
            for (std::size_t a = 0; a < n; ++a) {
                double* q = &configs[(b * n + a) * m];
                std::copy(base.begin(), base.end(), q);
                q[axes[0]] = gridValue(dofs[axes[0]], a, n);
                q[axes[1]] = gridValue(dofs[axes[1]], b, n);
                q[axes[2]] = gridValue(dofs[axes[2]], c, n);
            }
        classify(configs, out);
        for (std::size_t i = 0; i < n * n; ++i)
            field.values[c * n * n + i] = code(out[i]);
    }
    return field;
}

SampledField sampleField(const mm::CSpaceMap& map, const std::vector<mm::Dof>& dofs,
                         std::span<const double> base, std::array<std::size_t, 3> axes,
                         std::size_t n) {
    const auto* precise = dynamic_cast<const mm::PreciseMap*>(&map);
    if (!precise)
        return sampleField([&map](std::span<const double> q,
                                  std::span<mm::Classification> out) { map.classifyBatch(q, out); },
                           dofs, base, axes, n);
    checkAxes(dofs, base, axes, n);
    return PrunedField(*precise, base, axes, n).sample();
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
    // Normals from the triangles, not the field's gradient: the field is exact only near the
    // surface (PrunedField), and the caps meet the surface at a crease.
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
