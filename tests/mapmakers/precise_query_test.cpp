// PreciseMap's query side (per-thread pruned-tape cache, compact evaluator, prunable rewrite)
// answers exactly what the unpruned tape of the built obstacle answers: the same potential bit
// for bit and the same classification, for scattered queries, slider drags through the surface,
// jitter about surface points, repeated queries, interleaved maps and several threads.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include "orienteer/kernel/eval_point.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/tape.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace orienteer::mapmakers {
namespace {

Scene resourceScene(const std::string& file) {
    return loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file);
}

// The reference: the obstacle compiled as built, no rewrite, no pruning, kernel evaluator.
struct Reference {
    explicit Reference(const PreciseMap& m) : map(m), tape(kernel::Tape::compile(m.obstacle())) {
        for (const Dof& d : m.dofs())
            dims.push_back(kernel::Dimension::named(d.fullName));
    }
    double potential(const std::vector<double>& q) {
        kernel::Point p;
        for (std::size_t i = 0; i < q.size(); ++i)
            p.set(dims[i], q[i]);
        return eval.eval(tape, p);
    }
    Classification classify(const std::vector<double>& q) {
        const double v = potential(q);
        if (std::abs(v) <= map.tolerance()) return Classification::Contact;
        return v < 0 ? Classification::Prohibited : Classification::Safe;
    }
    const PreciseMap& map;
    kernel::Tape tape;
    std::vector<kernel::Dimension> dims;
    kernel::PointEvaluator eval;
};

std::vector<double> randomConfig(const std::vector<Dof>& dofs, std::mt19937& rng) {
    std::vector<double> q;
    for (const Dof& d : dofs)
        q.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
    return q;
}

// Configurations on the obstacle's surface: bisection between a safe and a prohibited one.
std::vector<std::vector<double>> surfacePoints(Reference& ref, std::size_t count,
                                               std::mt19937& rng) {
    const auto& dofs = ref.map.dofs();
    std::vector<std::vector<double>> safe, prohibited, out;
    // Candidates by the map's batch path (only a generator here), checked by the reference.
    const std::size_t n = 5000, d = dofs.size();
    std::vector<double> flat;
    for (std::size_t i = 0; i < n; ++i)
        for (double v : randomConfig(dofs, rng))
            flat.push_back(v);
    std::vector<Classification> k(n);
    ref.map.classifyBatch(flat, k);
    for (std::size_t i = 0; i < n && (safe.size() < count || prohibited.size() < count); ++i) {
        std::vector<double> q(flat.begin() + i * d, flat.begin() + (i + 1) * d);
        if (k[i] == Classification::Safe && safe.size() < count) safe.push_back(q);
        if (k[i] == Classification::Prohibited && prohibited.size() < count)
            prohibited.push_back(q);
    }
    for (std::size_t j = 0; j < std::min({count, safe.size(), prohibited.size()}); ++j) {
        auto a = safe[j], b = prohibited[j];
        for (int it = 0; it < 60; ++it) {
            std::vector<double> m(a.size());
            for (std::size_t k = 0; k < a.size(); ++k)
                m[k] = 0.5 * (a[k] + b[k]);
            (ref.classify(m) == Classification::Safe ? a : b) = m;
        }
        out.push_back(a);
    }
    return out;
}

// The query sequences a user produces: scattered, drags along each DOF through surface points
// (steps of 1/2000 of the range, then 1/200), jitter about them, and the same query repeated.
std::vector<std::vector<double>> querySequence(Reference& ref, std::uint32_t seed) {
    std::mt19937 rng(seed);
    const auto& dofs = ref.map.dofs();
    std::vector<std::vector<double>> seq;
    for (int i = 0; i < 400; ++i) // scattered: the cold (short-circuit) path
        seq.push_back(randomConfig(dofs, rng));
    const auto surface = surfacePoints(ref, 3, rng);
    EXPECT_FALSE(surface.empty()) << "no prohibited configuration found: nothing to test";
    auto clamp = [&](std::vector<double> q) {
        for (std::size_t k = 0; k < q.size(); ++k)
            q[k] = std::clamp(q[k], dofs[k].lo, dofs[k].hi);
        return q;
    };
    for (const auto& s : surface) {
        for (std::size_t k = 0; k < dofs.size(); ++k)
            for (double frac : {1.0 / 2000, 1.0 / 200}) {
                const double step = (dofs[k].hi - dofs[k].lo) * frac;
                for (int i = -40; i <= 40; ++i) {
                    auto q = s;
                    q[k] += i * step;
                    seq.push_back(clamp(q));
                }
            }
        std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
        for (int i = 0; i < 100; ++i) {
            auto q = s;
            for (std::size_t k = 0; k < q.size(); ++k)
                q[k] += jitter(rng) * (dofs[k].hi - dofs[k].lo);
            seq.push_back(clamp(q));
        }
        for (int i = 0; i < 5; ++i)
            seq.push_back(s);
    }
    return seq;
}

void expectSameAnswers(const std::string& file) {
    SCOPED_TRACE(file);
    const PreciseMap map = PreciseMap::build(resourceScene(file));
    Reference ref(map);
    std::size_t contact = 0, nonSafe = 0, i = 0;
    for (const auto& q : querySequence(ref, 7)) {
        const double expected = ref.potential(q);
        const Classification k = ref.classify(q);
        // classify and potential alternate, so both read caches the other one filled.
        if (i++ % 2) {
            ASSERT_EQ(map.classify(q), k) << "query " << i;
            ASSERT_EQ(map.potential(q), expected) << "query " << i;
        } else {
            ASSERT_EQ(map.potential(q), expected) << "query " << i;
            ASSERT_EQ(map.classify(q), k) << "query " << i;
        }
        contact += k == Classification::Contact;
        nonSafe += k != Classification::Safe;
    }
    EXPECT_GT(nonSafe, 100u) << "the sequences must cross the obstacle";
    (void)contact;
}

TEST(PreciseQuery, RectanglesAnswerAsTheUnprunedTape) {
    expectSameAnswers("rectangles.json");
}
TEST(PreciseQuery, HousingCatch2dAnswersAsTheUnprunedTape) {
    expectSameAnswers("housing_catch_2d.json");
}
TEST(PreciseQuery, CuboidsAnswerAsTheUnprunedTape) {
    expectSameAnswers("cuboids.json");
}
TEST(PreciseQuery, PlungerHeadsAnswerAsTheUnprunedTape) {
    expectSameAnswers("plunger_heads_3d.json");
}
TEST(PreciseQuery, HousingCatch3dAnswersAsTheUnprunedTape) {
    expectSameAnswers("housing_catch_3d.json");
}

// Two maps queried in turn from one thread, and one map from four threads at once: every
// thread's cache is its own and a cache never answers for the wrong map.
TEST(PreciseQuery, InterleavedMapsAndThreadsAnswerAsTheUnprunedTape) {
    const PreciseMap a = PreciseMap::build(resourceScene("cuboids.json"));
    const PreciseMap b = PreciseMap::build(resourceScene("plunger_heads_3d.json"));
    Reference refA(a), refB(b);
    const auto seqA = querySequence(refA, 3), seqB = querySequence(refB, 4);
    std::vector<double> expectedA, expectedB;
    for (const auto& q : seqA)
        expectedA.push_back(refA.potential(q));
    for (const auto& q : seqB)
        expectedB.push_back(refB.potential(q));
    for (std::size_t i = 0; i < std::min(seqA.size(), seqB.size()); i += 3) {
        ASSERT_EQ(a.potential(seqA[i]), expectedA[i]);
        ASSERT_EQ(b.potential(seqB[i]), expectedB[i]);
    }
    std::vector<std::thread> threads;
    std::vector<int> wrong(4, 0);
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (std::size_t i = t; i < seqB.size(); i += 1 + (t % 2))
                wrong[t] += b.potential(seqB[i]) != expectedB[i];
        });
    for (auto& th : threads)
        th.join();
    for (int t = 0; t < 4; ++t)
        EXPECT_EQ(wrong[t], 0) << "thread " << t;
}

} // namespace
} // namespace orienteer::mapmakers
