// The fast classification paths of PreciseMap (the short circuit with its lazily run shared
// clauses and learned order, kernel/short_circuit.hpp; the cell index with its decided cells and
// leaf tapes, mapmakers/src/precise/cell_index.hpp; the batch path choosing between them) give
// exactly the class of the full tape's value, on 10^5 configurations per map: scattered ones and
// ones about the obstacle's surface (bisected to it, then offset by 10^-4 down to 10^-10 of each
// DOF range, and the bisection's end points themselves). The reference is the map's whole tape
// evaluated by the kernel's batch evaluator (every configuration) and by QueryTape (a subset):
// the two give the same value bit for bit (tests/kernel/query_tape_test.cpp).
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include "orienteer/kernel/eval_batch.hpp"
#include "orienteer/kernel/query_tape.hpp"
#include "orienteer/kernel/tape.hpp"

#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace orienteer::mapmakers {
namespace {

Classification classOf(double v, double tolerance) {
    if (std::abs(v) <= tolerance) return Classification::Contact;
    return v < 0 ? Classification::Prohibited : Classification::Safe;
}

class FastClassify : public ::testing::TestWithParam<const char*> {};

TEST_P(FastClassify, SingleAndBatchAgreeWithTheFullTapeScatteredAndNearTheSurface) {
    const Scene scene =
        loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + GetParam());
    const PreciseMap map = PreciseMap::build(scene);
    const std::size_t d = map.dofs().size();
    const std::size_t total = test::sampleBudget(100000), scattered = total / 2;
    std::mt19937 rng(11);
    std::vector<double> configs;
    auto random = [&] {
        for (const Dof& dof : map.dofs())
            configs.push_back(std::uniform_real_distribution<double>(dof.lo, dof.hi)(rng));
    };
    for (std::size_t i = 0; i < scattered; ++i)
        random();
    // Surface points: bisection between a scattered safe and a scattered prohibited one.
    std::vector<std::size_t> safe, prohibited;
    for (std::size_t i = 0; i < scattered; ++i) {
        const auto k = map.classify(std::span<const double>(configs.data() + i * d, d));
        (k == Classification::Safe ? safe : prohibited).push_back(i);
    }
    ASSERT_FALSE(safe.empty());
    ASSERT_FALSE(prohibited.empty());
    const std::size_t surfaces = std::max<std::size_t>(1, (total - scattered) / 100);
    for (std::size_t j = 0; j < surfaces; ++j) {
        const std::size_t s = safe[j % safe.size()], p = prohibited[(j * 7) % prohibited.size()];
        std::vector<double> a(configs.begin() + s * d, configs.begin() + (s + 1) * d);
        std::vector<double> b(configs.begin() + p * d, configs.begin() + (p + 1) * d), m(d);
        for (int it = 0; it < 60; ++it) {
            for (std::size_t k = 0; k < d; ++k)
                m[k] = 0.5 * (a[k] + b[k]);
            (map.classify(m) == Classification::Safe ? a : b) = m;
        }
        configs.insert(configs.end(), a.begin(), a.end());
        configs.insert(configs.end(), b.begin(), b.end());
        for (int i = 2; i < 100; ++i) {
            const double scale = std::pow(10.0, -4 - (i % 7)); // 1e-4 … 1e-10 of the range
            std::uniform_real_distribution<double> jitter(-scale, scale);
            for (std::size_t k = 0; k < d; ++k) {
                const Dof& dof = map.dofs()[k];
                configs.push_back(
                    std::clamp(a[k] + jitter(rng) * (dof.hi - dof.lo), dof.lo, dof.hi));
            }
        }
    }
    const std::size_t count = configs.size() / d;
    // Reference: the whole tape, every configuration.
    std::vector<kernel::Dimension> dims;
    for (const Dof& dof : map.dofs())
        dims.push_back(kernel::Dimension::named(dof.fullName));
    std::uint32_t maxIndex = 0;
    for (auto dim : dims)
        maxIndex = std::max(maxIndex, dim.index());
    std::vector<std::vector<double>> columns(d, std::vector<double>(count));
    for (std::size_t i = 0; i < count; ++i)
        for (std::size_t k = 0; k < d; ++k)
            columns[k][i] = configs[i * d + k];
    std::vector<const double*> coords(maxIndex + 1, nullptr);
    for (std::size_t k = 0; k < d; ++k)
        coords[dims[k].index()] = columns[k].data();
    std::vector<double> values(count);
    kernel::BatchEvaluator batch;
    batch.eval(map.tape(), coords, count, values.data());
    // QueryTape on every 50th: the same values as the batch evaluator.
    const kernel::QueryTape full(map.tape(), dims);
    std::vector<double> slots;
    for (std::size_t i = 0; i < count; i += 50)
        ASSERT_EQ(full.eval(configs.data() + i * d, slots), values[i]) << "configuration " << i;

    std::vector<Classification> batched(count);
    map.classifyBatch(configs, batched);
    std::size_t single = 0, many = 0, near = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const Classification truth = classOf(values[i], map.tolerance());
        single += map.classify(std::span<const double>(configs.data() + i * d, d)) != truth;
        many += batched[i] != truth;
        // Near the surface means within 1e-6 of the tolerance band's edges.
        near += std::abs(std::abs(values[i]) - map.tolerance()) < 1e-6;
    }
    EXPECT_EQ(single, 0u) << "of " << count << " single classifications";
    EXPECT_EQ(many, 0u) << "of " << count << " batch classifications";
    // The near-surface configurations are there: the test would see a rounding-level slip.
    EXPECT_GT(near, count / 10);
}

INSTANTIATE_TEST_SUITE_P(Precise, FastClassify,
                         ::testing::Values("cuboids.json", "plunger_heads_3d.json",
                                           "housing_catch_3d_6dof.json", "plunger_shaft_3d.json",
                                           "housing_catch_2d_polygonised.json", "six_axis_arm.json",
                                           "housing_catch_2d.json", "housing_catch_3d.json"),
                         [](const auto& info) {
                             std::string n = info.param;
                             n = n.substr(0, n.find('.'));
                             return n;
                         });

} // namespace
} // namespace orienteer::mapmakers
