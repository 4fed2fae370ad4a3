#pragma once
// The projections' engine (projection.hpp): four division policies over the kernel's one
// divide-and-prune recursion (kernel/division.hpp), sharing the resolution, the box count and
// the progress report.
//
//   WorkspacePolicy  a C-box's workspace division (§5.6.1 steps 1–5, §5.7.1): prohibited as soon
//                    as one workspace box is proven solid, safe when every one is proven air;
//                    led by the predivModel for L-collDetBSD (§5.10.1).
//   PredivPolicy     L-collDetBSD's predivModel: the workspace divided once over all C-space.
//   CSpacePolicy     collDetPoint/Box (a grid) and collDetBSD/L-collDetBSD (adaptive): C-space
//                    division, each C-box classified by WorkspacePolicy.
//   IsoPolicy        isotropicBSD (§5.9.1): every dimension divided alike, the known map carried
//                    down the division.
//
// All four share one Box, narrowed before a child descends and restored after it (no copies on
// the sequential path); the parallel C-space levels give each side its own copy.
//
// Partitioned builds (omnimodel/partition.hpp): runTop(s) runs the same recursion but parks every
// C-space region created at C depth s — its box and the tape it would descend with — under its
// slot, the path of lower (0) / upper (1) halves from the root read as a binary number, and
// leaves a placeholder node (CellNode::slot) in the map. runSlot() later descends the parked
// regions of one slot exactly as run() would have, so the assembled map is run()'s map.
#include "orienteer/mapmakers/omnimodel/projection.hpp"

#include "orienteer/kernel/division.hpp"
#include "orienteer/kernel/tape.hpp"

#include <oneapi/tbb/enumerable_thread_specific.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace orienteer::mapmakers::detail {

using Kind = CellTree::Kind;

// The map under construction: a persistent binary tree (isotropicBSD hands halves of its known
// map to its children, §5.9.1), flattened into a CellTree at the end.
struct CellNode;
using CellPtr = std::shared_ptr<const CellNode>;
struct CellNode {
    Kind kind = Kind::Safe;
    std::uint32_t dof = 0;
    double at = 0;
    CellPtr lo, hi;
    std::int64_t slot = -1; ///< partitioned builds: a placeholder for this slot's subtree
};

/// The predivModel of L-collDetBSD (§5.10.1): the workspace divided once over the whole C-space.
struct PredivNode {
    enum class State { Free, Mixed, Possible } state = State::Possible;
    kernel::Tape tape; ///< pruned to this workspace box × the whole C-space
    int dim = -1;      ///< workspace dimension split (index into ws), -1 for a leaf
    double at = 0;     ///< split coordinate
    std::int32_t lo = -1, hi = -1;
};

/// Tapes shorter than this are evaluated as they are (measured on the Appendix B spheres:
/// pruning a ~20-clause tape costs more than evaluating it unpruned below).
constexpr std::size_t kPruneMinClauses = 32;

class Engine {
  public:
    Engine(const Omnimodel& om, const ProjectionOptions& opt, const Resolution& res);

    unsigned threads() const { return threads_; }
    std::uint64_t boxesExamined() const;
    /// Builds the map (in a oneTBB arena of threads() threads).
    CellPtr run();

    /// A C-space region parked at the split depth: what run() would have descended with.
    struct Visit {
        kernel::Box box;
        kernel::Tape tape;
    };
    /// run() down to C depth `split` (≥ 1), each region there parked (visits()) and left as a
    /// placeholder node.
    CellPtr runTop(int split);
    /// The parked regions by slot, each slot's in the order run() meets them (isotropicBSD
    /// meets one C-cell once per workspace box above it, §5.9.1; every other method once).
    const std::map<std::uint64_t, std::vector<Visit>>& visits() const { return visits_; }
    /// The subtree of one slot: its visits descended in turn, isotropicBSD's known map carried
    /// from one to the next (starting safe, as the root's).
    CellPtr runSlot(std::uint64_t slot, const std::vector<Visit>& visits);

    // --- the policies (kernel/division.hpp) ---------------------------------------------------
    struct WorkspacePolicy {
        struct Region {
            kernel::Box* box;
            int k;                    ///< workspace dimension to halve (index into ws_), or -1
            const PredivNode* lead;   ///< L-collDetBSD: the predivModel node of this workspace box
            kernel::Tape* rootPruned; ///< receives the tape pruned to an undecided root box
        };
        using Result = Classification;
        Engine& en;
        const kernel::Box& box(const Region& r) const { return *r.box; }
        kernel::Examine examine(Region& r) const;
        Result divide(const kernel::Division<WorkspacePolicy>& d, Region& r,
                      const kernel::Examination& e);
    };
    struct PredivPolicy {
        struct Region {
            kernel::Box* box;
        };
        using Result = std::int32_t; ///< index into prediv_
        Engine& en;
        const kernel::Box& box(const Region& r) const { return *r.box; }
        kernel::Examine examine(Region&) const { return kernel::Examine::Prune; }
        Result divide(const kernel::Division<PredivPolicy>& d, Region& r,
                      const kernel::Examination& e);
    };
    struct CSpacePolicy {
        struct Region {
            kernel::Box* box;
            int depth;
            int k = -1;             ///< C dimension to halve (index into c_), set by examine()
            std::uint64_t path = 0; ///< lower (0) / upper (1) halves taken from the root
        };
        using Result = CellPtr;
        Engine& en;
        const kernel::Box& box(const Region& r) const { return *r.box; }
        kernel::Examine examine(Region& r) const;
        Result divide(const kernel::Division<CSpacePolicy>& d, Region& r,
                      const kernel::Examination& e);
    };
    struct IsoPolicy {
        struct Region {
            kernel::Box* box;
            CellPtr known; ///< the map known so far over this box's C-space (§5.9.1)
            int depth;
            int kw = -1, kc = -1;   ///< workspace / C dimension to halve, set by examine()
            double rw = 0, rc = 0;  ///< their width-to-resolution ratios
            std::uint64_t path = 0; ///< C halves taken from the root, as CSpacePolicy's
        };
        using Result = CellPtr;
        Engine& en;
        const kernel::Box& box(const Region& r) const { return *r.box; }
        kernel::Examine examine(Region& r) const;
        Result divide(const kernel::Division<IsoPolicy>& d, Region& r,
                      const kernel::Examination& e);
    };

  private:
    /// The dimension (index into dims) to halve next: largest width / resolution above 1.
    static int splitDim(const kernel::Box& b, const std::vector<kernel::Dimension>& dims,
                        const std::vector<double>& res, double* ratio = nullptr);
    /// Share of the whole box's volume (over the listed dimensions) that b has.
    double share(const kernel::Box& b, bool withWorkspace) const;
    void report(double add, bool final = false);
    void counted() { ++counts_.local(); }
    CellPtr emit(Kind k, const kernel::Box& b);
    /// The tape a workspace box led by node starts from: the node's when it is shorter.
    static const kernel::Tape& ledTape(const PredivNode* node, const kernel::Tape& t);
    /// Workspace division of the C-box of b (collDetBox, collDetBSD, L-collDetBSD when led).
    Classification classifyWorkspace(const kernel::Tape& t, kernel::Box& b, bool led,
                                     kernel::Tape* rootPruned);
    Kind gridCell(const kernel::Tape& t, kernel::Box& b);
    /// Calls child(box) on the lower then the upper half of dimension d of b, restoring b.
    template <class Child> static auto halves(kernel::Box& b, kernel::Dimension d, Child&& child);
    /// The two C-space halves of b in dimension dim, each descended as the region make(box,
    /// lower) gives: on two threads (each half its own box) above parallelDepth_, else in turn
    /// on b itself; parked instead when they lie at the split depth (runTop). `path` is b's.
    template <class Policy, class Make>
    std::pair<CellPtr, CellPtr>
    cspaceHalves(const kernel::Division<Policy>& d, const kernel::Tape& t, kernel::Box& b,
                 kernel::Dimension dim, int depth, std::uint64_t path, Make&& make);
    /// Parks the region (box, tape) of a slot; returns its placeholder.
    CellPtr park(std::uint64_t slot, const kernel::Box& box, const kernel::Tape& tape);
    template <class F> void inArena(F&& f);

    const ProjectionOptions& opt_;
    kernel::Tape root_;
    kernel::Box box_;
    std::vector<kernel::Dimension> ws_, c_;
    std::vector<double> wsRes_, cRes_, totalWidth_;
    unsigned threads_ = 1;
    int parallelDepth_ = 0;
    std::vector<PredivNode> prediv_;
    WorkspacePolicy workspace_{*this};
    PredivPolicy predivPolicy_{*this};
    CSpacePolicy cspace_{*this};
    IsoPolicy iso_{*this};
    kernel::Division<WorkspacePolicy> workspaceDivision_;
    kernel::Division<PredivPolicy> predivDivision_;
    kernel::Division<CSpacePolicy> cspaceDivision_;
    kernel::Division<IsoPolicy> isoDivision_;
    oneapi::tbb::enumerable_thread_specific<std::uint64_t> counts_{0};
    std::atomic<double> done_{0}, reported_{0};
    std::mutex progressMutex_;
    int split_ = -1; ///< runTop's split depth, -1 for run()
    std::mutex visitsMutex_;
    std::map<std::uint64_t, std::vector<Visit>> visits_;
};

/// The resolution entries of a map's statistics: depth, workspace_depth, merged.
MapStats resolutionStats(const Resolution& res, const ProjectionOptions& options);

/// The CellTree nodes of a finished map, depth first, lower child first.
void flatten(const CellPtr& c, std::vector<CellTree::Node>& out);

} // namespace orienteer::mapmakers::detail
