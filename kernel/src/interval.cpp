#include "orienteer/kernel/interval.hpp"
#include "orienteer/kernel/set.hpp" // ssqrtValue

#include "rounding.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <ostream>
#include <stdexcept>

// Outward rounding is done by computing each bound in round-to-nearest and then stepping one ulp
// outward (nextafter). For +, -, *, /, sqrt the round-to-nearest result is within half an ulp of
// the exact value, so one step outward contains it. This avoids switching the FPU rounding mode
// (Boost.Interval's rounded_arith_std), which optimising compilers do not respect without
// -frounding-math. Libm's sin/cos are within 1 ulp; they are widened by 2 ulps to be safe.

namespace orienteer::kernel {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double down(double x) {
    return detail::roundDown(x);
}
double up(double x) {
    return detail::roundUp(x);
}
double down(double x, int ulps) {
    for (int i = 0; i < ulps; ++i)
        x = down(x);
    return x;
}
double up(double x, int ulps) {
    for (int i = 0; i < ulps; ++i)
        x = up(x);
    return x;
}

// Product with 0 * inf = 0: in interval multiplication an infinite bound is never attained,
// so a zero factor contributes exactly zero.
double mulOr0(double a, double b) {
    if (a == 0 || b == 0) return 0;
    return a * b;
}

Interval make(double lo, double hi) {
    return Interval(lo, hi);
}

// Range of a 2π-periodic function over [lo, hi] whose maxima sit at maxPhase + 2kπ and minima at
// maxPhase + π + 2kπ; f evaluates it at a point.
template <class F> Interval periodicRange(const Interval& a, double maxPhase, F f) {
    if (a.isEmpty()) return Interval::empty();
    constexpr double twoPi = 2 * std::numbers::pi;
    // Beyond this magnitude argument reduction in double is meaningless: use the whole range.
    if (!(a.width() < twoPi) || std::abs(a.lo()) > 1e9 || std::abs(a.hi()) > 1e9)
        return make(-1, 1);
    double fl = f(a.lo()), fh = f(a.hi());
    double lo = std::max(-1.0, down(std::min(fl, fh), 2));
    double hi = std::min(1.0, up(std::max(fl, fh), 2));
    // Does [a.lo, a.hi] contain phase + 2kπ for some integer k? Decided with a small slack so
    // rounding in the division can only add an extremum, never miss one.
    auto containsPhase = [&](double phase) {
        double tl = (a.lo() - phase) / twoPi, th = (a.hi() - phase) / twoPi;
        constexpr double slack = 1e-9;
        return std::ceil(tl - slack) <= std::floor(th + slack);
    };
    if (containsPhase(maxPhase)) hi = 1;
    if (containsPhase(maxPhase + std::numbers::pi)) lo = -1;
    return make(lo, hi);
}

} // namespace

void Interval::throwInverted() {
    throw std::invalid_argument("Interval: lower bound above upper bound");
}

double Interval::mid() const {
    if (isEmpty()) return kNaN;
    if (lo_ == -kInf && hi_ == kInf) return 0;
    if (lo_ == -kInf) return hi_ <= 0 ? hi_ * 2 - 1 : -hi_;
    if (hi_ == kInf) return lo_ >= 0 ? lo_ * 2 + 1 : -lo_;
    double m = lo_ + (hi_ - lo_) / 2;
    if (!std::isfinite(m)) m = lo_ / 2 + hi_ / 2;
    return std::clamp(m, lo_, hi_);
}

Interval operator*(const Interval& a, const Interval& b) {
    if (a.isEmpty() || b.isEmpty()) return Interval::empty();
    double p[4] = {mulOr0(a.lo(), b.lo()), mulOr0(a.lo(), b.hi()), mulOr0(a.hi(), b.lo()),
                   mulOr0(a.hi(), b.hi())};
    double lo = *std::min_element(p, p + 4), hi = *std::max_element(p, p + 4);
    return make(down(lo), up(hi));
}

Interval operator/(const Interval& a, const Interval& b) {
    if (a.isEmpty() || b.isEmpty()) return Interval::empty();
    if (b.containsZero()) return Interval::entire();
    double q[4] = {a.lo() / b.lo(), a.lo() / b.hi(), a.hi() / b.lo(), a.hi() / b.hi()};
    for (double v : q)
        if (std::isnan(v)) return Interval::entire(); // inf / inf
    double lo = *std::min_element(q, q + 4), hi = *std::max_element(q, q + 4);
    return make(lo == 0 && a.lo() >= 0 && b.lo() > 0 ? 0 : down(lo), up(hi));
}

Interval sin(const Interval& a) {
    return periodicRange(a, std::numbers::pi / 2, [](double x) { return std::sin(x); });
}

Interval cos(const Interval& a) {
    return periodicRange(a, 0.0, [](double x) { return std::cos(x); });
}

Interval ssqrt(const Interval& a) {
    if (a.isEmpty()) return a;
    double l = ssqrtValue(a.lo()), h = ssqrtValue(a.hi());
    return make(l == 0 ? 0 : down(l), h == 0 ? 0 : up(h));
}

Interval abs(const Interval& a) {
    if (a.isEmpty()) return a;
    if (a.lo() >= 0) return a;
    if (a.hi() <= 0) return -a;
    return make(0, std::max(-a.lo(), a.hi()));
}

Interval hull(const Interval& a, const Interval& b) {
    if (a.isEmpty()) return b;
    if (b.isEmpty()) return a;
    return make(std::min(a.lo(), b.lo()), std::max(a.hi(), b.hi()));
}

std::ostream& operator<<(std::ostream& os, const Interval& a) {
    if (a.isEmpty()) return os << "[empty]";
    return os << '[' << a.lo() << ", " << a.hi() << ']';
}

} // namespace orienteer::kernel
