// One off-screen frame through OffscreenRenderer (docs/architecture.md "Rendering":
// OSMesa/llvmpipe, read back into a QImage). Sizes as the application window: 1280x800.
//   first_frame: a new renderer (context, VTK window) and its first render, shader compilation
//                included — what the user waits for when a view opens.
//   steady:      further renders of the same scene while the camera turns (slider drags).
#include "orienteer/ui/offscreen_renderer.hpp"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <benchmark/benchmark.h>

using orienteer::ui::OffscreenRenderer;

namespace {

const QSize kWindow(1280, 800);

enum Scene { kSquare = 0, kSpheres = 1 };

/// Returns the triangle count. Spheres: four lit spheres of 2 x 50 x 49 = 4900 triangles each.
long buildScene(OffscreenRenderer& r, Scene scene) {
    vtkRenderer* renderer = r.renderer();
    renderer->SetBackground(0.1, 0.1, 0.2);
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;
    long triangles = 0;
    if (scene == kSquare) {
        vtkNew<vtkPlaneSource> plane;
        plane->Update();
        mapper->SetInputConnection(plane->GetOutputPort());
        actor->GetProperty()->SetColor(1, 0, 0);
        actor->GetProperty()->SetAmbient(1);
        actor->GetProperty()->SetDiffuse(0);
        triangles = 2;
    } else {
        vtkNew<vtkAppendPolyData> append;
        for (int i = 0; i < 4; ++i) {
            vtkNew<vtkSphereSource> sphere;
            sphere->SetCenter(1.2 * (i % 2), 1.2 * (i / 2), 0.3 * i);
            sphere->SetRadius(0.55);
            sphere->SetThetaResolution(50);
            sphere->SetPhiResolution(51);
            append->AddInputConnection(sphere->GetOutputPort());
        }
        append->Update();
        triangles = append->GetOutput()->GetNumberOfPolys();
        mapper->SetInputConnection(append->GetOutputPort());
        actor->GetProperty()->SetColor(0.8, 0.6, 0.2);
    }
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    renderer->ResetCamera();
    return triangles;
}

void BM_FirstFrame(benchmark::State& state) {
    const auto scene = static_cast<Scene>(state.range(0));
    long triangles = 0;
    for (auto _ : state) {
        OffscreenRenderer r(kWindow);
        triangles = buildScene(r, scene);
        benchmark::DoNotOptimize(r.render());
    }
    state.counters["triangles"] = static_cast<double>(triangles);
}

void BM_SteadyFrame(benchmark::State& state) {
    const auto scene = static_cast<Scene>(state.range(0));
    OffscreenRenderer r(kWindow);
    const long triangles = buildScene(r, scene);
    r.render();
    for (auto _ : state) {
        r.renderer()->GetActiveCamera()->Azimuth(1);
        benchmark::DoNotOptimize(r.render());
    }
    state.counters["triangles"] = static_cast<double>(triangles);
}

} // namespace

BENCHMARK(BM_FirstFrame)
    ->ArgName("spheres")
    ->Arg(kSquare)
    ->Arg(kSpheres)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->UseRealTime();
BENCHMARK(BM_SteadyFrame)
    ->ArgName("spheres")
    ->Arg(kSquare)
    ->Arg(kSpheres)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
