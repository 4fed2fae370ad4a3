#include "orienteer/kernel/slice.hpp"

#include "rewrite.hpp"

#include <stdexcept>

namespace orienteer::kernel {

Set slice(const Set& set, const Point& fixedValues, std::span<const Dimension> dims) {
    detail::DimensionMap map;
    for (Dimension d : dims)
        map[d].constant = Set::constant(fixedValues[d]);
    return detail::substituteAffine(set, map);
}

Set slice(const Set& set, const Point& fixedValues) {
    const std::vector<Dimension> dims = fixedValues.dimensions();
    return slice(set, fixedValues, dims);
}

Set substitute(const Set& set, Dimension d, const Set& expression) {
    detail::DimensionMap map;
    map.emplace(d, detail::imageOf(expression));
    return detail::substituteAffine(set, map);
}

Set substitute(const Set& set, const std::vector<std::pair<Dimension, Set>>& substitutions) {
    detail::DimensionMap map;
    for (const auto& [d, expression] : substitutions) {
        if (!map.emplace(d, detail::imageOf(expression)).second)
            throw std::invalid_argument("substitute: dimension '" + d.name() +
                                        "' is listed more than once");
    }
    return detail::substituteAffine(set, map);
}

} // namespace orienteer::kernel
