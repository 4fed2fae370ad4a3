// The kernel's set operations on sets of the size the thesis meets (Tables 6.1–6.4: Type C
// constraints of hundreds of flats, omnimodels of thousands).
//   first_hit_*:   one segment query (SegmentTracer: tape compiled once; random segments
//                  across [-1.5, 1.5]^6; tolerance 1e-9) on 10,000 flats in 6-D: a random CSG
//                  tree (mostly AIR), and a union of 834 bounded convex cells (an obstacle field).
//   first_hit_cold: the same through firstHit(Set, ...), compiling the tape per query.
//   sweep_*:       sweeping a 1,000-flat 3-D body: Euler z-y-z rotation + 3 translations (a
//                  full 6-DOF omnimodel) as four sweeps and as one sweepPose; plane rotation;
//                  a single translation.
//   slice:         fixing 3 of the 6 dimensions of the 10,000-flat set.
//   substitute:    θ ↦ θ1 + θ0 on a 1,000-flat body swept by rotation.
#include "orienteer/kernel/first_hit.hpp"
#include "orienteer/kernel/slice.hpp"
#include "orienteer/kernel/sweep.hpp"
#include "util/random_csg.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace orienteer::kernel;
using orienteer::testing::RandomSetOptions;
using orienteer::testing::RandomSets;

namespace {

const std::vector<Dimension>& dims6() {
    static const auto dims = orienteer::testing::dimensions("bench_d", 6);
    return dims;
}

const Set& bigSet() {
    static const Set s = [] {
        RandomSets random(7);
        RandomSetOptions options;
        options.flats = 10000;
        options.termProbability = 0.6;
        return random.set(dims6(), options);
    }();
    return s;
}

/// A C-space-obstacle-like set: the union of 834 bounded convex cells (random parallelotopes:
/// 6 random directions, a pair of faces 0.1–0.3 either side of the cell's centre on each), so
/// 10,008 flats scattered through [-1, 1]^6.
const Set& cells() {
    static const Set s = [] {
        RandomSets random(17);
        std::vector<Set> pieces;
        for (int c = 0; c < 834; ++c) {
            const Point centre = random.point(dims6());
            std::vector<Set> faces;
            for (int f = 0; f < 6; ++f) {
                std::vector<FlatTerm> normal;
                double along = 0, norm = 0;
                for (Dimension d : dims6()) {
                    normal.push_back({d, random.uniform(-1, 1)});
                    along += normal.back().coefficient * centre[d];
                    norm += normal.back().coefficient * normal.back().coefficient;
                }
                const double half = random.uniform(0.1, 0.3) * std::sqrt(norm);
                faces.push_back(Set::flat(normal, -along - half)); // n·p ≤ n·c + h
                for (FlatTerm& t : normal)
                    t.coefficient = -t.coefficient;
                faces.push_back(Set::flat(normal, along - half)); // n·p ≥ n·c − h
            }
            pieces.push_back(Set::intersect(faces));
        }
        return Set::unite(pieces);
    }();
    return s;
}

const Set& body3() {
    static const Set s = [] {
        RandomSets random(9);
        RandomSetOptions options;
        options.flats = 1000;
        return random.set({Dimension::named("x"), Dimension::named("y"), Dimension::named("z")},
                          options);
    }();
    return s;
}

std::vector<std::pair<Point, Point>> segments(int count) {
    RandomSets random(13);
    std::vector<std::pair<Point, Point>> result;
    for (int i = 0; i < count; ++i)
        result.emplace_back(random.point(dims6(), -1.5, 1.5), random.point(dims6(), -1.5, 1.5));
    return result;
}

void firstHitBench(benchmark::State& state, const Set& set) {
    SegmentTracer tracer(set);
    const auto queries = segments(256);
    std::size_t i = 0, hits = 0;
    for (auto _ : state) {
        const auto& [a, b] = queries[i++ % queries.size()];
        auto hit = tracer.firstHit(a, b);
        hits += hit.has_value();
        benchmark::DoNotOptimize(hit);
    }
    state.counters["flats"] = double(set.flatCount());
    state.counters["hit_fraction"] = double(hits) / double(i);
}

void BM_FirstHitRandomCsg(benchmark::State& state) {
    firstHitBench(state, bigSet());
}
BENCHMARK(BM_FirstHitRandomCsg)->Name("first_hit_random_csg")->Unit(benchmark::kMicrosecond);

void BM_FirstHitCells(benchmark::State& state) {
    firstHitBench(state, cells());
}
BENCHMARK(BM_FirstHitCells)->Name("first_hit_cells")->Unit(benchmark::kMicrosecond);

void BM_FirstHitCold(benchmark::State& state) {
    const auto queries = segments(16);
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& [a, b] = queries[i++ % queries.size()];
        benchmark::DoNotOptimize(firstHit(bigSet(), a, b));
    }
}
BENCHMARK(BM_FirstHitCold)->Name("first_hit_cold")->Unit(benchmark::kMillisecond);

void BM_SweepSixDof(benchmark::State& state) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y"), z = Dimension::named("z");
    const Dimension phi = Dimension::named("phi"), th = Dimension::named("theta"),
                    psi = Dimension::named("psi"), tx = Dimension::named("tx"),
                    ty = Dimension::named("ty"), tz = Dimension::named("tz");
    Set omni;
    for (auto _ : state) {
        omni = sweepRotateAxes(body3(), {x, y, z}, {{Axis::Z, phi}, {Axis::Y, th}, {Axis::Z, psi}});
        omni = sweepTranslate(sweepTranslate(sweepTranslate(omni, x, tx), y, ty), z, tz);
        benchmark::DoNotOptimize(omni);
    }
    const std::size_t nodes = omni.nodeCount();
    state.counters["body_nodes"] = double(body3().nodeCount());
    state.counters["omni_nodes"] = double(nodes);
}
BENCHMARK(BM_SweepSixDof)->Name("sweep_6dof")->Unit(benchmark::kMillisecond);

void BM_SweepPose(benchmark::State& state) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y"), z = Dimension::named("z");
    const Dimension phi = Dimension::named("phi"), th = Dimension::named("theta"),
                    psi = Dimension::named("psi"), tx = Dimension::named("tx"),
                    ty = Dimension::named("ty"), tz = Dimension::named("tz");
    for (auto _ : state)
        benchmark::DoNotOptimize(sweepPose(body3(), {x, y, z},
                                           {{Axis::X, tx}, {Axis::Y, ty}, {Axis::Z, tz}},
                                           {{Axis::Z, phi}, {Axis::Y, th}, {Axis::Z, psi}}));
}
BENCHMARK(BM_SweepPose)->Name("sweep_pose")->Unit(benchmark::kMillisecond);

void BM_SweepPlane(benchmark::State& state) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y"),
                    th = Dimension::named("theta");
    for (auto _ : state)
        benchmark::DoNotOptimize(sweepRotatePlane(body3(), x, y, th));
}
BENCHMARK(BM_SweepPlane)->Name("sweep_plane")->Unit(benchmark::kMillisecond);

void BM_SweepTranslate(benchmark::State& state) {
    const Dimension x = Dimension::named("x"), tx = Dimension::named("tx");
    for (auto _ : state)
        benchmark::DoNotOptimize(sweepTranslate(body3(), x, tx));
}
BENCHMARK(BM_SweepTranslate)->Name("sweep_translate")->Unit(benchmark::kMillisecond);

void BM_Slice(benchmark::State& state) {
    const Set& s = bigSet();
    Point fixed;
    for (int d = 3; d < 6; ++d)
        fixed.set(dims6()[d], 0.1 * d);
    Set sliced;
    for (auto _ : state) {
        sliced = slice(s, fixed);
        benchmark::DoNotOptimize(sliced);
    }
    const std::size_t nodes = sliced.nodeCount();
    state.counters["nodes_before"] = double(s.nodeCount());
    state.counters["nodes_after"] = double(nodes);
}
BENCHMARK(BM_Slice)->Name("slice")->Unit(benchmark::kMillisecond);

void BM_Substitute(benchmark::State& state) {
    const Dimension x = Dimension::named("x"), y = Dimension::named("y"),
                    th = Dimension::named("theta"), t0 = Dimension::named("theta0"),
                    t1 = Dimension::named("theta1");
    const Set swept = sweepRotatePlane(body3(), x, y, th);
    const Set sum = Set::var(t1) + Set::var(t0);
    for (auto _ : state)
        benchmark::DoNotOptimize(substitute(swept, th, sum));
}
BENCHMARK(BM_Substitute)->Name("substitute")->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
