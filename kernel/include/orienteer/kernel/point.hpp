#pragma once
// Points and boxes hold values / intervals only in the dimensions they name; every other
// dimension reads as 0 / [0,0] (thesis §3.4.3). Stored densely by Dimension::index().
#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/interval.hpp"

#include <initializer_list>
#include <utility>
#include <vector>

namespace orienteer::kernel {

class Point {
public:
    Point() = default;
    Point(std::initializer_list<std::pair<Dimension, double>> values);

    double operator[](Dimension d) const {
        return d.index() < values_.size() ? values_[d.index()] : 0.0;
    }
    void set(Dimension d, double v);
    /// Dimensions this point names explicitly (set() was called), in index order.
    std::vector<Dimension> dimensions() const;

    /// Dense view, indexed by Dimension::index(); may be shorter than Dimension::count().
    const std::vector<double>& dense() const { return values_; }

private:
    std::vector<double> values_;
    std::vector<bool> named_;
};

class Box {
public:
    Box() = default;
    Box(std::initializer_list<std::pair<Dimension, Interval>> values);

    Interval operator[](Dimension d) const {
        return d.index() < values_.size() ? values_[d.index()] : Interval(0.0);
    }
    void set(Dimension d, Interval v);
    std::vector<Dimension> dimensions() const;
    bool contains(const Point& p) const; ///< over the named dimensions
    Point centre() const;

    /// The named dimension of greatest width (ties → lowest index); the default split policy.
    Dimension longestDimension() const;
    /// Splits at `at` in dimension d: {lower half, upper half}.
    std::pair<Box, Box> split(Dimension d, double at) const;

    const std::vector<Interval>& dense() const { return values_; }

private:
    std::vector<Interval> values_;
    std::vector<bool> named_;
};

} // namespace orienteer::kernel
