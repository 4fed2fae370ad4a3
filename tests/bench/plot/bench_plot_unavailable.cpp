// bench_plot without VTK (ORIENTEER_BUILD_UI=OFF): --plot fails with an explained error.
#include "bench/plot/bench_plot.hpp"

namespace orienteer::bench::plot {

Rgb colour(std::size_t i) {
    return {static_cast<unsigned char>(40 * i), 0, 0};
}

std::string outputPath(const std::string& dir, const std::string& file) {
    return dir + "/" + file;
}

void writePng(const Chart&, const std::string& path) {
    throw PlotError(path + ": --plot needs VTK; this build has ORIENTEER_BUILD_UI=OFF");
}

} // namespace orienteer::bench::plot
