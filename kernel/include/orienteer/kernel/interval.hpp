#pragma once
// Conservative interval arithmetic (thesis §3.2.9). Every operation rounds outward, so the
// result contains every value the operation can take for arguments in the operand intervals:
// a "safe" cell of a map is a promise, so this containment is the kernel's first invariant.
// Boost.Interval underneath (as libfive), with transcendental functions handled by quadrant and
// widened outward by one ulp on each side.
#include <boost/numeric/interval.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <limits>

namespace orienteer::kernel {

namespace detail {
// One-ulp outward steps for interval bounds. For +, -, *, /, sqrt the round-to-nearest result
// is within half an ulp of the exact value, so one step outward contains it (interval.cpp).
// NaN widens to the whole line.
inline double roundDown(double x) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (x != x) return -inf;
    if (x == -inf) return x;
    if (x == 0) return -std::numeric_limits<double>::denorm_min();
    auto u = std::bit_cast<std::uint64_t>(x);
    return std::bit_cast<double>(x > 0 ? u - 1 : u + 1);
}

inline double roundUp(double x) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (x != x) return inf;
    if (x == inf) return x;
    if (x == 0) return std::numeric_limits<double>::denorm_min();
    auto u = std::bit_cast<std::uint64_t>(x);
    return std::bit_cast<double>(x > 0 ? u + 1 : u - 1);
}

/// Integer power of a non-negative value, rounded down (dir < 0) or up (dir > 0) at every step.
inline double powRounded(double x, unsigned n, int dir) {
    double result = 1;
    double base = x;
    while (n) {
        if (n & 1u) result = dir < 0 ? roundDown(result * base) : roundUp(result * base);
        n >>= 1u;
        if (n) base = dir < 0 ? roundDown(base * base) : roundUp(base * base);
    }
    if (dir < 0) return std::max(result, 0.0);
    return result;
}
} // namespace detail

class Interval {
  public:
    Interval() : lo_(0), hi_(0) {}
    Interval(double v) : lo_(v), hi_(v) {} // NOLINT: a point is a degenerate interval
    /// Requires lo <= hi (or either NaN → empty). Inline, as isEmpty: the interval evaluator
    /// makes and tests one per clause, and as out-of-line calls they were a fifth of an
    /// omnimodel projection's time.
    Interval(double lo, double hi) : lo_(lo), hi_(hi) {
        if (lo != lo || hi != hi) {
            lo_ = hi_ = std::numeric_limits<double>::quiet_NaN();
            return;
        }
        if (lo > hi) throwInverted();
    }

    static Interval entire() { ///< (-inf, +inf)
        return Interval(-std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::infinity());
    }
    static Interval empty() {
        constexpr double nan = std::numeric_limits<double>::quiet_NaN();
        return Interval(nan, nan);
    }

    double lo() const { return lo_; }
    double hi() const { return hi_; }
    double mid() const;
    double width() const { return hi_ - lo_; }
    bool isEmpty() const { return lo_ != lo_; }
    bool contains(double v) const { return lo_ <= v && v <= hi_; }
    bool containsZero() const { return lo_ <= 0 && 0 <= hi_; }
    bool operator==(const Interval&) const = default;

    friend inline Interval operator+(const Interval& a, const Interval& b);
    friend inline Interval operator-(const Interval& a, const Interval& b);
    friend Interval operator*(const Interval& a, const Interval& b);
    /// Division by an interval containing 0 gives the entire line (conservative, never NaN).
    friend Interval operator/(const Interval& a, const Interval& b);
    friend inline Interval operator-(const Interval& a);

  private:
    [[noreturn]] static void throwInverted();
    double lo_, hi_;
};

Interval sin(const Interval& a);
Interval cos(const Interval& a);
inline Interval sqrt(const Interval& a); ///< of the non-negative part; empty if a < 0 everywhere
Interval ssqrt(const Interval& a);       ///< signed square root: sign(x) * sqrt(|x|)
inline Interval pow(const Interval& a, unsigned n);
Interval abs(const Interval& a);
inline Interval min(const Interval& a, const Interval& b);
inline Interval max(const Interval& a, const Interval& b);
Interval hull(const Interval& a, const Interval& b);

// The operations the interval evaluator meets most (an omnimodel projection of spheres spends
// four fifths of its time in +, -, max, sqrt and pow), inline: as out-of-line calls they cost
// a third of an evaluation. Each gives exactly what it gave out of line.

inline Interval operator+(const Interval& a, const Interval& b) {
    if (a.isEmpty() || b.isEmpty()) return Interval::empty();
    return Interval(detail::roundDown(a.lo() + b.lo()), detail::roundUp(a.hi() + b.hi()));
}

inline Interval operator-(const Interval& a, const Interval& b) {
    if (a.isEmpty() || b.isEmpty()) return Interval::empty();
    return Interval(detail::roundDown(a.lo() - b.hi()), detail::roundUp(a.hi() - b.lo()));
}

inline Interval operator-(const Interval& a) {
    if (a.isEmpty()) return a;
    return Interval(-a.hi(), -a.lo());
}

inline Interval sqrt(const Interval& a) {
    if (a.isEmpty() || a.hi() < 0) return Interval::empty();
    const double l = std::sqrt(std::max(a.lo(), 0.0));
    return Interval(l == 0 ? 0 : std::max(0.0, detail::roundDown(l)),
                    detail::roundUp(std::sqrt(a.hi())));
}

inline Interval pow(const Interval& a, unsigned n) {
    if (a.isEmpty()) return a;
    if (n == 0) return Interval(1.0);
    if (n == 1) return a;
    if (n % 2 == 0) {
        const double mn = a.containsZero() ? 0 : std::min(std::abs(a.lo()), std::abs(a.hi()));
        const double mx = std::max(std::abs(a.lo()), std::abs(a.hi()));
        if (n == 2) // powRounded's steps for n = 2: x·x, then 1·(x·x), each rounded outward
            return Interval(std::max(detail::roundDown(detail::roundDown(mn * mn)), 0.0),
                            detail::roundUp(detail::roundUp(mx * mx)));
        return Interval(detail::powRounded(mn, n, -1), detail::powRounded(mx, n, +1));
    }
    // Odd: monotone increasing; x^n = -(|x|^n) for negative x.
    const auto lower = [&](double x) {
        return x < 0 ? -detail::powRounded(-x, n, +1) : detail::powRounded(x, n, -1);
    };
    const auto upper = [&](double x) {
        return x < 0 ? -detail::powRounded(-x, n, -1) : detail::powRounded(x, n, +1);
    };
    return Interval(lower(a.lo()), upper(a.hi()));
}

inline Interval min(const Interval& a, const Interval& b) {
    if (a.isEmpty() || b.isEmpty()) return Interval::empty();
    return Interval(std::min(a.lo(), b.lo()), std::min(a.hi(), b.hi()));
}

inline Interval max(const Interval& a, const Interval& b) {
    if (a.isEmpty() || b.isEmpty()) return Interval::empty();
    return Interval(std::max(a.lo(), b.lo()), std::max(a.hi(), b.hi()));
}

std::ostream& operator<<(std::ostream& os, const Interval& a);

} // namespace orienteer::kernel
