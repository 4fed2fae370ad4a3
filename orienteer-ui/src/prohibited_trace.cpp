#include "orienteer/ui/prohibited_trace.hpp"

#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/kernel/first_hit.hpp"
#include "orienteer/kernel/point.hpp"

#include <algorithm>
#include <cmath>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;
namespace kn = orienteer::kernel;

namespace {

ProhibitedTrace preciseTrace(std::shared_ptr<const mm::PreciseMap> map) {
    // Potential v: contact |v| ≤ tol, prohibited v < −tol. (v + 2 tol) ≤ tol ⇔ v ≤ −tol.
    const double tol = map->tolerance();
    kn::Set raised = map->obstacle() + kn::Set::constant(2 * tol);
    std::vector<kn::Dimension> dims;
    for (const mm::Dof& d : map->dofs())
        dims.push_back(kn::Dimension::named(d.fullName));
    return [map, raised, dims, tol](std::span<const double> from, std::span<const double> to) {
        // The same range checks and options as PreciseMap::trace.
        map->classify(from);
        map->classify(to);
        kn::Point a, b;
        double length2 = 0;
        for (std::size_t i = 0; i < dims.size(); ++i) {
            a.set(dims[i], from[i]);
            b.set(dims[i], to[i]);
            length2 += (to[i] - from[i]) * (to[i] - from[i]);
        }
        kn::FirstHitOptions o;
        o.tolerance = length2 > 0 ? std::max(tol / std::sqrt(length2), 1e-15) : 1.0;
        o.surfaceTolerance = tol;
        const auto hit = kn::firstHit(raised, a, b, o);
        if (!hit) return mm::TraceResult{};
        return mm::TraceResult{std::min(1.0, hit->t), hit->membership == kn::Membership::Solid
                                                          ? mm::Classification::Prohibited
                                                          : mm::Classification::Contact};
    };
}

} // namespace

ProhibitedTrace prohibitedTrace(std::shared_ptr<const mm::CSpaceMap> map) {
    if (!map) return {};
    if (auto precise = std::dynamic_pointer_cast<const mm::PreciseMap>(map))
        return preciseTrace(std::move(precise));
    return {};
}

} // namespace orienteer::ui
