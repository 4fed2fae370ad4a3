#include "orienteer/kernel/evaluate.hpp"

#include "dag.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace orienteer::kernel {
namespace {

// The operations on both value types, written so point and interval evaluation perform the same
// sequence of roundings (the interval bounds then contain the point values, see interval.cpp).
struct PointOps {
    using T = double;
    const Point& p;
    T var(Dimension d) const { return p[d]; }
    T flat(const Node& n) const {
        double acc = n.value();
        for (const FlatTerm& t : n.terms())
            acc += t.coefficient * p[t.dim];
        return acc;
    }
    static T neg(T a) { return -a; }
    static T abs(T a) { return std::abs(a); }
    static T sin(T a) { return std::sin(a); }
    static T cos(T a) { return std::cos(a); }
    static T sqrt(T a) { return std::sqrt(a); }
    static T ssqrt(T a) { return detail::ssqrtValue(a); }
    static T pow(T a, unsigned n) { return detail::powInt(a, n); }
    static T min(T a, T b) { return std::min(a, b); }
    static T max(T a, T b) { return std::max(a, b); }
};

struct BoxOps {
    using T = Interval;
    const Box& b;
    T var(Dimension d) const { return b[d]; }
    T flat(const Node& n) const {
        Interval acc(n.value());
        for (const FlatTerm& t : n.terms())
            acc = acc + Interval(t.coefficient) * b[t.dim];
        return acc;
    }
    static T neg(const T& a) { return -a; }
    static T abs(const T& a) { return kernel::abs(a); }
    static T sin(const T& a) { return kernel::sin(a); }
    static T cos(const T& a) { return kernel::cos(a); }
    static T sqrt(const T& a) { return kernel::sqrt(a); }
    static T ssqrt(const T& a) { return kernel::ssqrt(a); }
    static T pow(const T& a, unsigned n) { return kernel::pow(a, n); }
    static T min(const T& a, const T& b) { return kernel::min(a, b); }
    static T max(const T& a, const T& b) { return kernel::max(a, b); }
};

template <class Ops> typename Ops::T run(const Set& s, const Ops& ops) {
    using T = typename Ops::T;
    std::unordered_map<const Node*, T> values;
    T last{};
    for (const Node* n : detail::topologicalOrder(s.node().get())) {
        auto a = [&] { return values.at(n->a().get()); };
        auto b = [&] { return values.at(n->b().get()); };
        T v{};
        switch (n->op()) {
        case Op::Constant:
            v = T(n->value());
            break;
        case Op::Var:
            v = ops.var(n->var());
            break;
        case Op::Flat:
            v = ops.flat(*n);
            break;
        case Op::Neg:
            v = Ops::neg(a());
            break;
        case Op::Abs:
            v = Ops::abs(a());
            break;
        case Op::Sin:
            v = Ops::sin(a());
            break;
        case Op::Cos:
            v = Ops::cos(a());
            break;
        case Op::Sqrt:
            v = Ops::sqrt(a());
            break;
        case Op::Ssqrt:
            v = Ops::ssqrt(a());
            break;
        case Op::Pow:
            v = Ops::pow(a(), n->exponent());
            break;
        case Op::Add:
            v = a() + b();
            break;
        case Op::Sub:
            v = a() - b();
            break;
        case Op::Mul:
            v = a() * b();
            break;
        case Op::Div:
            v = a() / b();
            break;
        case Op::Min:
            v = Ops::min(a(), b());
            break;
        case Op::Max:
            v = Ops::max(a(), b());
            break;
        }
        values[n] = v;
        last = v;
    }
    return last;
}

} // namespace

double evaluate(const Set& s, const Point& p) {
    return run(s, PointOps{p});
}

Interval evaluate(const Set& s, const Box& b) {
    return run(s, BoxOps{b});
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
        }
        memo.emplace(n, r);
        last = r;
    }
    return last;
}

} // namespace orienteer::kernel
