// C-space slice images of precise 2-D / 3-DOF maps (issue 8 target: a 512x512 slice < 30 ms
// median on llvmpipe). Per scene (rectangles, housing & catch) and pair of axes:
//   raster/...     PreciseMap::sampleSlice (interval-pruned quadtree on the map's tape),
//   per_pixel/...  the generic CSpaceMap::sampleSlice, every pixel through the whole tape (the
//                  reference),
//   view/...       the CSpaceSliceView at 512x512 after a theta change: rasterise + draw image,
//   surface/...    the 3-DOF surface (Figure 6.7): 56^3 samples of the potential + contour.
// The plane moves every iteration (theta or x steps through 8 values), so no slice is cached.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/ui/configuration_model.hpp"
#include "orienteer/ui/cspace_slice_view.hpp"
#include "orienteer/ui/cspace_surface.hpp"

#include "orienteer/kernel/tape.hpp"

#include <QApplication>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace mm = orienteer::mapmakers;
using namespace orienteer::ui;

struct Loaded {
    mm::Scene scene;
    std::shared_ptr<const mm::PreciseMap> map;
};

const Loaded& load(const std::string& file) {
    static std::map<std::string, Loaded> cache;
    auto it = cache.find(file);
    if (it == cache.end()) {
        mm::Scene s =
            mm::loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file);
        auto map = std::make_shared<const mm::PreciseMap>(mm::PreciseMap::build(s));
        it = cache.emplace(file, Loaded{std::move(s), std::move(map)}).first;
    }
    return it->second;
}

// The fixed DOF's value for iteration i: eight planes through the middle of its range.
std::vector<double> plane(const mm::PreciseMap& map, std::size_t fixed, int i) {
    std::vector<double> base(map.dofCount(), 0.0);
    const mm::Dof& d = map.dofs()[fixed];
    base[fixed] = d.lo + (d.hi - d.lo) * (0.2 + 0.6 * (i % 8) / 7.0);
    return base;
}

mm::SliceAxis axis(const mm::PreciseMap& map, std::size_t dof) {
    return {dof, map.dofs()[dof].lo, map.dofs()[dof].hi, 512};
}

void raster(benchmark::State& state, const std::string& file, std::size_t u, std::size_t v) {
    const mm::PreciseMap& map = *load(file).map;
    const std::size_t fixed = 3 - u - v;
    std::vector<mm::Classification> out(512 * 512);
    mm::SliceRasterStats stats, total;
    int i = 0;
    for (auto _ : state) {
        map.sampleSlice(plane(map, fixed, i++), axis(map, u), axis(map, v), out, &stats);
        total.filledPixels += stats.filledPixels;
        total.evaluatedPixels += stats.evaluatedPixels;
        total.leaves += stats.leaves;
        total.leafTapeClauses += stats.leafTapeClauses;
        total.intervalBoxes += stats.intervalBoxes;
    }
    const double n = static_cast<double>(std::max(1, i));
    state.counters["filled_%"] =
        100.0 * total.filledPixels /
        std::max<std::size_t>(1, total.filledPixels + total.evaluatedPixels);
    state.counters["boxes"] = total.intervalBoxes / n;
    state.counters["leaf_tape"] =
        static_cast<double>(total.leafTapeClauses) / std::max<std::size_t>(1, total.leaves);
    state.counters["full_tape"] = static_cast<double>(map.tape().size());
}

void perPixel(benchmark::State& state, const std::string& file, std::size_t u, std::size_t v) {
    const mm::PreciseMap& map = *load(file).map;
    const std::size_t fixed = 3 - u - v;
    std::vector<mm::Classification> out(512 * 512);
    int i = 0;
    for (auto _ : state)
        map.CSpaceMap::sampleSlice(plane(map, fixed, i++), axis(map, u), axis(map, v), out);
}

void view(benchmark::State& state, const std::string& file) {
    const Loaded& l = load(file);
    ConfigurationModel model(l.scene);
    model.setMap(l.map);
    CSpaceSliceView view(&model);
    view.resize(512, 512);
    view.show();
    QApplication::processEvents();
    int i = 0;
    for (auto _ : state) {
        mm::Configuration q = model.configuration();
        q[2] = plane(*l.map, 2, i++)[2];
        model.requestMove(q); // resamples the slice (theta changed) and draws it
    }
    state.counters["samples"] = static_cast<double>(view.samplesU() * view.samplesV());
}

void surface(benchmark::State& state, const std::string& file) {
    const Loaded& l = load(file);
    CSpaceSurface picture(QSize(400, 400));
    std::size_t triangles = 0;
    for (auto _ : state) {
        picture.setField(
            sampleField(*l.map, l.scene.dofs, std::vector<double>{0, 0, 0}, {0, 1, 2}, 56),
            l.scene.dofs);
        triangles = picture.triangles();
    }
    state.counters["triangles"] = static_cast<double>(triangles);
}

} // namespace

int main(int argc, char** argv) {
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    for (const std::string scene : {"rectangles", "housing_catch_2d"}) {
        const std::string file = scene + ".json";
        const std::pair<std::size_t, std::size_t> pairs[] = {{0, 1}, {0, 2}};
        for (const auto& [u, v] : pairs) {
            const std::string axes = u == 0 && v == 1 ? "/x_y" : "/x_theta";
            benchmark::RegisterBenchmark(("raster/" + scene + axes).c_str(),
                                         [=](benchmark::State& s) { raster(s, file, u, v); })
                ->Unit(benchmark::kMillisecond);
            benchmark::RegisterBenchmark(("per_pixel/" + scene + axes).c_str(),
                                         [=](benchmark::State& s) { perPixel(s, file, u, v); })
                ->Unit(benchmark::kMillisecond);
        }
        benchmark::RegisterBenchmark(("view/" + scene + "/x_y").c_str(), [=](benchmark::State& s) {
            view(s, file);
        })->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("surface/" + scene + "/x_y_theta").c_str(),
                                     [=](benchmark::State& s) { surface(s, file); })
            ->Unit(benchmark::kMillisecond);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
