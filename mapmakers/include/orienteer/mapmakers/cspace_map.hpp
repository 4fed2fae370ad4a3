#pragma once
// The query interface every C-space map implements (precise maps of ch. 6–8, the omnimodel
// maps of ch. 5): classify, trace, batch, slice, 3-D field, saving. The UI and the CLI see only
// this; a map kind with a faster way to answer (interval pruning, thesis §3.2.10) overrides the
// generic defaults, which answer through classify.
//
// Configurations are flat arrays of DOF values in the scene's configuration order
// (docs/scene-format.md "Configuration names": nomads first, then manipulators, each in file
// order); their length is dofCount(). Thread-safety: every const member may be called concurrently
// from several threads (implementations keep per-thread caches themselves).
#include "orienteer/mapmakers/classification.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

struct Scene;

/// First non-safe point of a straight segment a + t (b − a), t ∈ [0, 1] (docs/cspace.md "cspace
/// trace").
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

/// A grid of n^3 points over three DOFs (for sampleField): along axis k, point a (0 ≤ a < n) is at
/// lo[k] + a (hi[k] − lo[k]) / (n − 1), the last exactly hi[k]; every other DOF keeps its value in
/// the base configuration.
struct FieldGrid {
    std::array<std::size_t, 3> dofs{};
    std::array<double, 3> lo{}, hi{};
    std::size_t n = 0;
    double coordinate(std::size_t k, std::size_t a) const {
        return a + 1 == n ? hi[k] : lo[k] + static_cast<double>(a) * (hi[k] - lo[k]) / (n - 1);
    }
};

/// Values at a FieldGrid's points, the first axis fastest: point (a, b, c) is
/// values[(c n + b) n + a]. Negative where the map is not safe: the zero level separates the safe
/// configurations from the others.
struct SampledField {
    std::array<std::size_t, 3> dofs{};
    std::size_t n = 0;
    std::vector<double> values;
    double at(std::size_t a, std::size_t b, std::size_t c) const {
        return values[(c * n + b) * n + a];
    }
};

/// Classifies configurations back to back (as CSpaceMap::classifyBatch).
using BatchClassifier = std::function<void(std::span<const double>, std::span<Classification>)>;

/// A classification as a field value: +1 safe, −1/3 contact, −1 prohibited.
double fieldCode(Classification c);

/// std::invalid_argument when base has not `dofCount` values, the grid's DOFs are not three
/// different ones below dofCount, an axis has lo > hi, or n < 2 (every sampleField checks this).
void checkFieldGrid(std::size_t dofCount, std::span<const double> base, const FieldGrid& grid);

/// The coded classification (fieldCode) at every point of `grid` through `classify`, one layer
/// of n^2 configurations at a time; checkFieldGrid first.
SampledField sampleClassificationField(const BatchClassifier& classify, std::size_t dofCount,
                                       std::span<const double> base, const FieldGrid& grid);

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

    /// Method name (docs/maps.md): "analytic", "collDetPoint", "collDetBox", ...
    virtual std::string method() const = 0;
    virtual std::size_t dofCount() const = 0;
    /// Whether safe/prohibited answers are promises (all but collDetPoint, docs/maps.md
    /// "Approximate maps").
    virtual bool conservative() const = 0;
    virtual ContactMeaning contactMeaning() const = 0;

    virtual Classification classify(std::span<const double> q) const = 0;
    /// The segment is traced exactly (to the map's tolerance), never by fixed-step sampling.
    virtual TraceResult trace(std::span<const double> from, std::span<const double> to) const = 0;
    /// The first point of the segment in the *prohibited* region, its boundary included (t = 1
    /// and Safe when there is none; otherwise Prohibited, or Contact on the region's boundary).
    /// Unlike trace, from a configuration in contact it follows a step that slides along the
    /// contact or leaves it. Exact like trace. Act solid uses it only for ContactMeaning::Surface
    /// maps: where contact means "undecided", a wall thinner than a cell is contact through and
    /// through, and a step sliding "until prohibited" would pass it.
    virtual TraceResult traceProhibited(std::span<const double> from,
                                        std::span<const double> to) const = 0;

    /// `configs` holds out.size() configurations back to back. Default: classify in a loop.
    virtual void classifyBatch(std::span<const double> configs,
                               std::span<Classification> out) const;
    /// Samples the 2-D slice through `base` varying u and v; out is row-major (v rows of u),
    /// row 0 at v's lo end. Default: classifyBatch.
    virtual void sampleSlice(std::span<const double> base, const SliceAxis& u, const SliceAxis& v,
                             std::span<Classification> out) const;
    /// A field over a 3-D grid through `base` (see SampledField): a map with a potential gives
    /// it (exact at least where the contour between grid points is read); the default is the
    /// coded classification (sampleClassificationField over classifyBatch).
    virtual SampledField sampleField(std::span<const double> base, const FieldGrid& grid) const;

    virtual MapStats stats() const = 0;

    /// Writes the map file of this map of `scene` (docs/maps.md; the scene gives the hash and
    /// the DOFs). Throws MapFileError (io/map_file.hpp) on I/O failure, std::invalid_argument
    /// when the map's DOFs are not the scene's; the default throws std::logic_error (a kind of
    /// map that has no file format).
    virtual void save(const std::string& path, const Scene& scene) const;
};

} // namespace orienteer::mapmakers
