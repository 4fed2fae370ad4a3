#include "orienteer/ui/collision_highlight.hpp"

#include "orienteer/ui/body_geometry.hpp"

#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/pose.hpp"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

namespace {

const QColor kProhibited(230, 20, 20);
const QColor kContact(255, 170, 0);

vtkSmartPointer<vtkPolyData> pieceOutlines(const std::vector<mm::ConvexPiece>& pieces, int dims,
                                           double lift) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    auto loop = [&](const std::vector<Eigen::Vector3d>& ring) {
        const vtkIdType first = points->GetNumberOfPoints();
        for (const Eigen::Vector3d& v : ring)
            points->InsertNextPoint(v.x(), v.y(), v.z() + lift);
        lines->InsertNextCell(static_cast<vtkIdType>(ring.size() + 1));
        for (std::size_t i = 0; i < ring.size(); ++i)
            lines->InsertCellPoint(first + static_cast<vtkIdType>(i));
        lines->InsertCellPoint(first);
    };
    for (const mm::ConvexPiece& piece : pieces) {
        if (piece.isBall) {
            // 2-D: the circle; 3-D: three great circles.
            const int n = 96;
            for (int plane = 0; plane < (dims == 2 ? 1 : 3); ++plane) {
                std::vector<Eigen::Vector3d> ring;
                for (int k = 0; k < n; ++k) {
                    const double a = 2 * std::numbers::pi * k / n;
                    Eigen::Vector3d p = Eigen::Vector3d::Zero();
                    p[plane % 3] = std::cos(a) * piece.radius;
                    p[(plane + 1) % 3] = std::sin(a) * piece.radius;
                    ring.push_back(piece.center + p);
                }
                loop(ring);
            }
        } else if (dims == 2) {
            loop(piece.vertices);
        } else {
            for (const auto& t : piece.triangles)
                loop({piece.vertices[t[0]], piece.vertices[t[1]], piece.vertices[t[2]]});
        }
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetLines(lines);
    return poly;
}

vtkSmartPointer<vtkActor> outlineActor(const BodyGeometry& geometry, int dims, double lift) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->ScalarVisibilityOff(); // the actor's colour, whatever arrays the contour carries
    auto actor = vtkSmartPointer<vtkActor>::New();
    if (geometry.sampled) {
        // The sampled boundary lies at z = 0 (2-D): the actor lifts it above the bodies.
        mapper->SetInputData(geometry.outline);
        actor->SetPosition(0, 0, lift);
    } else if (geometry.meshOutline) {
        // Mesh outline at z = 0 (2-D) lifted like the pieces' rings.
        vtkNew<vtkAppendPolyData> append;
        append->AddInputData(pieceOutlines(geometry.pieces, dims, 0));
        append->AddInputData(geometry.meshOutline);
        append->Update();
        auto lines = vtkSmartPointer<vtkPolyData>::New();
        lines->ShallowCopy(append->GetOutput());
        mapper->SetInputData(lines);
        actor->SetPosition(0, 0, lift);
    } else {
        mapper->SetInputData(pieceOutlines(geometry.pieces, dims, lift));
    }
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    p->SetAmbient(1);
    p->SetDiffuse(0);
    p->SetSpecular(0);
    p->SetLineWidth(dims == 2 ? 4 : 2);
    actor->VisibilityOff();
    return actor;
}

void setColour(vtkActor* actor, const QColor& c) {
    actor->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
}

} // namespace

CollisionHighlight::CollisionHighlight(const mm::Scene& scene, vtkRenderer* renderer)
    : CollisionHighlight(scene, SceneGeometry::of(scene), renderer) {}

CollisionHighlight::CollisionHighlight(const mm::Scene& scene, const SceneGeometry& geometry,
                                       vtkRenderer* renderer)
    : scene_(scene) {
    // 2-D: above the bodies (which lie at z = 0 and below), seen from +z.
    const double lift = scene_.dims == 2 ? 2e-3 * scene_.size() : 0;
    for (const BodyGeometry& body : geometry.moving) {
        moving_.push_back(outlineActor(body, scene_.dims, lift));
        renderer->AddActor(moving_.back());
    }
    for (const BodyGeometry& body : geometry.obstacles) {
        obstacles_.push_back(outlineActor(body, scene_.dims, lift));
        renderer->AddActor(obstacles_.back());
    }
}

QColor CollisionHighlight::prohibitedColour() {
    return kProhibited;
}
QColor CollisionHighlight::contactColour() {
    return kContact;
}

void CollisionHighlight::show(const mm::Configuration& q, const mm::CheckReport* report) {
    for (auto& a : moving_)
        a->VisibilityOff();
    for (auto& a : obstacles_)
        a->VisibilityOff();
    highlighted_.clear();
    if (!report) return;
    const std::vector<mm::MovingRef> refs = scene_.movingBodies();
    const std::vector<Eigen::Isometry3d> poses = mm::movingPoses(scene_, q);
    // Prohibited wins over contact when a body is in both kinds of pair.
    auto mark = [&](const std::string& name, mm::Classification c) {
        vtkActor* actor = nullptr;
        for (std::size_t i = 0; i < refs.size() && !actor; ++i)
            if (scene_.movingName(refs[i]) == name) {
                actor = moving_[i];
                vtkNew<vtkMatrix4x4> m;
                for (int r = 0; r < 4; ++r)
                    for (int col = 0; col < 4; ++col)
                        m->SetElement(r, col, poses[i].matrix()(r, col));
                actor->SetUserMatrix(m);
            }
        for (std::size_t i = 0; i < scene_.obstacles.size() && !actor; ++i)
            if (scene_.obstacles[i].name == name) actor = obstacles_[i];
        if (!actor) return;
        const bool already = actor->GetVisibility() != 0;
        if (!already || c == mm::Classification::Prohibited)
            setColour(actor, c == mm::Classification::Prohibited ? kProhibited : kContact);
        actor->VisibilityOn();
        if (std::find(highlighted_.begin(), highlighted_.end(), name) == highlighted_.end())
            highlighted_.push_back(name);
    };
    for (const mm::PairReport& pair : report->colliding) {
        if (pair.classification == mm::Classification::Safe) continue;
        mark(pair.a, pair.classification);
        mark(pair.b, pair.classification);
    }
}

} // namespace orienteer::ui
