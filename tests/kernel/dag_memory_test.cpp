// What a DAG node and a compiled clause hold, as the counting allocator counts it (malloc chunks,
// kernel_tests links it): a precise map's build peak is mostly its obstacle's tape, with each
// contact constraint's DAG while it is appended (kernel/tape_writer.hpp; sets loaded from map
// files are held whole), tests/bench/mapmakers_precise_bench.cpp, thesis Table 6.6's memory
// column; these budgets keep a layout change from quietly doubling it.
#include "orienteer/kernel/memory_meter.hpp"
#include "orienteer/kernel/set.hpp"
#include "orienteer/kernel/tape.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

using namespace orienteer::kernel;

namespace {

// sin(sin(… sin(x))): n distinct unary nodes above one leaf, nothing else.
Set chain(const char* dim, std::size_t n) {
    Set s = Set::var(Dimension::named(dim));
    for (std::size_t i = 0; i < n; ++i)
        s = sin(s);
    return s;
}

// The union of sin(x)·2, sin(x)·3, … sin(x)·(n + 1), a balanced tree (a map's shape: wide and
// shallow): about 3n distinct nodes.
Set tree(const char* dim, std::size_t n) {
    const Set x = sin(Set::var(Dimension::named(dim)));
    std::vector<Set> terms;
    for (std::size_t i = 0; i < n; ++i)
        terms.push_back(x * Set::constant(2.0 + static_cast<double>(i)));
    return Set::unite(terms);
}

} // namespace

// A node and its shared_ptr control block are one 112-byte chunk (make_shared) and its
// hash-consing slot 8 bytes at 2 to 4 slots a node: at most 144. (A separate control block and a
// 32-byte {hash, pointer, weak_ptr} slot made it up to 256.)
TEST(DagMemory, AnInternedNodeHoldsAtMost160Bytes) {
    ASSERT_TRUE(memory::counting());
    constexpr std::size_t n = 100000;
    const std::size_t before = memory::liveBytes().value();
    const Set s = chain("dag_memory.x", n);
    const std::size_t held = memory::liveBytes().value() - before;
    EXPECT_EQ(s.nodeCount(), n + 1);
    EXPECT_LE(held, 160 * n) << held / n << " bytes a node";
}

// A tape keeps 32 bytes a clause and a sign flag; compiling needs little more than the tape
// beside the DAG. The tape is just above a power of two clauses, where clauses pushed into a vector
// grown by doubling would keep twice the tape for its life.
TEST(DagMemory, ACompiledTapeHoldsNoSlack) {
    ASSERT_TRUE(memory::counting());
    constexpr std::size_t n = ((std::size_t{1} << 17) + 100) / 3;
    const Set s = tree("dag_memory.y", n);
    const std::size_t before = memory::liveBytes().value();
    Tape tape;
    std::size_t peak = 0;
    {
        const memory::PeakScope scope;
        tape = Tape::compile(s);
        peak = scope.peakBytes().value();
    }
    const std::size_t held = memory::liveBytes().value() - before;
    ASSERT_EQ(tape.size(), s.nodeCount()); // one clause a distinct node
    ASSERT_GT(tape.size(), std::size_t{1} << 17);
    EXPECT_LE(held, 40 * tape.size()) << held / tape.size() << " bytes a clause";
    EXPECT_LE(peak, 96 * tape.size()) << peak / tape.size() << " bytes a clause at the peak";
}
