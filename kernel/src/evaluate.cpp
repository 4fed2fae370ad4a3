#include "orienteer/kernel/evaluate.hpp"

#include "dag.hpp"
#include "ops.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace orienteer::kernel {
namespace {

// The leaves on both value types; the operators are the kernel's one dispatch (ops.hpp), so the
// tree walk performs the roundings the tape evaluators perform (the interval bounds then contain
// the point values, see interval.cpp).
struct PointLeaves {
    using T = double;
    const Point& p;
    T var(Dimension d) const { return p[d]; }
    T flat(const Node& n) const {
        double acc = n.value();
        for (const FlatTerm& t : n.terms())
            acc += t.coefficient * p[t.dim];
        return acc;
    }
};

struct BoxLeaves {
    using T = Interval;
    const Box& b;
    T var(Dimension d) const { return b[d]; }
    T flat(const Node& n) const {
        Interval acc(n.value());
        for (const FlatTerm& t : n.terms())
            acc = acc + Interval(t.coefficient) * b[t.dim];
        return acc;
    }
};

template <class Leaves> typename Leaves::T run(const Set& s, const Leaves& leaves) {
    using T = typename Leaves::T;
    std::unordered_map<const Node*, T> values;
    T last{};
    for (const Node* n : detail::topologicalOrder(s.node().get())) {
        const T v = detail::visitOp(n->op(), [&](auto tag) -> T {
            constexpr Op op = decltype(tag)::value;
            if constexpr (op == Op::Constant)
                return T(n->value());
            else if constexpr (op == Op::Var)
                return leaves.var(n->var());
            else if constexpr (op == Op::Flat)
                return leaves.flat(*n);
            else if constexpr (detail::isUnary(op))
                return detail::unary<op>(values.at(n->a().get()), n->exponent());
            else
                return detail::binary<op>(values.at(n->a().get()), values.at(n->b().get()));
        });
        values[n] = v;
        last = v;
    }
    return last;
}

} // namespace

double evaluate(const Set& s, const Point& p) {
    return run(s, PointLeaves{p});
}

Interval evaluate(const Set& s, const Box& b) {
    return run(s, BoxLeaves{b});
}

Membership classify(const Set& s, const Point& p, double tolerance) {
    double v = evaluate(s, p);
    if (std::abs(v) <= tolerance) return Membership::Surface;
    return v < 0 ? Membership::Solid : Membership::Air;
}

Membership classify(const Set& s, const Box& b) {
    Interval r = evaluate(s, b);
    if (!r.isEmpty() && r.hi() < 0) return Membership::Solid;
    if (!r.isEmpty() && r.lo() > 0) return Membership::Air;
    return Membership::Surface;
}

Set derivative(const Set& s, Dimension d) {
    std::unordered_map<const Node*, Set> memo;
    Set last;
    for (const Node* n : detail::topologicalOrder(s.node().get())) {
        auto A = [&] { return Set(n->a()); };
        auto B = [&] { return Set(n->b()); };
        auto dA = [&] { return memo.at(n->a().get()); };
        auto dB = [&] { return memo.at(n->b().get()); };
        Set r;
        switch (n->op()) {
        case Op::Constant:
            r = Set::constant(0);
            break;
        case Op::Var:
            r = Set::constant(n->var() == d ? 1.0 : 0.0);
            break;
        case Op::Flat: {
            double c = 0;
            for (const FlatTerm& t : n->terms())
                if (t.dim == d) c = t.coefficient;
            r = Set::constant(c);
            break;
        }
        case Op::Neg:
            r = -dA();
            break;
        case Op::Sin:
            r = cos(A()) * dA();
            break;
        case Op::Cos:
            r = -(sin(A()) * dA());
            break;
        case Op::Sqrt:
            r = dA() / (Set::constant(2) * sqrt(A()));
            break;
        case Op::Ssqrt:
            r = dA() / (Set::constant(2) * sqrt(abs(A())));
            break;
        case Op::Pow:
            r = Set::constant(n->exponent()) * pow(A(), n->exponent() - 1) * dA();
            break;
        case Op::Add:
            r = dA() + dB();
            break;
        case Op::Sub:
            r = dA() - dB();
            break;
        case Op::Mul:
            r = dA() * B() + A() * dB();
            break;
        case Op::Div:
            r = (dA() * B() - A() * dB()) / pow(B(), 2);
            break;
        case Op::Min:
        case Op::Max:
        case Op::Abs:
            throw std::domain_error(std::string("derivative: the set contains '") +
                                    detail::opName(n->op()) +
                                    "', which has no symbolic derivative (thesis §3.4.6)");
        default:
            detail::notAnOperator(n->op()); // an opcode outside the enum
        }
        memo.emplace(n, r);
        last = r;
    }
    return last;
}

} // namespace orienteer::kernel
