// Tape evaluation and pruning on a C-space-like obstacle set (docs/architecture.md "Kernel").
//
// The set: a seeded union of 625 bounded convex cells in 6-D around random centres in [-1,1]^6,
// each the intersection of 12 axis-aligned faces (half-widths 0.125..0.375) and 4 flats with
// random unit normals, so 10,000 flats, 9,375 max and 624 min clauses; about 1/7 of the cube
// is covered. Real C-space obstacles have this shape: a union over
// contact pairs of intersections of a few constraint halfspaces, each localised in C-space, so
// most of the union is far from any given small box and pruning has structure to exploit.
#include "kernel/random_sets.hpp"

#include "orienteer/kernel/eval_batch.hpp"
#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/eval_point.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/prune.hpp"
#include "orienteer/kernel/tape.hpp"

#include <benchmark/benchmark.h>

using namespace orienteer::kernel;
using orienteer::test::RandomSets;
using orienteer::test::testDimensions;

namespace {

struct Fixture {
    RandomSets gen{2026, testDimensions(6)};
    std::vector<Point> centres;
    Set set = gen.obstacles(625, 4, 0.25, &centres);
    Tape tape = Tape::compile(set);
    std::vector<Point> points;
    std::vector<std::vector<double>> columns;
    std::vector<const double*> coords;
    std::vector<Box> smallBoxes;   // side 2/64: 1/64 of the [-1,1] side
    std::vector<Box> mediumBoxes;  // side 2/8
    std::vector<Box> surfaceBoxes; // side 2/64, centred on the obstacles' surface

    Fixture() {
        const std::size_t n = 4096;
        for (std::size_t i = 0; i < n; ++i)
            points.push_back(gen.point(1.0));
        std::uint32_t maxIndex = 0;
        for (Dimension d : gen.dims())
            maxIndex = std::max(maxIndex, d.index() + 1);
        coords.assign(maxIndex, nullptr);
        for (Dimension d : gen.dims()) {
            columns.emplace_back();
            for (const Point& p : points)
                columns.back().push_back(p[d]);
        }
        for (std::size_t k = 0; k < gen.dims().size(); ++k)
            coords[gen.dims()[k].index()] = columns[k].data();
        // Surface points: bisect from a cell centre (SOLID) outward to where the set is AIR.
        PointEvaluator pe(tape);
        for (int i = 0; i < 256; ++i) {
            const Point& c = centres[static_cast<std::size_t>(i) * 2];
            Point dir = gen.point(1.0), lo = c, hi;
            for (Dimension d : gen.dims())
                hi.set(d, c[d] + 0.5 * dir[d]);
            if (pe.eval(lo) >= 0 || pe.eval(hi) <= 0) continue;
            for (int k = 0; k < 50; ++k) {
                Point mid;
                for (Dimension d : gen.dims())
                    mid.set(d, 0.5 * (lo[d] + hi[d]));
                (pe.eval(mid) < 0 ? lo : hi) = mid;
            }
            Box b;
            for (Dimension d : gen.dims())
                b.set(d, Interval(lo[d] - 1.0 / 64, lo[d] + 1.0 / 64));
            surfaceBoxes.push_back(b);
        }
        for (int i = 0; i < 256; ++i)
            smallBoxes.push_back(gen.box(1.0 / 64, 1.0));
        for (int i = 0; i < 256; ++i)
            mediumBoxes.push_back(gen.box(1.0 / 8, 1.0));
        // box(h) draws half-widths in [0, h]: use the full half-width for a fixed side
        for (auto* boxes : {&smallBoxes, &mediumBoxes})
            for (Box& b : *boxes)
                for (Dimension d : gen.dims()) {
                    double c = b[d].mid(), h = boxes == &smallBoxes ? 1.0 / 64 : 1.0 / 8;
                    b.set(d, Interval(c - h, c + h));
                }
    }
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

void BM_PointEvaluator(benchmark::State& state) {
    Fixture& f = fixture();
    PointEvaluator pe(f.tape);
    std::size_t i = 0;
    double sink = 0;
    for (auto _ : state) {
        sink += pe.eval(f.points[i++ % f.points.size()]);
    }
    benchmark::DoNotOptimize(sink);
    state.counters["points/s"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["clauses/s"] =
        benchmark::Counter(double(state.iterations() * f.tape.size()), benchmark::Counter::kIsRate);
    state.counters["clauses"] = double(f.tape.size());
}
BENCHMARK(BM_PointEvaluator);

void BM_BatchEvaluator(benchmark::State& state) {
    Fixture& f = fixture();
    BatchEvaluator be;
    std::vector<double> out(f.points.size());
    for (auto _ : state) {
        be.eval(f.tape, f.coords, f.points.size(), out.data());
        benchmark::DoNotOptimize(out.data());
    }
    double n = double(state.iterations() * f.points.size());
    state.counters["points/s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
    state.counters["clauses/s"] =
        benchmark::Counter(n * double(f.tape.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BatchEvaluator)->Unit(benchmark::kMillisecond);

void BM_IntervalEvaluator(benchmark::State& state) {
    Fixture& f = fixture();
    IntervalEvaluator ie;
    std::size_t i = 0;
    for (auto _ : state) {
        Interval r = ie.eval(f.tape, f.smallBoxes[i++ % f.smallBoxes.size()]);
        benchmark::DoNotOptimize(r);
    }
    state.counters["boxes/s"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_IntervalEvaluator)->Unit(benchmark::kMicrosecond);

template <PruneMode mode> void BM_EvalAndPrune(benchmark::State& state) {
    Fixture& f = fixture();
    const std::vector<Box>& boxes = state.range(0) == 0    ? f.surfaceBoxes
                                    : state.range(0) == 64 ? f.smallBoxes
                                                           : f.mediumBoxes;
    IntervalEvaluator ie;
    std::size_t i = 0;
    double total = 0, count = 0, longest = 0;
    for (auto _ : state) {
        auto [range, pruned] = ie.evalAndPrune(f.tape, boxes[i++ % boxes.size()], mode);
        total += double(pruned.size());
        longest = std::max(longest, double(pruned.size()));
        ++count;
        benchmark::DoNotOptimize(range);
    }
    state.counters["boxes/s"] = benchmark::Counter(count, benchmark::Counter::kIsRate);
    state.counters["boxes"] = double(boxes.size());
    state.counters["full_len"] = double(f.tape.size());
    state.counters["mean_pruned_len"] = total / count;
    state.counters["max_pruned_len"] = longest;
    state.counters["shrink_x"] = double(f.tape.size()) / (total / count);
}
// Arg: 64 = random boxes of side 1/64, 0 = boxes of side 1/64 on the surface, 8 = side 1/8.
BENCHMARK(BM_EvalAndPrune<PruneMode::Exact>)
    ->Arg(64)
    ->Arg(0)
    ->Arg(8)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvalAndPrune<PruneMode::Membership>)
    ->Arg(64)
    ->Arg(0)
    ->Arg(8)
    ->Unit(benchmark::kMicrosecond);

// Pruning overhead on a small tape (one cell: 14 flats, 27 clauses) over boxes crossing it.
template <bool prune> void BM_SmallTape(benchmark::State& state) {
    RandomSets gen(7, testDimensions(6));
    std::vector<Point> centres;
    Tape tape = Tape::compile(gen.obstacles(1, 2, 0.4, &centres));
    std::vector<Box> boxes;
    for (int i = 0; i < 64; ++i) {
        Box b;
        for (Dimension d : gen.dims()) {
            double c = centres[0][d] + gen.uniform(-0.4, 0.4);
            b.set(d, Interval(c - 0.05, c + 0.05));
        }
        boxes.push_back(b);
    }
    IntervalEvaluator ie;
    std::size_t i = 0;
    for (auto _ : state) {
        const Box& b = boxes[i++ % boxes.size()];
        if constexpr (prune) {
            auto r = ie.evalAndPrune(tape, b);
            benchmark::DoNotOptimize(r);
        } else {
            Interval r = ie.eval(tape, b);
            benchmark::DoNotOptimize(r);
        }
    }
    state.counters["clauses"] = double(tape.size());
}
BENCHMARK(BM_SmallTape<false>);
BENCHMARK(BM_SmallTape<true>);

void BM_PrunedPointEvaluator(benchmark::State& state) {
    // Point evaluation on the tape pruned to a 1/64 box on the surface, at points inside it.
    Fixture& f = fixture();
    const Box& box = f.surfaceBoxes[0];
    Tape pruned = prune(f.tape, box);
    std::vector<Point> pts;
    for (int i = 0; i < 1024; ++i)
        pts.push_back(f.gen.pointIn(box));
    PointEvaluator pe(pruned);
    std::size_t i = 0;
    double sink = 0;
    for (auto _ : state)
        sink += pe.eval(pts[i++ % pts.size()]);
    benchmark::DoNotOptimize(sink);
    state.counters["points/s"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["clauses"] = double(pruned.size());
}
BENCHMARK(BM_PrunedPointEvaluator);

void BM_Compile(benchmark::State& state) {
    Fixture& f = fixture();
    for (auto _ : state) {
        Tape t = Tape::compile(f.set);
        benchmark::DoNotOptimize(t);
    }
}
BENCHMARK(BM_Compile)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
