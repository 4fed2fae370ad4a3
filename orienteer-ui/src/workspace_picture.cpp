#include "orienteer/ui/workspace_picture.hpp"

#include "orienteer/ui/body_geometry.hpp"

#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/pose.hpp"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <array>

namespace orienteer::ui {

namespace {

using Colour = std::array<double, 3>;

const Colour kBackground{0.30, 0.30, 0.32};
const Colour kWorkspace{0.97, 0.97, 0.95};
const Colour kObstacle{0.42, 0.42, 0.45};
const Colour kOutline{0.10, 0.10, 0.10};
// One colour a nomad or manipulator, in file order.
const std::array<Colour, 6> kBodyColours{{{0.16, 0.42, 0.82},
                                          {0.90, 0.50, 0.10},
                                          {0.20, 0.62, 0.30},
                                          {0.58, 0.30, 0.70},
                                          {0.80, 0.22, 0.25},
                                          {0.10, 0.62, 0.66}}};

vtkSmartPointer<vtkPolyData> piecePolyData(const mapmakers::ConvexPiece& piece, int dims) {
    if (piece.isBall) {
        if (dims == 2) {
            vtkNew<vtkRegularPolygonSource> disc;
            disc->SetCenter(piece.center.x(), piece.center.y(), 0);
            disc->SetRadius(piece.radius);
            disc->SetNumberOfSides(128);
            disc->GeneratePolylineOff();
            disc->Update();
            return disc->GetOutput();
        }
        vtkNew<vtkSphereSource> sphere;
        sphere->SetCenter(piece.center.data());
        sphere->SetRadius(piece.radius);
        sphere->SetThetaResolution(64);
        sphere->SetPhiResolution(48);
        sphere->Update();
        return sphere->GetOutput();
    }
    vtkNew<vtkPoints> points;
    for (const Eigen::Vector3d& v : piece.vertices)
        points->InsertNextPoint(v.data());
    vtkNew<vtkCellArray> cells;
    if (dims == 2) {
        // Convex and counter-clockwise: one polygon, normal +z.
        cells->InsertNextCell(static_cast<vtkIdType>(piece.vertices.size()));
        for (std::size_t i = 0; i < piece.vertices.size(); ++i)
            cells->InsertCellPoint(static_cast<vtkIdType>(i));
    } else {
        for (const auto& t : piece.triangles) {
            const vtkIdType ids[3] = {t[0], t[1], t[2]};
            cells->InsertNextCell(3, ids);
        }
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(cells);
    return poly;
}

vtkSmartPointer<vtkActor> bodyActor(const BodyGeometry& geometry, int dims, const Colour& colour) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->ScalarVisibilityOff(); // the actor's colour, whatever arrays the contour carries
    if (geometry.sampled) {
        mapper->SetInputData(geometry.surface);
    } else {
        vtkNew<vtkAppendPolyData> append;
        for (const auto& piece : geometry.pieces)
            append->AddInputData(piecePolyData(piece, dims));
        if (geometry.mesh) append->AddInputData(geometry.mesh); // its own triangles
        append->Update();
        mapper->SetInputData(append->GetOutput());
    }
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    property->SetColor(colour[0], colour[1], colour[2]);
    if (dims == 2) {
        // Flat: the colour on screen is exactly the body's colour.
        property->SetAmbient(1);
        property->SetDiffuse(0);
        property->SetSpecular(0);
    }
    return actor;
}

vtkSmartPointer<vtkMatrix4x4> vtkMatrixOf(const Eigen::Isometry3d& pose) {
    auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
    const Eigen::Matrix4d m = pose.matrix();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            matrix->SetElement(r, c, m(r, c));
    return matrix;
}

} // namespace

WorkspacePicture::WorkspacePicture(const mapmakers::Scene& scene, vtkRenderer* renderer)
    : WorkspacePicture(scene, SceneGeometry::of(scene), renderer) {}

WorkspacePicture::WorkspacePicture(const mapmakers::Scene& scene, const SceneGeometry& geometry,
                                   vtkRenderer* renderer)
    : scene_(scene), renderer_(renderer) {
    const int dims = scene_.dims;
    // 2-D layers are seen from +z: workspace below obstacles below moving bodies.
    const double layer = layer_ = dims == 2 ? 1e-3 * scene_.size() : 0;
    renderer_->SetBackground(kBackground.data());

    vtkNew<vtkOutlineSource> outline;
    outline->SetBounds(scene_.boxLo.x(), scene_.boxHi.x(), scene_.boxLo.y(), scene_.boxHi.y(),
                       scene_.boxLo.z(), scene_.boxHi.z());
    if (dims == 2) {
        BodyGeometry area;
        mapmakers::ConvexPiece& box = area.pieces.emplace_back();
        box.vertices = {{scene_.boxLo.x(), scene_.boxLo.y(), 0},
                        {scene_.boxHi.x(), scene_.boxLo.y(), 0},
                        {scene_.boxHi.x(), scene_.boxHi.y(), 0},
                        {scene_.boxLo.x(), scene_.boxHi.y(), 0}};
        auto areaActor = bodyActor(area, 2, kWorkspace);
        areaActor->SetPosition(0, 0, -2 * layer);
        renderer_->AddActor(areaActor);
    }
    vtkNew<vtkPolyDataMapper> outlineMapper;
    outlineMapper->SetInputConnection(outline->GetOutputPort());
    vtkNew<vtkActor> outlineActor;
    outlineActor->SetMapper(outlineMapper);
    outlineActor->GetProperty()->SetColor(kOutline[0], kOutline[1], kOutline[2]);
    outlineActor->GetProperty()->SetAmbient(1);
    outlineActor->GetProperty()->SetDiffuse(0);
    outlineActor->GetProperty()->SetLineWidth(2);
    outlineActor->SetPosition(0, 0, layer);
    renderer_->AddActor(outlineActor);

    for (std::size_t i = 0; i < scene_.obstacles.size(); ++i) {
        auto actor = bodyActor(geometry.obstacles.at(i), dims, kObstacle);
        actor->SetPosition(0, 0, -layer);
        renderer_->AddActor(actor);
    }
    // Each nomad and each link its own colour, in Scene::movingBodies() order.
    const std::size_t movingCount = scene_.movingBodies().size();
    for (std::size_t i = 0; i < movingCount; ++i) {
        auto actor = bodyActor(geometry.moving.at(i), dims, kBodyColours[i % kBodyColours.size()]);
        renderer_->AddActor(actor);
        moving_.push_back(actor);
    }
    pose(mapmakers::initialConfiguration(scene_));
}

QColor WorkspacePicture::backgroundColour() {
    return QColor::fromRgbF(kBackground[0], kBackground[1], kBackground[2]);
}
QColor WorkspacePicture::workspaceColour() {
    return QColor::fromRgbF(kWorkspace[0], kWorkspace[1], kWorkspace[2]);
}
QColor WorkspacePicture::obstacleColour() {
    return QColor::fromRgbF(kObstacle[0], kObstacle[1], kObstacle[2]);
}
QColor WorkspacePicture::bodyColour(std::size_t index) {
    const Colour& c = kBodyColours[index % kBodyColours.size()];
    return QColor::fromRgbF(c[0], c[1], c[2]);
}

void WorkspacePicture::pose(const mapmakers::Configuration& q) {
    const std::vector<Eigen::Isometry3d> poses = mapmakers::movingPoses(scene_, q);
    for (std::size_t i = 0; i < moving_.size() && i < poses.size(); ++i)
        moving_[i]->SetUserMatrix(vtkMatrixOf(poses[i]));
}

Eigen::AlignedBox3d WorkspacePicture::movingBounds(std::size_t i) const {
    double b[6];
    moving_.at(i)->GetBounds(b); // the mapper's bounds through the pose (user matrix)
    return Eigen::AlignedBox3d(Eigen::Vector3d(b[0], b[2], b[4]),
                               Eigen::Vector3d(b[1], b[3], b[5]));
}

void WorkspacePicture::setGhosts(const std::vector<mapmakers::Configuration>& poses) {
    for (const auto& ghost : ghosts_)
        renderer_->RemoveActor(ghost);
    ghosts_.clear();
    ghostPoses_ = poses.size();
    for (const mapmakers::Configuration& q : poses) {
        const std::vector<Eigen::Isometry3d> bodies = mapmakers::movingPoses(scene_, q);
        for (std::size_t i = 0; i < moving_.size() && i < bodies.size(); ++i) {
            auto ghost = vtkSmartPointer<vtkActor>::New();
            ghost->SetMapper(moving_[i]->GetMapper()); // the body's own geometry
            ghost->GetProperty()->DeepCopy(moving_[i]->GetProperty());
            ghost->GetProperty()->SetOpacity(kGhostOpacity);
            ghost->SetUserMatrix(vtkMatrixOf(bodies[i]));
            ghost->SetPosition(0, 0, -0.5 * layer_); // between obstacles and bodies in 2-D
            renderer_->AddActor(ghost);
            ghosts_.push_back(ghost);
        }
    }
}

void WorkspacePicture::frame(QSize size) {
    vtkCamera* camera = renderer_->GetActiveCamera();
    const Eigen::Vector3d centre = (scene_.boxLo + scene_.boxHi) / 2;
    const Eigen::Vector3d extent = scene_.boxHi - scene_.boxLo;
    const double aspect = static_cast<double>(size.width()) / std::max(1, size.height());
    if (scene_.dims == 2) {
        camera->ParallelProjectionOn();
        camera->SetFocalPoint(centre.x(), centre.y(), 0);
        camera->SetPosition(centre.x(), centre.y(), scene_.size());
        camera->SetViewUp(0, 1, 0);
        // Parallel scale is half the visible height; leave a 4 % margin round the box.
        camera->SetParallelScale(1.04 * std::max(extent.y() / 2, extent.x() / 2 / aspect));
        const double depth = scene_.size();
        renderer_->ResetCameraClippingRange(centre.x() - depth, centre.x() + depth,
                                            centre.y() - depth, centre.y() + depth, -depth, depth);
        return;
    }
    camera->ParallelProjectionOff();
    camera->SetFocalPoint(centre.data());
    const Eigen::Vector3d eye = centre + Eigen::Vector3d(0.9, -1.6, 1.1) * scene_.size();
    camera->SetPosition(eye.data());
    camera->SetViewUp(0, 0, 1);
    double bounds[6] = {scene_.boxLo.x(), scene_.boxHi.x(), scene_.boxLo.y(),
                        scene_.boxHi.y(), scene_.boxLo.z(), scene_.boxHi.z()};
    renderer_->ResetCamera(bounds);
}

} // namespace orienteer::ui
