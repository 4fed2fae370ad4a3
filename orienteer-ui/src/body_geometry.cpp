#include "orienteer/ui/body_geometry.hpp"

#include "mesh_geometry.hpp"

#include "orienteer/mapmakers/scene/body_sets.hpp"

#include "orienteer/kernel/eval_batch.hpp"
#include "orienteer/kernel/tape.hpp"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkClipPolyData.h>
#include <vtkCutter.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges2D.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>

#include <algorithm>
#include <cmath>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

namespace {

// Regular grid: point (i, j, k) at origin + h (i, j, k); n[2] = 1 in 2-D.
struct Grid {
    Eigen::Vector3d origin;
    double h = 1;
    std::array<int, 3> n{1, 1, 1};
    std::size_t size() const { return static_cast<std::size_t>(n[0]) * n[1] * n[2]; }
};

Grid gridOver(const Eigen::AlignedBox3d& box, int dims, int cells) {
    const Eigen::Vector3d extent = box.max() - box.min();
    double longest = 0;
    for (int k = 0; k < dims; ++k)
        longest = std::max(longest, extent[k]);
    Grid g;
    g.h = longest > 0 ? longest / std::max(1, cells) : 1;
    g.origin = box.min();
    for (int k = 0; k < dims; ++k) {
        // Two cells of margin each side: the samples there are outside the body.
        g.origin[k] -= 2 * g.h;
        g.n[k] = static_cast<int>(std::ceil(extent[k] / g.h)) + 5;
    }
    if (dims == 2) g.origin.z() = 0;
    return g;
}

// The set's potential at every grid point, x fastest (vtkImageData's order).
vtkSmartPointer<vtkDoubleArray> sample(const kernel::Set& set, const Grid& g) {
    const kernel::Tape tape = kernel::Tape::compile(set);
    const mm::FrameDims world = mm::FrameDims::world();
    std::uint32_t maxIndex = 0;
    for (const kernel::Dimension d : world.axes)
        maxIndex = std::max(maxIndex, d.index());
    std::vector<double> xs(static_cast<std::size_t>(g.n[0]));
    for (int i = 0; i < g.n[0]; ++i)
        xs[static_cast<std::size_t>(i)] = g.origin.x() + g.h * i;
    std::vector<double> ys(xs.size()), zs(xs.size());
    std::vector<const double*> coords(maxIndex + 1, nullptr);
    coords[world.axes[0].index()] = xs.data();
    coords[world.axes[1].index()] = ys.data();
    coords[world.axes[2].index()] = zs.data();
    auto values = vtkSmartPointer<vtkDoubleArray>::New();
    values->SetName("potential");
    values->SetNumberOfTuples(static_cast<vtkIdType>(g.size()));
    kernel::BatchEvaluator batch;
    double* out = values->GetPointer(0);
    for (int k = 0; k < g.n[2]; ++k)
        for (int j = 0; j < g.n[1]; ++j) {
            std::fill(ys.begin(), ys.end(), g.origin.y() + g.h * j);
            std::fill(zs.begin(), zs.end(), g.origin.z() + g.h * k);
            batch.eval(tape, coords, xs.size(), out);
            out += xs.size();
        }
    return values;
}

vtkSmartPointer<vtkImageData> image(const Grid& g, vtkDoubleArray* values) {
    auto data = vtkSmartPointer<vtkImageData>::New();
    data->SetDimensions(g.n[0], g.n[1], g.n[2]);
    data->SetOrigin(g.origin.data());
    data->SetSpacing(g.h, g.h, g.h);
    data->GetPointData()->SetScalars(values);
    return data;
}

// 2-D fill. A grid square with every corner inside is kept whole, and a row's consecutive whole
// squares are one rectangle (two triangles), so the fill has a few triangles a row instead of
// two a square (llvmpipe draws every triangle). The squares the boundary crosses are clipped as
// triangles to potential <= 0. Run ends and clipped squares share grid points exactly, and the
// joins along rows are horizontal, so the fill has no cracks.
vtkSmartPointer<vtkPolyData> filled2d(const Grid& g, vtkDoubleArray* values) {
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(static_cast<vtkIdType>(g.size()));
    for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i)
            points->SetPoint(static_cast<vtkIdType>(j) * g.n[0] + i, g.origin.x() + g.h * i,
                             g.origin.y() + g.h * j, 0);
    vtkNew<vtkCellArray> whole, crossed;
    const double* v = values->GetPointer(0);
    for (int j = 0; j + 1 < g.n[1]; ++j) {
        int run = -1; // first square of the current run of whole squares
        for (int i = 0; i + 1 < g.n[0] + 1; ++i) {
            const vtkIdType a = static_cast<vtkIdType>(j) * g.n[0] + i, b = a + 1, c = a + g.n[0],
                            d = c + 1;
            const bool inGrid = i + 1 < g.n[0];
            const bool isWhole = inGrid && std::max({v[a], v[b], v[c], v[d]}) < 0;
            if (isWhole) {
                if (run < 0) run = i;
                continue;
            }
            if (run >= 0) {
                const vtkIdType a0 = static_cast<vtkIdType>(j) * g.n[0] + run, c0 = a0 + g.n[0];
                const vtkIdType t1[3] = {a0, a, c}, t2[3] = {a0, c, c0};
                whole->InsertNextCell(3, t1);
                whole->InsertNextCell(3, t2);
                run = -1;
            }
            if (!inGrid || std::min({v[a], v[b], v[c], v[d]}) > 0) continue; // wholly outside
            const vtkIdType t1[3] = {a, b, d}, t2[3] = {a, d, c};
            crossed->InsertNextCell(3, t1);
            crossed->InsertNextCell(3, t2);
        }
    }
    vtkNew<vtkPolyData> boundary;
    boundary->SetPoints(points);
    boundary->SetPolys(crossed);
    boundary->GetPointData()->SetScalars(values);
    vtkNew<vtkClipPolyData> clip;
    clip->SetInputData(boundary);
    clip->SetValue(0);
    clip->InsideOutOn(); // keep potential <= 0: the body
    vtkNew<vtkPolyData> interior;
    interior->SetPoints(points);
    interior->SetPolys(whole);
    vtkNew<vtkAppendPolyData> append;
    append->AddInputData(interior);
    append->AddInputConnection(clip->GetOutputPort());
    // Only the grid points the triangles use, each once.
    vtkNew<vtkCleanPolyData> clean;
    clean->SetInputConnection(append->GetOutputPort());
    clean->SetTolerance(0);
    clean->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(clean->GetOutput());
    out->GetPointData()->SetScalars(nullptr);
    return out;
}

vtkSmartPointer<vtkPolyData> sections3d(vtkPolyData* surface, const Eigen::Vector3d& centre) {
    vtkNew<vtkAppendPolyData> append;
    for (int axis = 0; axis < 3; ++axis) {
        vtkNew<vtkPlane> plane;
        plane->SetOrigin(centre.data());
        double normal[3] = {0, 0, 0};
        normal[axis] = 1;
        plane->SetNormal(normal);
        vtkNew<vtkCutter> cutter;
        cutter->SetInputData(surface);
        cutter->SetCutFunction(plane);
        cutter->Update();
        append->AddInputData(cutter->GetOutput());
    }
    append->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(append->GetOutput());
    return out;
}

Eigen::AlignedBox3d workspaceBox(const mm::Scene& scene) {
    Eigen::Vector3d lo = scene.boxLo, hi = scene.boxHi;
    if (scene.dims == 2) lo.z() = hi.z() = 0;
    return Eigen::AlignedBox3d(lo, hi);
}

int cellsFor(int dims, SamplingResolution r) {
    return dims == 2 ? r.cells2d : r.cells3d;
}

} // namespace

BodyGeometry contourSet(const kernel::Set& set, int dims, const Eigen::AlignedBox3d& box,
                        int cells) {
    const Grid g = gridOver(box, dims, cells);
    const vtkSmartPointer<vtkDoubleArray> values = sample(set, g);
    const vtkSmartPointer<vtkImageData> data = image(g, values);
    BodyGeometry geometry;
    geometry.sampled = true;
    if (dims == 2) {
        vtkNew<vtkFlyingEdges2D> edges;
        edges->SetInputData(data);
        edges->SetValue(0, 0);
        edges->ComputeScalarsOff();
        edges->Update();
        geometry.outline = vtkSmartPointer<vtkPolyData>::New();
        geometry.outline->ShallowCopy(edges->GetOutput());
        geometry.surface = filled2d(g, values);
    } else {
        vtkNew<vtkFlyingEdges3D> surface;
        surface->SetInputData(data);
        surface->SetValue(0, 0);
        surface->ComputeNormalsOff();
        surface->ComputeScalarsOff();
        // Four fifths of the triangles go (quadric error: vertices stay on the surface to a
        // fraction of a cell), so the body costs llvmpipe little per frame; normals from the
        // mesh, split at the creases where a bite meets the ball.
        vtkNew<vtkQuadricDecimation> fewer;
        fewer->SetInputConnection(surface->GetOutputPort());
        fewer->SetTargetReduction(0.8);
        vtkNew<vtkPolyDataNormals> normals;
        normals->SetInputConnection(fewer->GetOutputPort());
        normals->SetFeatureAngle(50);
        normals->SplittingOn();
        normals->Update();
        geometry.surface = vtkSmartPointer<vtkPolyData>::New();
        geometry.surface->ShallowCopy(normals->GetOutput());
        geometry.outline = sections3d(geometry.surface, box.center());
    }
    return geometry;
}

BodyGeometry obstacleGeometry(const mm::Scene& scene, std::size_t i,
                              SamplingResolution resolution) {
    const Eigen::AlignedBox3d wsClip(scene.boxLo, scene.boxHi); // as obstaclePieces clips
    try {
        if (auto meshed = meshBodyGeometry(scene.obstacles.at(i).shape, scene.dims, &wsClip))
            return std::move(*meshed);
        BodyGeometry geometry;
        geometry.pieces = mm::obstaclePieces(scene, i);
        return geometry;
    } catch (const mm::PieceError&) {
        // No convex pieces (a curved intersection or difference): sample the set instead.
    }
    const Eigen::AlignedBox3d ws = workspaceBox(scene);
    const mm::Shape& shape = scene.obstacles.at(i).shape;
    Eigen::AlignedBox3d box = ws;
    if (shape.isBounded(scene.dims)) {
        box = shape.bounds(scene.dims).intersection(ws);
        if (box.isEmpty()) box = ws;
    }
    if (scene.dims == 2) box.min().z() = box.max().z() = 0;
    return contourSet(mm::obstacleSet(scene, i, mm::FrameDims::world()), scene.dims, box,
                      cellsFor(scene.dims, resolution));
}

BodyGeometry movingGeometry(const mm::Scene& scene, const mm::MovingRef& ref,
                            SamplingResolution resolution) {
    try {
        if (auto meshed = meshBodyGeometry(scene.movingShape(ref), scene.dims, nullptr))
            return std::move(*meshed);
        BodyGeometry geometry;
        geometry.pieces = mm::movingPieces(scene, ref);
        return geometry;
    } catch (const mm::PieceError&) {
        // As for obstacles.
    }
    Eigen::AlignedBox3d box = scene.movingShape(ref).bounds(scene.dims);
    if (scene.dims == 2) box.min().z() = box.max().z() = 0;
    return contourSet(mm::movingSet(scene, ref, mm::FrameDims::world()), scene.dims, box,
                      cellsFor(scene.dims, resolution));
}

SceneGeometry SceneGeometry::of(const mm::Scene& scene, SamplingResolution resolution) {
    SceneGeometry g;
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
        g.obstacles.push_back(obstacleGeometry(scene, i, resolution));
    for (const mm::MovingRef& ref : scene.movingBodies())
        g.moving.push_back(movingGeometry(scene, ref, resolution));
    return g;
}

} // namespace orienteer::ui
