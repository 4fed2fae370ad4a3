#include "tape_booleans.hpp"

#include <algorithm>
#include <vector>

namespace orienteer::mapmakers::detail {

using kernel::Op;
using kernel::TapeWriter;

namespace {

bool isConstant(const TapeWriter& w, Clause c) {
    return w.op(c) == Op::Constant;
}

// Set::unite / Set::intersect: a balanced binary tree of operator| / operator& over operands
// that are none of them constant, where the factories' one rule left is a == b → a.
Clause balanced(TapeWriter& w, std::span<const Clause> parts, Op op) {
    if (parts.size() == 1) return parts[0];
    const std::size_t half = parts.size() / 2;
    const Clause l = balanced(w, parts.first(half), op), r = balanced(w, parts.subspan(half), op);
    return l == r ? l : w.binary(op, l, r);
}

// contact_constraint.cpp exactBoolean, clause for clause.
Clause exactBoolean(TapeWriter& w, std::span<const Clause> parts, bool isUnion) {
    std::vector<Clause> varying;
    bool haveConstant = false;
    double c = 0;
    for (Clause x : parts) {
        if (!isConstant(w, x)) {
            varying.push_back(x);
            continue;
        }
        const double v = w.value(x);
        c = !haveConstant ? v : isUnion ? std::min(c, v) : std::max(c, v);
        haveConstant = true;
    }
    if (varying.empty()) return w.constant(haveConstant ? c : isUnion ? 1.0 : -1.0);
    const Op op = isUnion ? Op::Min : Op::Max;
    const Clause m = balanced(w, varying, op);
    if (!haveConstant) return m;
    // m − c (operator−: a flat takes the constant into its offset), then min/max with a zero
    // constant (the booleans keep a zero operand), then + c (the min/max is no flat).
    Clause shifted = m;
    if (c != 0)
        shifted = w.op(m) == Op::Flat ? w.flatWithOffset(m, w.value(m) - c)
                                      : w.binary(Op::Sub, m, w.constant(c));
    const Clause bounded = w.binary(op, shifted, w.constant(0.0));
    return c == 0 ? bounded : w.binary(Op::Add, bounded, w.constant(c));
}

} // namespace

Clause exactUnion(TapeWriter& tape, std::span<const Clause> parts) {
    return exactBoolean(tape, parts, true);
}
Clause exactIntersection(TapeWriter& tape, std::span<const Clause> parts) {
    return exactBoolean(tape, parts, false);
}

Clause plusConstant(TapeWriter& w, Clause s, double c) {
    if (isConstant(w, s)) return w.constant(w.value(s) + c);
    if (c == 0) return s;
    if (w.op(s) == Op::Flat) return w.flatWithOffset(s, w.value(s) + c);
    return w.binary(Op::Add, s, w.constant(c));
}

} // namespace orienteer::mapmakers::detail
