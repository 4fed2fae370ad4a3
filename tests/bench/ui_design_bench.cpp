// A Design slider step (docs/scene-format.md "Design parameters", thesis §9.7) → redrawn frame
// of the Orienteer main window at 1280x800, for the two parameterised resource scenes. Each step
// moves the parameter's slider one tick back and forth, so every step is a new design: the
// model classifies it, the workspace view re-reads the shapes at the new value (designAt) and
// rebuilds the bodies' geometry, renders off-screen and repaints. Variants:
//   design_step/<scene>/direct  no map: the direct interference test (a checker per design)
//   design_step/<scene>/map     the scene's analytic map: classify, the C-space slice resampled
//                               through the new design, and the safe-interval readout's traces.
// Compare with ui_frame_bench's slider_step (a DOF slider: pose only, no rebuild).
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/dof_panel.hpp"
#include "orienteer/ui/main_window.hpp"
#include "orienteer/ui/workspace_view.hpp"

#include <QApplication>
#include <QSlider>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>

namespace {

namespace mm = orienteer::mapmakers;
using orienteer::ui::MainWindow;

void designStep(benchmark::State& state, const std::string& file, bool withMap) {
    MainWindow window(false);
    try {
        window.openScene(QString::fromStdString(std::string(ORIENTEER_SOURCE_DIR) +
                                                "/resources/scenes/" + file));
        if (withMap)
            window.setMap(
                std::make_shared<mm::PreciseMap>(mm::PreciseMap::build(window.model()->scene())),
                "bench");
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    window.resize(1280, 800);
    window.show();
    QApplication::processEvents();
    QSlider* slider = window.dofPanel()->slider(window.model()->scene().firstParameter());
    const int base = slider->value() > 0 ? slider->value() - 1 : 0;
    int i = 0;
    for (auto _ : state) {
        slider->setValue(base + (i++ & 1));
        window.workspaceView()->repaint();
    }
}

} // namespace

int main(int argc, char** argv) {
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    for (const std::string stem : {"snap_fit_2d", "housing_catch_lip_2d"})
        for (const bool withMap : {false, true})
            benchmark::RegisterBenchmark(
                ("design_step/" + stem + (withMap ? "/map" : "/direct")).c_str(),
                [stem, withMap](benchmark::State& s) { designStep(s, stem + ".json", withMap); })
                ->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
