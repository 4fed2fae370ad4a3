#pragma once
// Benchmark plots: line / point charts of a bench's measured series (and the thesis's beside
// them) written as PNG, rendered off-screen by VTK's chart classes into an OSMesa buffer — no
// display, no Qt (docs/architecture.md "Rendering" gives the OSMesa facts this relies on).
#include <array>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace orienteer::bench::plot {

/// Thrown when a chart cannot be drawn or written: bad chart, wrong link order, no OSMesa
/// context, unwritable file. The message names the file or the chart.
class PlotError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

using Rgb = std::array<unsigned char, 3>;

/// One curve. x and y have equal lengths; with a log-scale y, points with y <= 0 are left out
/// (a zero-second cell has no place on a log axis).
struct Series {
    std::string name;
    std::vector<double> x, y;
    Rgb rgb{0, 0, 0};
    bool dashed = false; ///< the thesis's values: dashed, crosses; ours: solid, circles
    /// Scaled on the right-hand y axis (Chart::y2Title): thesis seconds beside ours on a linear
    /// axis, where thousands of times apart one curve would lie flat on zero.
    bool rightAxis = false;
};

struct Chart {
    std::string title; ///< carries the thesis figure / table number
    std::string xTitle, yTitle;
    std::string y2Title; ///< the right-hand axis, for series with rightAxis
    bool logY = false;
    bool pointsOnly = false; ///< markers without lines (categories on x, e.g. Table 6.6 rows)
    /// Earlier series drawn wider, so series that coincide (e.g. the same contact % from four
    /// methods) show as nested bands instead of hiding each other.
    bool layered = false;
    /// Optional tick labels on x (categories); empty: numeric ticks.
    std::vector<std::pair<double, std::string>> xLabels;
    std::vector<Series> series;
    int width = 960, height = 640;
};

/// A palette of distinguishable colours (cycled); the i-th series of a family.
Rgb colour(std::size_t i);

/// Renders the chart and writes it to `path` as PNG. Throws PlotError.
void writePng(const Chart& chart, const std::string& path);

/// `dir` created if missing; returns dir + "/" + file. Throws PlotError if it cannot be.
std::string outputPath(const std::string& dir, const std::string& file);

/// Takes "--plot DIR" out of argv (argc shrinks); returns DIR, or "" when absent. "--plot"
/// without a directory: a one-line error and exit 2.
inline std::string takePlotDir(int& argc, char** argv) {
    std::string dir;
    int out = 1;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) != "--plot") {
            argv[out++] = argv[i];
            continue;
        }
        if (i + 1 >= argc || argv[i + 1][0] == '\0' || argv[i + 1][0] == '-') {
            std::fprintf(stderr, "%s: --plot needs a directory (--plot DIR)\n", argv[0]);
            std::exit(2);
        }
        dir = argv[++i];
    }
    argc = out;
    return dir;
}

/// writePng into outputPath(dir, file), reporting the file on stdout; a PlotError is printed on
/// stderr and ends the bench with exit 2 (its tables are already printed).
inline void save(const Chart& chart, const std::string& dir, const std::string& file) {
    try {
        const std::string path = outputPath(dir, file);
        writePng(chart, path);
        std::printf("plot: %s\n", path.c_str());
    } catch (const PlotError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        std::exit(2);
    }
}

} // namespace orienteer::bench::plot
