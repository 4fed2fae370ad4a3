// TapeWriter (kernel/tape_writer.hpp): sets appended one by one into one tape, combined on
// clauses. Ground truth: Tape::compile of the one set the factories make of the same parts, and
// the direct tree walk (evaluate.hpp).
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/set.hpp"
#include "orienteer/kernel/tape.hpp"
#include "orienteer/kernel/tape_writer.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace orienteer::kernel;

namespace {

const Dimension X = Dimension::named("tape_writer.x");
const Dimension Y = Dimension::named("tape_writer.y");

// A part with arithmetic over trig terms, a flat and a constant: sin(x)·k + flat, its pieces
// the kind a contact constraint has.
Set part(double k, double offset) {
    const Set trig = sin(Set::var(X)) * Set::constant(k) + cos(Set::var(Y));
    return trig & Set::flat({{X, 1.0}, {Y, -2.0}}, offset);
}

std::vector<Point> samples() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3, 3);
    std::vector<Point> out;
    for (int i = 0; i < 200; ++i) {
        Point p;
        p.set(X, u(rng));
        p.set(Y, u(rng));
        out.push_back(p);
    }
    return out;
}

} // namespace

// Three parts appended one at a time, each part's set dropped before the next is made (so the
// shared sin(x), cos(y) nodes are made anew each time), then their union written on clauses:
// the tape has what the one DAG of the union would have, each shared node once, and the same
// values bit for bit; its toSet() is that very (hash-consed) set.
TEST(TapeWriter, PartsAppendedOneByOneMakeTheTapeOfTheirUnion) {
    TapeWriter w;
    std::vector<TapeWriter::Ref> refs;
    for (int i = 0; i < 3; ++i)
        refs.push_back(w.append(part(2.0 + i, 0.5 * i)));
    TapeWriter::Ref root = w.binary(Op::Min, refs[0], refs[1]);
    root = w.binary(Op::Min, root, refs[2]);
    const Tape tape = w.finish(root);

    const Set whole = (part(2.0, 0.0) | part(3.0, 0.5)) | part(4.0, 1.0);
    const Tape reference = Tape::compile(whole);
    EXPECT_EQ(tape.size(), reference.size());
    EXPECT_EQ(tape.size(), whole.nodeCount());
    EXPECT_TRUE(tape.toSet() == whole);
    for (const Point& p : samples())
        EXPECT_EQ(evaluate(tape.toSet(), p), evaluate(whole, p));
}

// The same sub-expression appended twice, once in each operand order of a commutative node
// (the DAG orders them by node hash, which a node made again need not keep), is one clause.
TEST(TapeWriter, AnEqualClauseInEitherOperandOrderIsWrittenOnce) {
    TapeWriter w;
    const TapeWriter::Ref a = w.append(sin(Set::var(X)));
    const TapeWriter::Ref b = w.append(cos(Set::var(Y)));
    const std::size_t before = w.size();
    const TapeWriter::Ref ab = w.binary(Op::Add, a, b);
    EXPECT_EQ(w.binary(Op::Add, b, a), ab);
    EXPECT_NE(w.binary(Op::Sub, b, a), w.binary(Op::Sub, a, b));
    EXPECT_EQ(w.append(sin(Set::var(X)) + cos(Set::var(Y))), ab);
    EXPECT_EQ(w.size(), before + 3); // ab and the two subtractions
}

// Clauses the root does not reach are left out of the finished tape; constants and flats are
// told apart by their bits, and a flat moved by flatWithOffset is a new flat with the same terms.
TEST(TapeWriter, FinishKeepsOnlyWhatTheRootReaches) {
    TapeWriter w;
    const TapeWriter::Ref unused = w.append(sin(Set::var(X)) * Set::constant(5.0));
    const TapeWriter::Ref f = w.append(Set::flat({{X, 1.0}}, 1.0));
    const TapeWriter::Ref g = w.flatWithOffset(f, 3.0);
    EXPECT_NE(f, g);
    EXPECT_EQ(w.op(g), Op::Flat);
    EXPECT_EQ(w.value(g), 3.0);
    EXPECT_NE(w.constant(0.0), w.constant(-0.0));
    const TapeWriter::Ref root = w.binary(Op::Max, g, w.constant(0.0));
    EXPECT_GT(w.size(), 3u);
    (void)unused;
    const Tape tape = w.finish(root);
    EXPECT_EQ(tape.size(), 3u); // the moved flat, zero, the max
    EXPECT_EQ(w.size(), 0u);    // finish leaves the writer empty
    Point p;
    p.set(X, -7.0);
    EXPECT_EQ(evaluate(tape.toSet(), p), 0.0); // max(−7 + 3, 0)
    p.set(X, 2.0);
    EXPECT_EQ(evaluate(tape.toSet(), p), 5.0);
}

// A whole tape appended, then raised by a constant: the tape of set + constant.
TEST(TapeWriter, AnAppendedTapeIsTheSetItCompiles) {
    const Set s = part(2.0, 0.25) | part(-1.0, 0.0);
    TapeWriter w;
    const TapeWriter::Ref r = w.append(Tape::compile(s));
    const Tape raised = w.finish(w.binary(Op::Add, r, w.constant(0.125)));
    EXPECT_TRUE(raised.toSet() == s + Set::constant(0.125));
    for (const Point& p : samples())
        EXPECT_EQ(evaluate(raised.toSet(), p), evaluate(s, p) + 0.125);
}
