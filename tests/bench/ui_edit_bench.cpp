// Live editing (issue 18, thesis §9.7; target: an edit redrawn in the slice < 100 ms): the time
// from an edit of the scene to the C-space slice redrawn from the rebuilt map, in the Orienteer
// window at 1280x800, for every resources scene with a 2-D workspace whose analytic map builds
// (the ball scenes have none). An edit moves the first obstacle by ±0.05 of the scene's size
// through SceneEditor::translateObstacle, as a drag step does; it is done when the rebuilt map is
// shown (SceneEditor::rebuilt: the indicator and the slice view have been redrawn from it).
//   total_ms      edit → slice redrawn from the new map: re-parse, redraw of the workspace and
//                 of the direct-test slice, the map build (at once for an edit after a quiet
//                 spell, on its own thread, overlapping those redraws), the slice from the map.
// Each edit follows a quiet spell longer than the debounce (kDebounceMs), as a click-drag-release
// does; within a continuing drag the map follows kDebounceMs after the drag pauses.
// Medians over the iterations; the table at the end repeats them.
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/scene_editor.hpp"

#include "bench_timing.hpp"

#include <QApplication>
#include <QEventLoop>
#include <QTimer>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

std::map<std::string, double> rows; ///< scene → median ms

/// Runs the event loop until the editor shows the rebuilt map (or 60 s pass); false on timeout.
bool waitForMap(SceneEditor& editor) {
    QEventLoop loop;
    QObject::connect(&editor, &SceneEditor::rebuilt, &loop, &QEventLoop::quit);
    QObject::connect(&editor, &SceneEditor::problem, &loop, &QEventLoop::quit);
    QTimer::singleShot(60000, &loop, &QEventLoop::quit);
    loop.exec();
    return !editor.rebuildPending();
}

void edit(benchmark::State& state, const std::string& path, const std::string& name) {
    MainWindow window(false);
    window.resize(1280, 800);
    window.show();
    if (!window.tryOpenScene(QString::fromStdString(path))) {
        state.SkipWithError(window.lastError().toStdString().c_str());
        return;
    }
    QApplication::processEvents();
    {
        QEventLoop loop;
        QObject::connect(&window, &MainWindow::buildEnded, &loop, &QEventLoop::quit);
        MapBuildRequest request;
        request.method = "analytic";
        window.startBuild(request);
        loop.exec();
    }
    SceneEditor& editor = *window.editor();
    if (!editor.rebuild()) {
        state.SkipWithError("no analytic map");
        return;
    }
    const double step = 0.05 * window.model()->scene().size();
    std::vector<double> totals;
    int i = 0;
    for (auto _ : state) {
        const double t0 = orienteer::bench::now();
        // Back and forth, so the scene stays the file's give or take one step.
        editor.translateObstacle(0, {i++ % 2 == 0 ? step : -step, 0, 0});
        if (!waitForMap(editor)) {
            state.SkipWithError(editor.lastError().toStdString().c_str());
            return;
        }
        const double t = orienteer::bench::now() - t0;
        state.SetIterationTime(t);
        totals.push_back(1e3 * t);
        // A quiet spell, untimed, so the next edit is a lone one.
        QEventLoop idle;
        QTimer::singleShot(SceneEditor::kDebounceMs + 10, &idle, &QEventLoop::quit);
        idle.exec();
    }
    if (totals.empty()) return;
    const double median = orienteer::bench::median(totals);
    state.counters["total_ms"] = median;
    rows[name] = median;
}

} // namespace

int main(int argc, char** argv) {
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    for (const auto& e :
         fs::directory_iterator(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes"))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
        mm::Scene scene;
        try {
            scene = mm::loadScene(f.string());
        } catch (const std::exception&) {
            continue;
        }
        // 2-D workspaces with an obstacle to move, and an analytic map (no balls).
        bool round = false;
        for (const mm::Body& b : scene.obstacles)
            round = round || b.shape.isCurved();
        for (const mm::MovingRef& m : scene.movingBodies())
            round = round || scene.movingShape(m).isCurved();
        if (scene.dims != 2 || scene.obstacles.empty() || round) continue;
        const std::string name = f.stem().string();
        benchmark::RegisterBenchmark(("edit_to_slice/" + name).c_str(),
                                     [=](benchmark::State& s) { edit(s, f.string(), name); })
            ->Unit(benchmark::kMillisecond)
            ->UseManualTime()
            ->Iterations(15);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    std::printf("\n%-34s %10s\n", "scene (edit -> slice redrawn)", "total ms");
    for (const auto& [name, total] : rows)
        std::printf("%-34s %10.1f\n", name.c_str(), total);
    std::printf("(medians of 15 lone edits; target < 100 ms)\n");
    return 0;
}
