#include "precise_tracer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orienteer::mapmakers::detail {

namespace {
std::vector<kernel::Dimension> dimsOf(const PreciseMap& map) {
    std::vector<kernel::Dimension> dims;
    for (const Dof& d : map.dofs())
        dims.push_back(kernel::Dimension::named(d.fullName));
    return dims;
}
} // namespace

PreciseTracer::PreciseTracer(const PreciseMap& map)
    : map_(map), dims_(dimsOf(map)), tracer_(map.tape()) {}

TraceResult PreciseTracer::trace(std::span<const double> from, std::span<const double> to) const {
    // PreciseMap::trace, step for step: the first hit at the map's tolerance as surface
    // tolerance, exact to that tolerance in C-space distance along the segment.
    const std::vector<Dof>& dofs = map_.dofs();
    if (from.size() != dofs.size() || to.size() != dofs.size())
        throw std::out_of_range("trace: expected " + std::to_string(dofs.size()) + " DOF values");
    kernel::Point a, b;
    double length2 = 0;
    for (std::size_t i = 0; i < from.size(); ++i) {
        for (const double v : {from[i], to[i]})
            if (!(v >= dofs[i].lo && v <= dofs[i].hi))
                throw std::out_of_range("trace: " + dofs[i].fullName + " outside its range");
        a.set(dims_[i], from[i]);
        b.set(dims_[i], to[i]);
        length2 += (to[i] - from[i]) * (to[i] - from[i]);
    }
    const double tolerance = map_.tolerance();
    kernel::FirstHitOptions o;
    o.tolerance = length2 > 0 ? std::max(tolerance / std::sqrt(length2), 1e-15) : 1.0;
    o.surfaceTolerance = tolerance;
    const auto hit = tracer_.firstHit(a, b, o);
    if (!hit) return {1.0, Classification::Safe};
    TraceResult r;
    r.t = std::min(1.0, hit->t);
    r.classification = hit->membership == kernel::Membership::Solid ? Classification::Prohibited
                                                                    : Classification::Contact;
    return r;
}

} // namespace orienteer::mapmakers::detail
