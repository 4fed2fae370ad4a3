// Design parameters (docs/scene-format.md "Design parameters", thesis §9.7): analytic map build
// time of a 2-D scene with 0, 1 and 2 design parameters. The unparameterised row is the same
// family with every parameter fixed (designAt: the concrete design at the parameters' values),
// so the rows differ only by the parameter dimensions. Target (issue 18): one parameter maps in
// ≤ 3× the unparameterised time.
// Run: build/bin/mapmakers_design_bench   (prints one table; medians of 15 builds)
//
// Columns: build ms = median PreciseMap::build (the designs at the range ends, read from the
// file, included); ratio = over the 0-parameter row of the same scene; flats, nodes of the map.
#include "bench/bench_timing.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;

namespace {

using orienteer::bench::median;
using orienteer::bench::now;

std::string read(const std::string& file) {
    std::ifstream in(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The file with a second parameter `second` (range [lo, hi], value v) replacing the number at
// JSON pointer `where`, which must be `v` in the file.
std::string withSecond(const std::string& text, const std::string& where, const char* expr,
                       double lo, double hi, double v) {
    nlohmann::json j = nlohmann::json::parse(text);
    j["parameters"].push_back({{"name", "second"}, {"range", {lo, hi}}, {"value", v}});
    j[nlohmann::json::json_pointer(where)] = expr;
    return j.dump();
}

struct Row {
    std::string label;
    Scene scene;
};

double buildMs(const Scene& s, std::size_t& flats, std::size_t& nodes) {
    std::vector<double> t;
    for (int i = 0; i < 15; ++i) {
        const double t0 = now();
        const PreciseMap m = PreciseMap::build(s);
        t.push_back(1e3 * (now() - t0));
        flats = m.obstacle().flatCount();
        nodes = m.obstacle().nodeCount();
    }
    return median(t);
}

} // namespace

int main() {
    struct Family {
        const char* label;
        const char* file;
        std::string secondAt; // JSON pointer of the number the second parameter replaces
        const char* expr;
        double lo, hi, v;
    };
    const std::vector<Family> families = {
        {"snap-fit (x y theta)", "snap_fit_2d.json", "/obstacles/0/shape/union/1/box/1/0", "second",
         0.3, 0.8, 0.5},
        {"housing & catch lip (x y theta)", "housing_catch_lip_2d.json",
         "/obstacles/0/shape/union/2/box/0/0", "second", 6.6, 7.4, 7},
    };
    std::printf("%-34s %6s %10s %7s %7s %7s\n", "scene", "params", "build ms", "ratio", "flats",
                "nodes");
    for (const Family& f : families) {
        const std::string text = read(f.file);
        const Scene one = parseScene(text, f.file);
        std::map<std::string, double> all;
        for (const Parameter& p : one.parameters)
            all[p.name] = p.value;
        const Scene none = designAt(one, all);
        const Scene two = parseScene(withSecond(text, f.secondAt, f.expr, f.lo, f.hi, f.v), f.file);
        double base = 0;
        for (const auto& [count, scene] :
             std::vector<std::pair<int, const Scene*>>{{0, &none}, {1, &one}, {2, &two}}) {
            std::size_t flats = 0, nodes = 0;
            const double ms = buildMs(*scene, flats, nodes);
            if (count == 0) base = ms;
            std::printf("%-34s %6d %10.3f %7.2f %7zu %7zu\n", f.label, count, ms, ms / base, flats,
                        nodes);
        }
    }
    return 0;
}
