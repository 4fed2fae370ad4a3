// PreciseMap's interval-pruned slice (what the UI's C-space slice shows) gives exactly the
// per-pixel classification of the map (PreciseMap::classify at every sample point), on the
// thesis scenes, through any plane and over any pair of DOFs, and most of the image is decided
// by whole blocks.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

namespace mm = orienteer::mapmakers;
using mm::SliceRasterStats;

mm::Scene scene(const std::string& name) {
    return mm::loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + name);
}

const mm::PreciseMap& rectanglesMap() {
    static const mm::PreciseMap map = mm::PreciseMap::build(scene("rectangles.json"));
    return map;
}
const mm::PreciseMap& housingMap() {
    static const mm::PreciseMap map = mm::PreciseMap::build(scene("housing_catch_2d.json"));
    return map;
}

mm::SliceAxis axis(const mm::PreciseMap& map, std::size_t dof, std::size_t samples) {
    const mm::Dof& d = map.dofs()[dof];
    return {dof, d.lo, d.hi, samples};
}

struct Counts {
    std::size_t safe = 0, prohibited = 0, contact = 0, mismatches = 0;
};

/// Rasterises and compares every pixel with classify at its sample point.
Counts compareWithClassify(const mm::PreciseMap& map, const std::vector<double>& base,
                           const mm::SliceAxis& u, const mm::SliceAxis& v,
                           SliceRasterStats* stats = nullptr) {
    std::vector<mm::Classification> raster(u.samples * v.samples);
    map.sampleSlice(base, u, v, raster, stats);
    Counts c;
    std::vector<double> q = base;
    for (std::size_t j = 0; j < v.samples; ++j)
        for (std::size_t i = 0; i < u.samples; ++i) {
            q[u.dof] = u.lo + (static_cast<double>(i) + 0.5) * (u.hi - u.lo) / u.samples;
            q[v.dof] = v.lo + (static_cast<double>(j) + 0.5) * (v.hi - v.lo) / v.samples;
            const mm::Classification expected = map.classify(q);
            const mm::Classification got = raster[j * u.samples + i];
            c.mismatches += got != expected;
            c.safe += got == mm::Classification::Safe;
            c.prohibited += got == mm::Classification::Prohibited;
            c.contact += got == mm::Classification::Contact;
        }
    return c;
}

} // namespace

TEST(PreciseMapSlice, RectanglesXYSliceIsThePerPixelClassification) {
    const mm::PreciseMap& map = rectanglesMap();
    for (const double theta : {0.0, 0.4, -1.3, 3.0}) {
        SliceRasterStats stats;
        const Counts c =
            compareWithClassify(map, {0, 0, theta}, axis(map, 0, 300), axis(map, 1, 211), &stats);
        EXPECT_EQ(c.mismatches, 0u) << "theta " << theta;
        EXPECT_GT(c.prohibited, 1000u);
        EXPECT_GT(c.safe, 10000u);
        // Interval pruning decides most pixels as whole blocks.
        EXPECT_GT(stats.filledPixels, 4 * stats.evaluatedPixels) << "theta " << theta;
        EXPECT_EQ(stats.filledPixels + stats.evaluatedPixels, 300u * 211u);
    }
}

TEST(PreciseMapSlice, HousingAndCatchSlicesOverEveryPairOfDofsArePerPixel) {
    const mm::PreciseMap& map = housingMap();
    const std::vector<std::vector<double>> bases{{0, 0, 0}, {2.5, -0.3, 0.7}, {-4, 1, -2.2}};
    const std::size_t pairs[3][2] = {{0, 1}, {0, 2}, {2, 1}};
    for (const auto& base : bases)
        for (const auto& pair : pairs) {
            const Counts c =
                compareWithClassify(map, base, axis(map, pair[0], 160), axis(map, pair[1], 97));
            EXPECT_EQ(c.mismatches, 0u) << "axes " << pair[0] << "," << pair[1];
            EXPECT_GT(c.prohibited, 0u);
        }
}

TEST(PreciseMapSlice, A512SliceMatchesThePerPixelSliceAndTheInterferenceTest) {
    const mm::Scene s = scene("housing_catch_2d.json");
    const mm::PreciseMap& map = housingMap();
    const std::vector<double> base{0, 0, 0.25};
    const mm::SliceAxis u = axis(map, 0, 512), v = axis(map, 1, 512);
    std::vector<mm::Classification> raster(512 * 512), reference(512 * 512);
    map.sampleSlice(base, u, v, raster);
    // The generic per-pixel slice (classifyBatch at every sample point).
    map.CSpaceMap::sampleSlice(base, u, v, reference);
    EXPECT_TRUE(raster == reference);
    // And the picture is the scene's: spot checks against the FCL checker.
    const mm::InterferenceChecker checker(s);
    std::size_t checked = 0, agree = 0;
    for (std::size_t j = 3; j < 512; j += 37)
        for (std::size_t i = 5; i < 512; i += 41) {
            mm::Configuration q = mm::initialConfiguration(s);
            q.values = {u.lo + (i + 0.5) * (u.hi - u.lo) / 512,
                        v.lo + (j + 0.5) * (v.hi - v.lo) / 512, 0.25};
            const mm::Classification truth = checker.classify(q);
            if (truth == mm::Classification::Contact) continue;
            ++checked;
            agree += truth == raster[j * 512 + i];
        }
    EXPECT_GT(checked, 100u);
    EXPECT_EQ(agree, checked);
}

TEST(PreciseMapSlice, RejectsBadAxesAndRangesLikeTheMap) {
    const mm::PreciseMap& map = rectanglesMap();
    const mm::CSpaceMap& r = map;
    std::vector<mm::Classification> out(16);
    EXPECT_THROW(r.sampleSlice(std::vector<double>{0, 0, 0}, axis(map, 0, 4), axis(map, 0, 4), out),
                 std::invalid_argument);
    EXPECT_THROW(r.sampleSlice(std::vector<double>{0, 0}, axis(map, 0, 4), axis(map, 1, 4), out),
                 std::invalid_argument);
    EXPECT_THROW(r.sampleSlice(std::vector<double>{0, 0, 0}, axis(map, 0, 4), axis(map, 1, 5), out),
                 std::invalid_argument);
    EXPECT_THROW(r.sampleSlice(std::vector<double>{0, 0, 7}, axis(map, 0, 4), axis(map, 1, 4), out),
                 std::out_of_range);
    mm::SliceAxis wide = axis(map, 0, 4);
    wide.hi = 20;
    EXPECT_THROW(r.sampleSlice(std::vector<double>{0, 0, 0}, wide, axis(map, 1, 4), out),
                 std::out_of_range);
}
