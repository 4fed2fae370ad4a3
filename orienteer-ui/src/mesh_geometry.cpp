#include "mesh_geometry.hpp"

#include "orienteer/mapmakers/scene/mesh.hpp"

#include <vtkBox.h>
#include <vtkCellArray.h>
#include <vtkClipPolyData.h>
#include <vtkFeatureEdges.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

namespace {

using Kind = mm::Shape::Kind;

// True when some mesh lies under the node; `drawable` false when one lies inside an
// intersection or a difference (its triangles alone would not show the body).
bool findMeshes(const mm::Shape& s, bool insideBoolean, bool& drawable) {
    if (s.kind == Kind::Mesh) {
        if (insideBoolean) drawable = false;
        return true;
    }
    const bool boolean =
        insideBoolean || s.kind == Kind::Intersection || s.kind == Kind::Difference;
    bool any = false;
    for (const mm::Shape& c : s.children)
        any = findMeshes(c, boolean, drawable) || any;
    return any;
}

// The shape with its mesh leaves taken out (only under unions and transforms); nullopt when
// nothing is left.
std::optional<mm::Shape> withoutMeshes(const mm::Shape& s) {
    if (s.kind == Kind::Mesh) return std::nullopt;
    if (s.kind != Kind::Union && s.kind != Kind::Transform) return s;
    mm::Shape out = s;
    out.children.clear();
    for (const mm::Shape& c : s.children)
        if (auto kept = withoutMeshes(c)) out.children.push_back(std::move(*kept));
    if (out.children.empty()) return std::nullopt;
    return out;
}

struct Collected {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> triangles;
    vtkNew<vtkPoints> outlinePoints;
    vtkNew<vtkCellArray> outlineLines;
};

void collect(const mm::Shape& s, const Eigen::Isometry3d& frame, int dims, Collected& out) {
    if (s.kind == Kind::Transform) {
        collect(s.children.front(), frame * s.transform(), dims, out);
        return;
    }
    if (s.kind == Kind::Union) {
        for (const mm::Shape& c : s.children)
            collect(c, frame, dims, out);
        return;
    }
    if (s.kind != Kind::Mesh || !s.mesh) return;
    const mm::MeshData& m = *s.mesh;
    const vtkIdType first = out.points->GetNumberOfPoints();
    for (const Eigen::Vector3d& v : m.vertices) {
        Eigen::Vector3d p = frame * v;
        if (dims == 2) p.z() = 0;
        out.points->InsertNextPoint(p.data());
    }
    for (const auto& t : m.triangles) {
        const vtkIdType ids[3] = {first + t[0], first + t[1], first + t[2]};
        out.triangles->InsertNextCell(3, ids);
    }
    if (dims != 2) return;
    // 2-D outline: the footprint's exact convex pieces (mesh.hpp), each ring closed.
    for (const auto& points : m.pieces) {
        std::vector<Eigen::Vector3d> piece;
        try {
            piece = mm::hullPiece(points, 2).vertices; // counter-clockwise
        } catch (const mm::PieceError&) {
            continue; // a sliver without area: nothing to outline
        }
        const vtkIdType start = out.outlinePoints->GetNumberOfPoints();
        for (const Eigen::Vector3d& v : piece) {
            Eigen::Vector3d p = frame * v;
            p.z() = 0;
            out.outlinePoints->InsertNextPoint(p.data());
        }
        out.outlineLines->InsertNextCell(static_cast<vtkIdType>(piece.size() + 1));
        for (std::size_t k = 0; k < piece.size(); ++k)
            out.outlineLines->InsertCellPoint(start + static_cast<vtkIdType>(k));
        out.outlineLines->InsertCellPoint(start);
    }
}

vtkSmartPointer<vtkPolyData> clipped(vtkPolyData* poly, const Eigen::AlignedBox3d& box, int dims) {
    double b[6];
    poly->GetBounds(b);
    const double pad = 1e-9 * std::max(1.0, box.diagonal().norm());
    bool inside = true;
    for (int k = 0; k < dims; ++k)
        inside = inside && b[2 * k] >= box.min()[k] - pad && b[2 * k + 1] <= box.max()[k] + pad;
    if (inside) return poly;
    vtkNew<vtkBox> region;
    region->SetBounds(box.min().x(), box.max().x(), box.min().y(), box.max().y(),
                      dims == 2 ? -1.0 : box.min().z(), dims == 2 ? 1.0 : box.max().z());
    vtkNew<vtkClipPolyData> clip;
    clip->SetInputData(poly);
    clip->SetClipFunction(region);
    clip->InsideOutOn(); // keep the box's inside (vtkBox is negative there)
    clip->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(clip->GetOutput());
    return out;
}

} // namespace

std::optional<BodyGeometry> meshBodyGeometry(const mm::Shape& shape, int dims,
                                             const Eigen::AlignedBox3d* clip) {
    bool drawable = true;
    if (!findMeshes(shape, false, drawable) || !drawable) return std::nullopt;
    BodyGeometry geometry;
    if (const auto rest = withoutMeshes(shape))
        geometry.pieces = mm::convexPieces(*rest, dims, clip);
    Collected c;
    collect(shape, Eigen::Isometry3d::Identity(), dims, c);
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->SetPoints(c.points);
    mesh->SetPolys(c.triangles);
    if (clip) mesh = clipped(mesh, *clip, dims);
    if (dims == 3) {
        // Lit with normals split at creases (a mesh's flat faces stay flat); the outline is
        // its sharp and open edges.
        vtkNew<vtkPolyDataNormals> normals;
        normals->SetInputData(mesh);
        normals->SetFeatureAngle(40);
        normals->SplittingOn();
        normals->ConsistencyOff(); // the repair oriented every solid component (mesh.hpp)
        normals->Update();
        geometry.mesh = vtkSmartPointer<vtkPolyData>::New();
        geometry.mesh->ShallowCopy(normals->GetOutput());
        vtkNew<vtkFeatureEdges> edges;
        edges->SetInputData(mesh);
        edges->BoundaryEdgesOn();
        edges->FeatureEdgesOn();
        edges->SetFeatureAngle(40);
        edges->NonManifoldEdgesOn();
        edges->ManifoldEdgesOff();
        edges->ColoringOff();
        edges->Update();
        geometry.meshOutline = vtkSmartPointer<vtkPolyData>::New();
        geometry.meshOutline->ShallowCopy(edges->GetOutput());
    } else {
        geometry.mesh = mesh;
        geometry.meshOutline = vtkSmartPointer<vtkPolyData>::New();
        geometry.meshOutline->SetPoints(c.outlinePoints);
        geometry.meshOutline->SetLines(c.outlineLines);
    }
    return geometry;
}

} // namespace orienteer::ui
