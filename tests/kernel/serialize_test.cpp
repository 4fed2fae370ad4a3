#include "kernel/random_sets.hpp"

#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/serialize.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <sstream>

using namespace orienteer::kernel;
using orienteer::test::RandomSets;
using orienteer::test::testDimensions;

namespace {

std::string bytesOf(const Set& s) {
    std::ostringstream os;
    writeSet(os, s);
    return os.str();
}

Set fromBytes(const std::string& bytes) {
    std::istringstream is(bytes);
    return readSet(is);
}

// Builds streams by hand, following the layout documented in serialize.hpp.
struct StreamBuilder {
    std::string out;
    StreamBuilder& raw(std::string_view s) {
        out += s;
        return *this;
    }
    StreamBuilder& u8(std::uint8_t v) {
        out += static_cast<char>(v);
        return *this;
    }
    StreamBuilder& u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i)
            out += static_cast<char>((v >> (8 * i)) & 0xff);
        return *this;
    }
    StreamBuilder& f64(double v) {
        auto u = std::bit_cast<std::uint64_t>(v);
        for (int i = 0; i < 8; ++i)
            out += static_cast<char>((u >> (8 * i)) & 0xff);
        return *this;
    }
    StreamBuilder& header(std::vector<std::string> names, std::uint32_t version = 1) {
        raw("OrntSet\n").u32(version).u32(static_cast<std::uint32_t>(names.size()));
        for (const std::string& n : names)
            u32(static_cast<std::uint32_t>(n.size())).raw(n);
        return *this;
    }
};

std::string errorOf(const std::string& bytes) {
    try {
        fromBytes(bytes);
    } catch (const FormatError& e) {
        return e.what();
    }
    return "(no error)";
}

constexpr std::uint8_t op(Op o) {
    return static_cast<std::uint8_t>(o);
}

} // namespace

TEST(Serialize, RoundTripGivesTheSameNode) {
    for (int i = 0; i < 200; ++i) {
        RandomSets gen(500 + i, testDimensions(2 + i % 7));
        Set s = i % 4 == 0 ? gen.obstacles(20, 5, 0.2) : gen.csg(6);
        Set back = fromBytes(bytesOf(s));
        EXPECT_EQ(back, s) << "set " << i;
        EXPECT_EQ(bytesOf(back), bytesOf(s));
    }
}

TEST(Serialize, DoublesAreBitExact) {
    for (double v : {0.1, -0.0, 1e-310, std::numeric_limits<double>::infinity(), -1.0 / 3,
                     std::numeric_limits<double>::quiet_NaN()}) {
        Set back = fromBytes(bytesOf(Set::constant(v)));
        EXPECT_EQ(std::bit_cast<std::uint64_t>(back.node()->value()),
                  std::bit_cast<std::uint64_t>(v));
    }
    Dimension x = Dimension::named("x"), y = Dimension::named("y");
    Set f = Set::flat({{x, 0.3}, {y, -0.7}}, 0.123456789);
    Set back = fromBytes(bytesOf(f));
    ASSERT_EQ(back, f);
    EXPECT_EQ(back.node()->terms()[1].coefficient, f.node()->terms()[1].coefficient);
}

TEST(Serialize, SharingIsPreserved) {
    // 40 levels of s*s + s: 2^40 tree nodes, 81 DAG nodes.
    Set s = Set::flat({{Dimension::named("x"), 1.0}}, 0.5);
    for (int i = 0; i < 40; ++i)
        s = s * s + s;
    std::string bytes = bytesOf(s);
    EXPECT_LT(bytes.size(), 1000u);
    EXPECT_EQ(fromBytes(bytes), s);
}

TEST(Serialize, DimensionsAreReferredToByName) {
    // A stream from "another process": dimension names this process has never seen.
    StreamBuilder b;
    b.header({"never_seen_q", "never_seen_p"})
        .u32(2)
        .u8(op(Op::Flat))
        .u32(1)
        .u32(1)
        .f64(1.0)
        .f64(-2.0) // never_seen_p - 2 <= 0
        .u8(op(Op::Neg))
        .u32(0)
        .raw("END\n");
    Set s = fromBytes(b.out);
    ASSERT_EQ(s.dimensions().size(), 1u);
    EXPECT_EQ(s.dimensions()[0].name(), "never_seen_p");
    EXPECT_EQ(evaluate(s, Point{{Dimension::named("never_seen_p"), 5.0}}), -3.0);
    EXPECT_EQ(bytesOf(s).find("never_seen_q"), std::string::npos); // unused names are not written
}

TEST(Serialize, TruncatedStreamsAreReported) {
    RandomSets gen(77, testDimensions(3));
    std::string bytes = bytesOf(gen.csg(5));
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        std::string e = errorOf(bytes.substr(0, n));
        EXPECT_NE(e.find("truncated set stream: expected"), std::string::npos) << n << ": " << e;
        EXPECT_NE(e.find("at byte " + std::to_string(n)), std::string::npos) << n << ": " << e;
    }
}

TEST(Serialize, CorruptionMessagesNameTheProblem) {
    std::string good = bytesOf(Set::flat({{Dimension::named("x"), 1.0}}, 0.0));
    std::string badMagic = good;
    badMagic[0] = 'X';
    EXPECT_EQ(errorOf(badMagic), "not an Orienteer set stream: bad magic (expected \"OrntSet\")");
    EXPECT_EQ(errorOf(StreamBuilder().header({}, 2).out),
              "set stream version 2 is not supported (this program reads version 1 or earlier)");
    EXPECT_EQ(errorOf(StreamBuilder().header({}).u32(1).u8(99).out), "node 0: bad opcode 99");
    EXPECT_EQ(errorOf(StreamBuilder()
                          .header({})
                          .u32(2)
                          .u8(op(Op::Constant))
                          .f64(1)
                          .u8(op(Op::Add))
                          .u32(0)
                          .u32(1)
                          .out),
              "node 1: child index 1 out of range (must refer to one of the 1 earlier nodes)");
    EXPECT_EQ(errorOf(StreamBuilder().header({"x"}).u32(1).u8(op(Op::Var)).u32(3).out),
              "node 0: dimension reference 3 out of range (1 dimensions)");
    EXPECT_EQ(errorOf(StreamBuilder()
                          .header({"x"})
                          .u32(1)
                          .u8(op(Op::Flat))
                          .u32(1)
                          .u32(0)
                          .f64(2.0)
                          .f64(0.0)
                          .raw("END\n")
                          .out),
              "node 0: flat normal is not of unit length");
    EXPECT_EQ(errorOf(StreamBuilder().header({"x", "x"}).out),
              "dimension 1: name 'x' appears twice in the dimension table");
    EXPECT_EQ(errorOf(StreamBuilder().header({}).u32(0).out), "set stream has no nodes");
    EXPECT_EQ(
        errorOf(StreamBuilder().header({}).u32(1).u8(op(Op::Constant)).f64(1).raw("EN!\n").out),
        "set stream: missing end marker \"END\" at byte 29");
    EXPECT_EQ(
        errorOf(StreamBuilder().header({}).u32(1).u8(op(Op::Constant)).f64(1).raw("END\n").out),
        "(no error)");
}

TEST(Serialize, RandomMutationsNeverCrash) {
    RandomSets gen(99, testDimensions(4));
    std::string good = bytesOf(gen.csg(6) | gen.obstacles(5, 4, 0.3));
    std::mt19937_64 rng(1234);
    int errors = 0, reads = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::string bytes = good;
        int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits; ++e) {
            std::size_t at = rng() % bytes.size();
            switch (rng() % 3) {
            case 0:
                bytes[at] = static_cast<char>(rng());
                break;
            case 1:
                bytes.erase(at, 1 + rng() % 8);
                break;
            default:
                bytes.insert(at, 1, static_cast<char>(rng()));
            }
            if (bytes.empty()) bytes = "x";
        }
        try {
            Set s = fromBytes(bytes);
            ++reads;
            (void)s.nodeCount();
        } catch (const FormatError&) {
            ++errors;
        }
    }
    EXPECT_GT(errors, 1000); // most corruptions are detected, none crashes
    EXPECT_EQ(errors + reads, 3000);
}
