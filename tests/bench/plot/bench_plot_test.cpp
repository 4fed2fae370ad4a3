// bench_plot: charts drawn off-screen and read back from the PNG with VTK's own reader — the
// series' colours are where the data puts them, a log axis straightens an exponential, and bad
// charts fail with an error naming the file, leaving no file behind.
#include "bench/plot/bench_plot.hpp"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <unistd.h>

namespace plot = orienteer::bench::plot;
namespace fs = std::filesystem;

namespace {

struct Picture {
    int width = 0, height = 0;
    vtkNew<vtkPNGReader> reader;
    const unsigned char* at(int col, int row) const { // row 0 = top
        auto* image = reader->GetOutput();
        return static_cast<const unsigned char*>(image->GetScalarPointer(col, height - 1 - row, 0));
    }
    int components() const { return reader->GetOutput()->GetNumberOfScalarComponents(); }
    bool near(int col, int row, plot::Rgb c, int tol = 40) const {
        const unsigned char* p = at(col, row);
        return std::abs(p[0] - c[0]) + std::abs(p[1] - c[1]) + std::abs(p[2] - c[2]) <= tol;
    }
    int count(plot::Rgb c) const {
        int n = 0;
        for (int r = 0; r < height; ++r)
            for (int col = 0; col < width; ++col)
                n += near(col, r, c);
        return n;
    }
    /// Mean row (from the top) of the pixels of colour c in column col; nullopt if none.
    std::optional<double> rowOf(plot::Rgb c, int col) const {
        double sum = 0;
        int n = 0;
        for (int r = 0; r < height; ++r)
            if (near(col, r, c)) sum += r, ++n;
        if (n == 0) return std::nullopt;
        return sum / n;
    }
};

std::unique_ptr<Picture> load(const std::string& path) {
    auto p = std::make_unique<Picture>();
    p->reader->SetFileName(path.c_str());
    p->reader->Update();
    int dims[3];
    p->reader->GetOutput()->GetDimensions(dims);
    p->width = dims[0];
    p->height = dims[1];
    return p;
}

fs::path scratchDir() {
    return fs::temp_directory_path() / ("bench_plot_test_" + std::to_string(getpid()));
}

std::string scratch(const std::string& name) {
    fs::create_directories(scratchDir());
    return (scratchDir() / name).string();
}

// The pictures go when the test process ends.
struct RemoveScratch : ::testing::Environment {
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(scratchDir(), ec);
    }
};
[[maybe_unused]] const auto* const kRemoveScratch =
    ::testing::AddGlobalTestEnvironment(new RemoveScratch);

plot::Chart exponential(bool logY) {
    plot::Chart c;
    c.title = "Figure 0.0: test";
    c.xTitle = "depth";
    c.yTitle = "time, s";
    c.logY = logY;
    plot::Series s{"ours", {}, {}, plot::colour(0), false};
    for (int i = 0; i <= 80; ++i) {
        s.x.push_back(i * 0.05);
        s.y.push_back(std::pow(10.0, i * 0.05));
    }
    c.series.push_back(s);
    return c;
}

} // namespace

TEST(BenchPlot, SeriesColoursAppearAndAbsentOnesDoNot) {
    plot::Chart c;
    c.title = "Figure 5.25: two series";
    c.xTitle = "depth";
    c.yTitle = "seconds";
    c.series.push_back({"rising", {1, 2, 3, 4}, {1, 2, 3, 4}, plot::colour(0), false});
    c.series.push_back({"thesis", {1, 2, 3, 4}, {4, 3, 2, 1}, plot::colour(1), true});
    const std::string path = scratch("two.png");
    plot::writePng(c, path);
    const auto pic = load(path);
    ASSERT_EQ(pic->width, c.width);
    ASSERT_EQ(pic->height, c.height);
    ASSERT_GE(pic->components(), 3);
    // Mostly white background, both series drawn, a palette colour not used is absent.
    EXPECT_GT(pic->count({255, 255, 255}), c.width * c.height / 2);
    EXPECT_GT(pic->count(plot::colour(0)), 300);
    EXPECT_GT(pic->count(plot::colour(1)), 150); // dashed: fewer pixels
    EXPECT_LT(pic->count(plot::colour(2)), 20);
    // The rising series is lower (larger row) on the left than on the right; the falling one
    // the other way round.
    const int left = c.width * 3 / 10, right = c.width * 8 / 10;
    const auto r0l = pic->rowOf(plot::colour(0), left), r0r = pic->rowOf(plot::colour(0), right);
    ASSERT_TRUE(r0l && r0r);
    EXPECT_GT(*r0l, *r0r + 50);
    // Dashes may miss a column: look a few columns either side.
    std::optional<double> r1l, r1r;
    for (int d = 0; d < 20 && !(r1l && r1r); ++d) {
        if (!r1l) r1l = pic->rowOf(plot::colour(1), left + d);
        if (!r1r) r1r = pic->rowOf(plot::colour(1), right + d);
    }
    ASSERT_TRUE(r1l && r1r);
    EXPECT_LT(*r1l + 50, *r1r);
}

TEST(BenchPlot, LogScaleStraightensAnExponential) {
    const auto rows = [](bool logY) {
        const plot::Chart c = exponential(logY);
        const std::string path = scratch(logY ? "log.png" : "linear.png");
        plot::writePng(c, path);
        const auto pic = load(path);
        std::vector<double> r;
        for (int pct : {40, 60, 80}) {
            const auto row = pic->rowOf(plot::colour(0), c.width * pct / 100);
            EXPECT_TRUE(row) << "no curve at " << pct << "% of the width";
            r.push_back(row.value_or(0));
        }
        return r;
    };
    const auto log = rows(true), linear = rows(false);
    // Log y: equal x steps rise by equal pixel steps (a straight line, rising: rows decrease).
    EXPECT_GT(log[0] - log[1], 40);
    EXPECT_NEAR(log[0] - log[1], log[1] - log[2], 6);
    // Linear y: the same data bends upwards — the second step is several times the first.
    EXPECT_GT(linear[1] - linear[2], 2.5 * (linear[0] - linear[1]));
}

TEST(BenchPlot, BadChartsFailNamingTheFileAndLeaveNoFile) {
    plot::Chart c = exponential(true);
    c.series[0].y.pop_back();
    const std::string path = scratch("bad.png");
    try {
        plot::writePng(c, path);
        FAIL() << "mismatched series accepted";
    } catch (const plot::PlotError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'ours'"), std::string::npos) << e.what();
    }
    c = exponential(true);
    for (double& y : c.series[0].y)
        y = 0; // nothing can sit on a log axis
    EXPECT_THROW(plot::writePng(c, path), plot::PlotError);
    EXPECT_FALSE(fs::exists(path));
    EXPECT_THROW(plot::writePng(exponential(false), "/proc/no/such/dir/x.png"), plot::PlotError);
    EXPECT_FALSE(fs::exists("/proc/no/such/dir/x.png.partial"));
}

TEST(BenchPlot, TakePlotDirRemovesTheFlag) {
    char a0[] = "bench", a1[] = "--quick", a2[] = "--plot", a3[] = "/tmp/p", a4[] = "--reps";
    char* argv[] = {a0, a1, a2, a3, a4, nullptr};
    int argc = 5;
    EXPECT_EQ(plot::takePlotDir(argc, argv), "/tmp/p");
    ASSERT_EQ(argc, 3);
    EXPECT_STREQ(argv[1], "--quick");
    EXPECT_STREQ(argv[2], "--reps");
}

TEST(BenchPlot, RightAxisKeepsAThousandTimesSlowerSeriesReadable) {
    // Ours in ms on the left, the thesis's in s on the right: both curves rise across the
    // picture instead of one lying flat on zero.
    plot::Chart c;
    c.title = "Figure 5.28: two scales";
    c.xTitle = "depth";
    c.yTitle = "ours, s";
    c.y2Title = "thesis, s";
    c.series.push_back(
        {"ours", {3, 4, 5, 6, 7}, {0.001, 0.002, 0.003, 0.004, 0.005}, plot::colour(0), false});
    c.series.push_back({"thesis", {3, 4, 5, 6, 7}, {1, 2, 3, 4, 5}, plot::colour(1), true, true});
    const std::string path = scratch("right.png");
    plot::writePng(c, path);
    const auto pic = load(path);
    for (std::size_t k = 0; k < 2; ++k) {
        std::optional<double> l, r;
        for (int d = 0; d < 20 && !(l && r); ++d) {
            if (!l) l = pic->rowOf(c.series[k].rgb, c.width * 3 / 10 + d);
            if (!r) r = pic->rowOf(c.series[k].rgb, c.width * 8 / 10 + d);
        }
        ASSERT_TRUE(l && r) << c.series[k].name;
        EXPECT_GT(*l, *r + 150) << c.series[k].name << " is flat";
    }
}
