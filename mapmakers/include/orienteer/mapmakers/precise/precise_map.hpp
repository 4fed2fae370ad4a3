#pragma once
// The precise (analytic) C-space map of thesis ch. 6–8: the C-space obstacle of a scene's moving
// bodies (nomads, manipulator links) as a kernel set over all the scene's DOF dimensions.
// classify is point membership, trace the kernel's exact segment first hit.
//
// Construction (§6.7, §7.3, §8.3): every obstacle is split into convex pieces clipped to the
// workspace box, every moving body into convex pieces; for each of the collision pairs of
// docs/scene-format.md "Collisions" the obstacle is the union over piece pairs of the convex-pair
// obstacles of contact_constraint.hpp, with one body fixed and the other posed relative to it
// (pose_chain.hpp), and the map is the union over the pairs — the product-space embedding of ch. 7.
// Pairs that cannot meet for any configuration in the DOF ranges (reach boxes apart) are left out.
//
// Thread safety: const members may be called concurrently; each thread keeps its own cache of
// an interval-pruned tape for the C-space box around its last query.
//
// Slices and 3-D fields (precise_map_sampling.cpp) are sampled by interval pruning (thesis
// §3.2.10, as in libfive's renderer): a quadtree (octree) of sample blocks, each block one C-space
// box whose interval either decides all its samples or splits, its tape pruned to the box
// (PruneMode::Exact, so every value inside is the per-point one) for its children.
#include "orienteer/mapmakers/cspace_map.hpp"
#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/precise/contact_constraint.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/kernel/set.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace orienteer::kernel {
class Tape;
}

namespace orienteer::kernel {
class SegmentTracer;
}

namespace orienteer::mapmakers {

/// What one interval-pruned slice did (PreciseMap::sampleSlice; for the benchmark and tests).
struct SliceRasterStats {
    std::size_t filledPixels = 0;    ///< decided by a block's interval
    std::size_t evaluatedPixels = 0; ///< evaluated one by one (in batches)
    std::size_t intervalBoxes = 0;   ///< interval evaluations (with pruning)
    std::size_t leafTapeClauses = 0; ///< sum over batched leaves of their tape's length
    std::size_t leaves = 0;          ///< batched leaves
};

/// The scene cannot be mapped analytically (curved body, nothing moving). The
/// message names the body and, for curved shapes, the methods that can map it.
class PreciseMapError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct PreciseBuildOptions {
    /// |potential| ≤ tolerance is contact; ≤ 0 selects 1e-9 × Scene::size().
    double tolerance = 0;
    ContactOptions contact;
    /// Called after each collision pair of bodies (docs/scene-format.md) with (pairs done, pairs
    /// total). Throwing kernel::Cancelled from it stops the build (the exception propagates).
    std::function<void(std::size_t, std::size_t)> progress;
};

/// What the construction produced, for `cspace info` and the Table 6.1–6.4 checks.
struct PreciseBuildInfo {
    ContactCounts counts;
    std::size_t obstaclePieces = 0;
    std::size_t nomadPieces = 0; ///< pieces of every moving body (nomads and links)
    std::size_t bodyPairs = 0;  ///< pairs of moving bodies (ch. 7 nomad–nomad, ch. 8 link–link)
    std::size_t piecePairs = 0; ///< pairs in the union
    std::size_t piecePairsCulled = 0; ///< pairs that cannot meet in the DOF ranges
    double buildSeconds = 0;
    /// The build's own peak heap use (kernel/memory_meter.hpp); nullopt when not measured.
    std::optional<std::size_t> peakBytes;
};

class PreciseMap final : public CSpaceMap {
  public:
    /// `obstacle` is over Dimension::named(dof.fullName) of `dofs`.
    PreciseMap(std::vector<Dof> dofs, kernel::Set obstacle, double tolerance,
               PreciseBuildInfo info = {});
    /// The same from the obstacle's tape alone (what build() makes): obstacle() is then built
    /// from it at its first call (kernel::Tape::toSet).
    PreciseMap(std::vector<Dof> dofs, kernel::Tape obstacle, double tolerance,
               PreciseBuildInfo info = {});
    ~PreciseMap() override;
    PreciseMap(PreciseMap&&) noexcept;
    PreciseMap& operator=(PreciseMap&&) noexcept;

    /// Thesis ch. 6 for one nomad, ch. 7 for several, ch. 8 for manipulators: the union over
    /// the collision pairs of docs/scene-format.md "Collisions". Throws PreciseMapError (curved
    /// body, nothing moving).
    static PreciseMap build(const Scene& scene, const PreciseBuildOptions& options = {});

    /// Writes the map file (map_file.hpp; payload = kernel::writeSet of the obstacle).
    void save(const std::string& path, const std::string& sceneHash) const;
    /// save(path, scene.contentHash); std::invalid_argument when the DOFs are not the scene's.
    void save(const std::string& path, const Scene& scene) const override;
    /// Reads a map file written by save(); MapFileError naming the file when it is not one.
    static PreciseMap load(const std::string& path,
                           const std::optional<std::string>& expectedSceneHash = std::nullopt);
    static PreciseMap fromContents(const MapFileContents& contents, const std::string& path);

    std::string method() const override { return "analytic"; }
    std::size_t dofCount() const override { return dofs_.size(); }
    bool conservative() const override { return true; }
    ContactMeaning contactMeaning() const override { return ContactMeaning::Surface; }

    /// A periodic DOF's value outside its range is taken modulo 2π (periodic.hpp). Throws
    /// std::out_of_range for any other value outside the DOF ranges (or a wrong size).
    Classification classify(std::span<const double> q) const override;
    /// The straight segment, both ends inside the DOF ranges (std::out_of_range otherwise, a
    /// periodic DOF included): traceShortWay (periodic.hpp) cuts a short-way segment into such.
    TraceResult trace(std::span<const double> from, std::span<const double> to) const override;
    /// The kernel first hit of the obstacle raised by twice the tolerance, whose non-AIR points
    /// are those of potential ≤ −tolerance: the prohibited ones, boundary included.
    TraceResult traceProhibited(std::span<const double> from,
                                std::span<const double> to) const override;
    void classifyBatch(std::span<const double> configs,
                       std::span<Classification> out) const override;
    /// Interval-pruned (see above): exactly classify's answer at every sample point, most of
    /// the image decided by whole blocks. Throws as classify for a slice leaving the ranges.
    void sampleSlice(std::span<const double> base, const SliceAxis& u, const SliceAxis& v,
                     std::span<Classification> out) const override;
    void sampleSlice(std::span<const double> base, const SliceAxis& u, const SliceAxis& v,
                     std::span<Classification> out, SliceRasterStats* stats) const;
    /// The potential, by interval pruning: exact at every grid point next to a point of the
    /// other sign (all a contour reads); elsewhere a bound of the right sign beyond the contact
    /// band, so classify's answer follows from every value either way.
    SampledField sampleField(std::span<const double> base, const FieldGrid& grid) const override;
    MapStats stats() const override;

    /// The obstacle's potential at q (negative inside; minus the penetration depth there).
    double potential(std::span<const double> q) const;
    /// The obstacle as a hash-consed set. A built map holds only its tape: the set is made
    /// from it at the first call (thread-safe) and kept with the map from then on.
    const kernel::Set& obstacle() const;
    const std::vector<Dof>& dofs() const { return dofs_; }
    double tolerance() const { return tolerance_; }
    /// The compiled obstacle classify evaluates (the same values as obstacle(), bit for bit up
    /// to the sign of a zero: a built map's min/max clauses may take their operands in the
    /// other order).
    const kernel::Tape& tape() const;
    const PreciseBuildInfo& buildInfo() const { return info_; }

  private:
    struct Evaluators;
    /// std::out_of_range for a value outside its DOF's range, unless periodicWraps and the DOF
    /// is periodic; returns whether such a periodic value was met.
    bool checkRange(std::span<const double> q, bool periodicWraps) const;
    /// q, or q with its periodic values wrapped into range held in `scratch`.
    std::span<const double> inRange(std::span<const double> q, std::vector<double>& scratch) const;
    Classification fromPotential(double v) const;
    /// The evaluators of `tape`, the obstacle's compiled form (constructors).
    void prepare(kernel::Tape tape);
    /// This thread's exact tracer of the obstacle (prohibited: of obstacle + 2·tolerance).
    kernel::SegmentTracer& tracer(bool prohibited) const;
    /// Builds, once, what scattered classifications use (the trained short circuit, its cost
    /// model, the translation index); thread-safe.
    void prepareColdQueries() const;

    std::vector<Dof> dofs_;
    double tolerance_;
    PreciseBuildInfo info_;
    std::unique_ptr<Evaluators> eval_;
};

} // namespace orienteer::mapmakers
