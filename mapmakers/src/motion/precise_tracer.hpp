#pragma once
// A precise map seen by the planner: every query is the map's own, except that its exact trace
// (thesis §9.6.1: the kernel first hit of the obstacle on the segment) runs on one tracer over
// the map's compiled tape, built once for the whole plan, where PreciseMap::trace compiles the
// obstacle afresh for each segment. Same set, same tolerances, so the same answers. Not
// thread-safe (the tracer's scratch memory). Private to motion/.
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/kernel/first_hit.hpp"

#include <vector>

namespace orienteer::mapmakers::detail {

class PreciseTracer : public CSpaceMap {
  public:
    explicit PreciseTracer(const PreciseMap& map);
    std::string method() const override { return map_.method(); }
    std::size_t dofCount() const override { return map_.dofCount(); }
    bool conservative() const override { return map_.conservative(); }
    ContactMeaning contactMeaning() const override { return map_.contactMeaning(); }
    Classification classify(std::span<const double> q) const override { return map_.classify(q); }
    TraceResult trace(std::span<const double> from, std::span<const double> to) const override;
    TraceResult traceProhibited(std::span<const double> from,
                                std::span<const double> to) const override {
        return map_.traceProhibited(from, to);
    }
    MapStats stats() const override { return map_.stats(); }

  private:
    const PreciseMap& map_;
    std::vector<kernel::Dimension> dims_;
    mutable kernel::SegmentTracer tracer_;
};

} // namespace orienteer::mapmakers::detail
