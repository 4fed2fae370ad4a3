#include "orienteer/kernel/point.hpp"

#include <stdexcept>

namespace orienteer::kernel {

Point::Point(std::initializer_list<std::pair<Dimension, double>> values) {
    for (const auto& [d, v] : values)
        set(d, v);
}

void Point::set(Dimension d, double v) {
    if (d.index() >= values_.size()) {
        values_.resize(d.index() + 1, 0.0);
        named_.resize(d.index() + 1, false);
    }
    values_[d.index()] = v;
    named_[d.index()] = true;
}

std::vector<Dimension> Point::dimensions() const {
    std::vector<Dimension> out;
    for (std::uint32_t i = 0; i < named_.size(); ++i)
        if (named_[i]) out.push_back(Dimension::fromIndex(i));
    return out;
}

Box::Box(std::initializer_list<std::pair<Dimension, Interval>> values) {
    for (const auto& [d, v] : values)
        set(d, v);
}

void Box::set(Dimension d, Interval v) {
    if (d.index() >= values_.size()) {
        values_.resize(d.index() + 1, Interval(0.0));
        named_.resize(d.index() + 1, false);
    }
    values_[d.index()] = v;
    named_[d.index()] = true;
}

std::vector<Dimension> Box::dimensions() const {
    std::vector<Dimension> out;
    for (std::uint32_t i = 0; i < named_.size(); ++i)
        if (named_[i]) out.push_back(Dimension::fromIndex(i));
    return out;
}

bool Box::contains(const Point& p) const {
    for (std::uint32_t i = 0; i < named_.size(); ++i)
        if (named_[i] && !values_[i].contains(p[Dimension::fromIndex(i)])) return false;
    return true;
}

Point Box::centre() const {
    Point p;
    for (std::uint32_t i = 0; i < named_.size(); ++i)
        if (named_[i]) p.set(Dimension::fromIndex(i), values_[i].mid());
    return p;
}

Dimension Box::longestDimension() const {
    bool found = false;
    std::uint32_t best = 0;
    double bestWidth = -1;
    for (std::uint32_t i = 0; i < named_.size(); ++i) {
        if (!named_[i]) continue;
        double w = values_[i].isEmpty() ? -1 : values_[i].width();
        if (!found || w > bestWidth) {
            found = true;
            best = i;
            bestWidth = w;
        }
    }
    if (!found) throw std::logic_error("Box::longestDimension: the box names no dimension");
    return Dimension::fromIndex(best);
}

std::pair<Box, Box> Box::split(Dimension d, double at) const {
    Interval v = (*this)[d];
    if (v.isEmpty() || !v.contains(at))
        throw std::invalid_argument("Box::split: split value outside the box's interval in " +
                                    d.name());
    Box lower = *this, upper = *this;
    lower.set(d, Interval(v.lo(), at));
    upper.set(d, Interval(at, v.hi()));
    return {lower, upper};
}

} // namespace orienteer::kernel
