#pragma once
// The one operator dispatch of the kernel (internal). Every evaluator, whatever its value type,
// goes through it, so they cannot disagree about what an opcode means:
//
//   visitOp(op, f)        the single switch over opcodes: calls f(OpTag<op>{}) with the opcode
//                         as a compile-time constant, so f's body is specialised (and inlined)
//                         per opcode; an opcode outside the enum throws std::logic_error.
//   apply<op>(a, b, e)    what operator `op` computes, for T = double (tape point and batch
//                         evaluators, the query tape, constant folding), Interval (interval
//                         evaluation and pruning, interval.hpp) and Set (applyOp: rebuilding a
//                         node through the factories).
//
// Point and interval values use the same sequence of roundings per operator (powInt and
// ssqrtValue in set.hpp; interval.cpp's outward steps), so the interval bounds contain the point
// values (thesis §3.2.9). The leaves (Constant, Var, Flat) read an evaluator's own inputs, so
// each evaluator handles them itself in its visitOp callback.
#include "orienteer/kernel/interval.hpp"
#include "orienteer/kernel/set.hpp"

#include "dag.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace orienteer::kernel::detail {

/// An opcode as a type: f(OpTag<Op::Add>{}) lets f branch on it with `if constexpr`.
template <Op O> using OpTag = std::integral_constant<Op, O>;

/// Throws std::logic_error naming the opcode (its name, or its number when outside the enum)
/// and saying that it is not an operator of the kernel: the one behaviour for an opcode an
/// evaluator cannot apply.
[[noreturn]] void notAnOperator(Op op);

/// The one switch over opcodes: f(OpTag<op>{}) for every opcode of the enum, leaves included.
template <class F> inline decltype(auto) visitOp(Op op, F&& f) {
    switch (op) {
    case Op::Constant:
        return f(OpTag<Op::Constant>{});
    case Op::Var:
        return f(OpTag<Op::Var>{});
    case Op::Flat:
        return f(OpTag<Op::Flat>{});
    case Op::Neg:
        return f(OpTag<Op::Neg>{});
    case Op::Abs:
        return f(OpTag<Op::Abs>{});
    case Op::Sin:
        return f(OpTag<Op::Sin>{});
    case Op::Cos:
        return f(OpTag<Op::Cos>{});
    case Op::Sqrt:
        return f(OpTag<Op::Sqrt>{});
    case Op::Ssqrt:
        return f(OpTag<Op::Ssqrt>{});
    case Op::Pow:
        return f(OpTag<Op::Pow>{});
    case Op::Add:
        return f(OpTag<Op::Add>{});
    case Op::Sub:
        return f(OpTag<Op::Sub>{});
    case Op::Mul:
        return f(OpTag<Op::Mul>{});
    case Op::Div:
        return f(OpTag<Op::Div>{});
    case Op::Min:
        return f(OpTag<Op::Min>{});
    case Op::Max:
        return f(OpTag<Op::Max>{});
    }
    notAnOperator(op);
}

/// Operand clauses a clause of this opcode reads (0 for leaves).
constexpr int arity(Op op) {
    return isLeaf(op) ? 0 : isUnary(op) ? 1 : 2;
}

namespace value {
// The functions of the operators on doubles and sets under the names the interval functions
// have (interval.hpp); apply() calls them unqualified, so Interval and Set arguments find theirs
// by argument-dependent lookup.
inline double abs(double a) {
    return std::abs(a);
}
inline double sin(double a) {
    return std::sin(a);
}
inline double cos(double a) {
    return std::cos(a);
}
inline double sqrt(double a) {
    return std::sqrt(a);
}
inline double ssqrt(double a) {
    return ssqrtValue(a);
}
inline double pow(double a, unsigned n) {
    return powInt(a, n);
}
inline double min(double a, double b) {
    return std::min(a, b);
}
inline double max(double a, double b) {
    return std::max(a, b);
}
inline Set min(const Set& a, const Set& b) {
    return a | b; // union
}
inline Set max(const Set& a, const Set& b) {
    return a & b; // intersection
}

/// Unary operator `op` of a (`exponent`: Pow only).
template <Op op, class T> inline T unary(const T& a, unsigned exponent = 0) {
    static_assert(isUnary(op));
    if constexpr (op == Op::Neg)
        return -a;
    else if constexpr (op == Op::Abs)
        return abs(a);
    else if constexpr (op == Op::Sin)
        return sin(a);
    else if constexpr (op == Op::Cos)
        return cos(a);
    else if constexpr (op == Op::Sqrt)
        return sqrt(a);
    else if constexpr (op == Op::Ssqrt)
        return ssqrt(a);
    else
        return pow(a, exponent);
}

/// Binary operator `op` of a and b.
template <Op op, class T> inline T binary(const T& a, const T& b) {
    static_assert(isBinary(op));
    if constexpr (op == Op::Add)
        return a + b;
    else if constexpr (op == Op::Sub)
        return a - b;
    else if constexpr (op == Op::Mul)
        return a * b;
    else if constexpr (op == Op::Div)
        return a / b;
    else if constexpr (op == Op::Min)
        return min(a, b);
    else
        return max(a, b);
}
} // namespace value

using value::binary;
using value::unary;

/// Operator `op` of a and b: b is ignored by unary operators, exponent by all but Pow.
template <Op op, class T> inline T apply(const T& a, const T& b, unsigned exponent) {
    if constexpr (isUnary(op))
        return unary<op>(a, exponent);
    else
        return binary<op>(a, b);
}

/// apply() for an opcode known only at run time; a leaf throws (notAnOperator).
template <class T> inline T applyRuntime(Op op, const T& a, const T& b, unsigned exponent) {
    return visitOp(op, [&](auto tag) -> T {
        constexpr Op o = decltype(tag)::value;
        if constexpr (isLeaf(o))
            notAnOperator(o);
        else
            return apply<o>(a, b, exponent);
    });
}

} // namespace orienteer::kernel::detail
