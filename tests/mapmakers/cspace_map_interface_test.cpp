// What the UI asks of every map through CSpaceMap alone: the trace until prohibited (cell trees
// pass their contact cells; precise maps pass the contact skin), the generic 3-D field (the
// classification coded), and saving (each kind writes its own file; a kind without one says
// so). Ground truth: a hand-built cell tree whose cells are known, and the rectangles scene.
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include <unistd.h>

using namespace orienteer::mapmakers;
using Kind = CellTree::Kind;
using Node = CellTree::Node;

namespace {

/// [0, 4] × [0, 4]: x < 2 → (y < 2 ? safe : prohibited); x ≥ 2 → (y < 1 ? contact : safe).
CellTree tree() {
    std::vector<Node> n = {
        {Kind::Split, 0, 4, 2.0},    {Kind::Split, 1, 3, 2.0}, {Kind::Safe, 0, 0, 0},
        {Kind::Prohibited, 0, 0, 0}, {Kind::Split, 1, 6, 1.0}, {Kind::Contact, 0, 0, 0},
        {Kind::Safe, 0, 0, 0},
    };
    return CellTree("collDetBSD", true, {{"a.x", 0, 4}, {"a.y", 0, 4}}, n);
}

Classification truth(double x, double y) {
    if (x < 2) return y < 2 ? Classification::Safe : Classification::Prohibited;
    return y < 1 ? Classification::Contact : Classification::Safe;
}

Scene scene(const std::string& name) {
    return loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + name);
}

/// A map kind with no file format (and a trivial obstacle: x > 0 prohibited).
class Halfplane : public CSpaceMap {
  public:
    std::string method() const override { return "test-halfplane"; }
    std::size_t dofCount() const override { return 1; }
    bool conservative() const override { return true; }
    ContactMeaning contactMeaning() const override { return ContactMeaning::Surface; }
    Classification classify(std::span<const double> q) const override {
        return q[0] > 0 ? Classification::Prohibited : Classification::Safe;
    }
    TraceResult trace(std::span<const double>, std::span<const double>) const override {
        return {};
    }
    TraceResult traceProhibited(std::span<const double>, std::span<const double>) const override {
        return {};
    }
    MapStats stats() const override { return {}; }
};

} // namespace

TEST(CSpaceMapInterface, ACellTreeTracedUntilProhibitedPassesItsContactCells) {
    const CellTree t = tree();
    {
        // From (3, 3) down: trace stops at the contact cell (y = 1); until prohibited, nothing.
        const double a[2] = {3, 3}, b[2] = {3, 0};
        EXPECT_EQ(t.trace(a, b).classification, Classification::Contact);
        const TraceResult r = t.traceProhibited(a, b);
        EXPECT_EQ(r.classification, Classification::Safe);
        EXPECT_EQ(r.t, 1.0);
    }
    {
        // From inside the contact cell (3, 0.5) to (1, 3): leaves it and enters the prohibited
        // cell x < 2, y ≥ 2 at t = 0.6 (x = 1.8, y = 2); the plain trace stops at once.
        const double a[2] = {3, 0.5}, b[2] = {1, 3};
        EXPECT_EQ(t.trace(a, b).t, 0.0);
        const TraceResult r = t.traceProhibited(a, b);
        EXPECT_EQ(r.classification, Classification::Prohibited);
        EXPECT_NEAR(r.t, 0.6, 1e-12);
    }
    // Random segments: every point before the answer is not prohibited, the point just after
    // it is.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 4);
    int hits = 0;
    for (int i = 0; i < 300; ++i) {
        const double a[2] = {u(rng), u(rng)}, b[2] = {u(rng), u(rng)};
        const TraceResult r = t.traceProhibited(a, b);
        for (int s = 0; s < 200; ++s) {
            const double tt = r.t * s / 200.0;
            if (tt < r.t - 1e-9) {
                ASSERT_NE(truth(a[0] + tt * (b[0] - a[0]), a[1] + tt * (b[1] - a[1])),
                          Classification::Prohibited)
                    << i;
            }
        }
        if (r.classification == Classification::Safe) continue;
        ++hits;
        EXPECT_EQ(r.classification, Classification::Prohibited);
        const double tt = std::min(1.0, r.t + 1e-7);
        EXPECT_EQ(truth(a[0] + tt * (b[0] - a[0]), a[1] + tt * (b[1] - a[1])),
                  Classification::Prohibited)
            << i;
    }
    EXPECT_GT(hits, 30);
}

TEST(CSpaceMapInterface, APreciseMapTracedUntilProhibitedSlidesAlongItsContact) {
    // rectangles: the slider (2 x 1 about its origin) against the block [2, 4] x [-1, 1]; at
    // theta = 0 the C-obstacle is x in [1, 5], y in [-1.5, 1.5] (Minkowski sum by hand).
    const PreciseMap map = PreciseMap::build(scene("rectangles.json"));
    const double contact[3] = {1, 0, 0};
    ASSERT_EQ(map.classify(contact), Classification::Contact);
    // Along the face (y changes): the plain trace stops at once, the prohibited trace not.
    const double along[3] = {1, 1.2, 0};
    EXPECT_EQ(map.trace(contact, along).t, 0.0);
    TraceResult r = map.traceProhibited(contact, along);
    EXPECT_EQ(r.classification, Classification::Safe);
    EXPECT_EQ(r.t, 1.0);
    // Leaving: also free.
    const double away[3] = {-3, 0, 0};
    EXPECT_EQ(map.traceProhibited(contact, away).classification, Classification::Safe);
    // Into the obstacle: at once (within the tolerance), on its boundary.
    const double in[3] = {3, 0, 0};
    r = map.traceProhibited(contact, in);
    EXPECT_NE(r.classification, Classification::Safe);
    EXPECT_LT(r.t * 2, 1e-6);
    // From outside: the entry face x = 1 at t = 0.5, as the plain trace.
    const double from[3] = {-1, 0.3, 0}, to[3] = {3, 0.3, 0};
    r = map.traceProhibited(from, to);
    EXPECT_NE(r.classification, Classification::Safe);
    EXPECT_NEAR(r.t, 0.5, 1e-6);
    EXPECT_NEAR(map.trace(from, to).t, 0.5, 1e-6);
}

TEST(CSpaceMapInterface, TheGenericFieldIsTheCodedClassification) {
    const CellTree t = tree();
    FieldGrid grid{{0, 1, 0}, {0, 0, 0}, {4, 4, 4}, 5};
    const double base[2] = {0, 0};
    EXPECT_THROW(t.sampleField(base, grid), std::invalid_argument); // DOF 0 twice
    // Three DOFs needed: a 2-DOF map cannot have a 3-D field.
    grid.dofs = {0, 1, 2};
    EXPECT_THROW(t.sampleField(base, grid), std::invalid_argument);
    EXPECT_EQ(fieldCode(Classification::Safe), 1.0);
    EXPECT_EQ(fieldCode(Classification::Prohibited), -1.0);
    EXPECT_LT(fieldCode(Classification::Contact), 0.0);
    // Through a classifier of three DOFs: the tree's cells in (x, y), whatever the third.
    grid.n = 9;
    const double base3[3] = {0, 0, 0};
    const SampledField f = sampleClassificationField(
        [&](std::span<const double> q, std::span<Classification> out) {
            for (std::size_t i = 0; i < out.size(); ++i)
                out[i] = truth(q[3 * i], q[3 * i + 1]);
        },
        3, base3, grid);
    ASSERT_EQ(f.values.size(), 9u * 9u * 9u);
    for (std::size_t c = 0; c < 9; ++c)
        for (std::size_t b = 0; b < 9; ++b)
            for (std::size_t a = 0; a < 9; ++a)
                EXPECT_EQ(f.at(a, b, c), fieldCode(truth(0.5 * a, 0.5 * b)));
}

TEST(CSpaceMapInterface, EveryKindSavesItsOwnFileAndOneWithoutAFormatSaysSo) {
    const Scene rect = scene("rectangles.json");
    const auto dir = std::filesystem::temp_directory_path() /
                     ("orienteer_interface_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const PreciseMap precise = PreciseMap::build(rect);
    const CSpaceMap& map = precise;
    const std::string path = (dir / "rect.map").string();
    map.save(path, rect);
    const auto loaded = loadMap(path, rect.contentHash);
    EXPECT_EQ(loaded->method(), "analytic");
    for (const auto& q : {std::vector<double>{1, 0, 0}, {3, 0, 0}, {-5, 0, 0}})
        EXPECT_EQ(loaded->classify(q), map.classify(q));
    // Not this map's scene.
    EXPECT_THROW(map.save((dir / "arm.map").string(), scene("two_link_arm.json")),
                 std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(dir / "arm.map"));
    EXPECT_THROW(Halfplane().save((dir / "half.map").string(), rect), std::logic_error);
    std::filesystem::remove_all(dir);
}
