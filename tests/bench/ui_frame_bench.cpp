// Slider step → classified, rendered and shown frame of the Orienteer main window at 1280x800
// (issue 8 target: < 16 ms median on llvmpipe), one benchmark per resources scene. A step moves
// the first DOF's slider by one tick back and forth: the DofPanel requests the move, the model
// classifies it (direct interference test: no map is loaded), the workspace view poses the
// bodies, renders off-screen and repaints. The map-classified variant costs the map's classify
// on top (microseconds for the precise and cell-tree maps).
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/workspace_view.hpp"

#include <QApplication>
#include <QSlider>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using orienteer::ui::MainWindow;

void sliderStep(benchmark::State& state, const std::string& path) {
    MainWindow window(false);
    try {
        window.openScene(QString::fromStdString(path));
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    window.resize(1280, 800);
    window.show();
    QApplication::processEvents();
    QSlider* slider = window.dofPanel()->slider(0);
    const int base = slider->value() > 0 ? slider->value() - 1 : 0;
    int i = 0;
    for (auto _ : state) {
        slider->setValue(base + (i++ & 1));
        window.workspaceView()->repaint();
    }
    state.counters["view_px"] = window.workspaceView()->width() * window.workspaceView()->height();
}

} // namespace

int main(int argc, char** argv) {
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    std::vector<std::string> scenes;
    for (const auto& entry : std::filesystem::directory_iterator(
             std::filesystem::path(ORIENTEER_SOURCE_DIR) / "resources" / "scenes"))
        if (entry.path().extension() == ".json") scenes.push_back(entry.path().string());
    std::sort(scenes.begin(), scenes.end());
    for (const std::string& path : scenes)
        benchmark::RegisterBenchmark(
            ("slider_step/" + std::filesystem::path(path).stem().string()).c_str(),
            [path](benchmark::State& s) { sliderStep(s, path); })
            ->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
