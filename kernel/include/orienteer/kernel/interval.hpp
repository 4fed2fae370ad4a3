#pragma once
// Conservative interval arithmetic (thesis §3.2.9). Every operation rounds outward, so the
// result contains every value the operation can take for arguments in the operand intervals:
// a "safe" cell of a map is a promise, so this containment is the kernel's first invariant.
// Boost.Interval underneath (as libfive), with transcendental functions handled by quadrant and
// widened outward by one ulp on each side.
#include <boost/numeric/interval.hpp>

#include <iosfwd>
#include <limits>

namespace orienteer::kernel {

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

    friend Interval operator+(const Interval& a, const Interval& b);
    friend Interval operator-(const Interval& a, const Interval& b);
    friend Interval operator*(const Interval& a, const Interval& b);
    /// Division by an interval containing 0 gives the entire line (conservative, never NaN).
    friend Interval operator/(const Interval& a, const Interval& b);
    friend Interval operator-(const Interval& a);

private:
    [[noreturn]] static void throwInverted();
    double lo_, hi_;
};

Interval sin(const Interval& a);
Interval cos(const Interval& a);
Interval sqrt(const Interval& a);  ///< of the non-negative part; empty if a < 0 everywhere
Interval ssqrt(const Interval& a); ///< signed square root: sign(x) * sqrt(|x|)
Interval pow(const Interval& a, unsigned n);
Interval abs(const Interval& a);
Interval min(const Interval& a, const Interval& b);
Interval max(const Interval& a, const Interval& b);
Interval hull(const Interval& a, const Interval& b);

std::ostream& operator<<(std::ostream& os, const Interval& a);

} // namespace orienteer::kernel
