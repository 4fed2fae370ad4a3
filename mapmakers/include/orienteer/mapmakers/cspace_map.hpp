#pragma once
// The query interface every C-space map implements (precise maps of ch. 6–8, the omnimodel
// maps of ch. 5): classify, trace, batch, slice. The UI and the CLI see only this.
//
// Configurations are flat arrays of DOF values in the scene's configuration order (SPEC §1
// "Configuration names": nomads first, then manipulators, each in file order); their length is
// dofCount(). Thread-safety: every const member may be called concurrently from several threads
// (implementations keep per-thread caches themselves).
#include "orienteer/mapmakers/classification.hpp"

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

/// First non-safe point of a straight segment a + t (b − a), t ∈ [0, 1] (SPEC §3 `trace`).
struct TraceResult {
    double t = 1.0; ///< 1 and Safe when the whole segment is safe
    Classification classification = Classification::Safe;
};

/// One axis of a slice: which DOF varies, over what range, in how many samples.
struct SliceAxis {
    std::size_t dof = 0;
    double lo = 0, hi = 0;
    std::size_t samples = 0; ///< sample i is at lo + (i + 0.5) (hi − lo) / samples
};

/// Sizes and statistics a map reports (`cspace info MAP`).
struct MapStats {
    std::map<std::string, std::string> entries; ///< ordered name → printable value
};

/// What a map means by `contact` (docs/maps.md): precise maps answer contact on the C-space
/// obstacle's surface (within their tolerance); approximate maps answer it for an undecided cell,
/// which may hold safe and prohibited configurations alike.
enum class ContactMeaning { Surface, Undecided };

class CSpaceMap {
  public:
    virtual ~CSpaceMap() = default;

    /// SPEC §2 method name: "analytic", "collDetPoint", "collDetBox", ...
    virtual std::string method() const = 0;
    virtual std::size_t dofCount() const = 0;
    /// Whether safe/prohibited answers are promises (all but collDetPoint, SPEC §2).
    virtual bool conservative() const = 0;
    virtual ContactMeaning contactMeaning() const = 0;

    virtual Classification classify(std::span<const double> q) const = 0;
    /// The segment is traced exactly (to the map's tolerance), never by fixed-step sampling.
    virtual TraceResult trace(std::span<const double> from, std::span<const double> to) const = 0;

    /// `configs` holds out.size() configurations back to back. Default: classify in a loop.
    virtual void classifyBatch(std::span<const double> configs,
                               std::span<Classification> out) const;
    /// Samples the 2-D slice through `base` varying u and v; out is row-major (v rows of u),
    /// row 0 at v's lo end. Default: classifyBatch.
    virtual void sampleSlice(std::span<const double> base, const SliceAxis& u, const SliceAxis& v,
                             std::span<Classification> out) const;

    virtual MapStats stats() const = 0;
};

} // namespace orienteer::mapmakers
