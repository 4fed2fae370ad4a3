#pragma once
// The five omnimodel projections of thesis ch. 5 (§5.6–5.10), building a CellTree: policies
// over the kernel's one division (kernel/division.hpp; src/omnimodel/projection_engine.hpp).
//
//   collDetPoint  grid of C-cells; each cell's centre configuration tested by workspace division
//                 (§5.6). Not conservative.
//   collDetBox    grid of C-cells; each whole cell tested by workspace division (§5.7).
//   collDetBSD    C-space divided adaptively; a box that workspace division cannot classify is
//                 split, down to the C resolution (§5.8).
//   isotropicBSD  the omnimodel divided in every dimension alike, with the known map (§5.9.1).
//   L-collDetBSD  collDetBSD guided by the predivModel, the workspace pre-divided once over
//                 the whole C-space (§5.10.1).
//
// Verdicts on an omnimodel box use conservative interval arithmetic on the examined set: range
// entirely < 0 → every configuration of the C-box makes interiors overlap there (prohibited);
// entirely > 0 → no pair even touches there; otherwise undecided. A C-cell becomes contact when
// undecided at both resolutions. After merging (§5.5.2) the four conservative methods give the
// same map (thesis Figure 5.9).
//
// Resolution (§5.5.1, §5.12.3): the C resolution box has side range / 2^depth in each DOF; the
// workspace resolution box is a cube of side (largest workspace extent) / 2^workspaceDepth.
// Division always halves the side with the largest width-to-resolution ratio (ties: the first
// listed), so every method visits the same dyadic boxes.
//
// Threads: C-space subtrees run in parallel (oneTBB); the map is identical for any thread count.
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/kernel/cancelled.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace orienteer::mapmakers {

enum class ProjectionMethod { CollDetPoint, CollDetBox, CollDetBSD, IsotropicBSD, LCollDetBSD };

/// Method names (docs/maps.md): "collDetPoint", "collDetBox", "collDetBSD", "isotropicBSD",
/// "L-collDetBSD".
std::string_view methodName(ProjectionMethod m);
std::optional<ProjectionMethod> projectionMethodFromName(std::string_view name);
/// Every method name, in thesis order.
std::vector<std::string> projectionMethodNames();

struct ProjectionOptions {
    ProjectionMethod method = ProjectionMethod::CollDetBSD;
    /// C-space depth (every DOF); < 0 → defaultDepth(dof count).
    int depth = -1;
    /// Per-DOF depth overrides (empty, or one per DOF with < 0 meaning `depth`).
    std::vector<int> dofDepths;
    /// Workspace depth; < 0 → the workspace resolution side equals the finest translational
    /// C resolution side (§5.12.3) but the depth is at most the deepest C depth + 1; the
    /// deepest C depth when no DOF translates.
    int workspaceDepth = -1;
    unsigned threads = 0; ///< 0 → all cores
    /// Merge sibling cells of one kind (§5.5.2). isotropicBSD always merges (§5.9.1).
    bool merge = true;
    /// Called with the fraction done (0..1), from any worker thread, never concurrently.
    std::function<void(double)> progress;
    /// Polled throughout; when it becomes true the build throws kernel::Cancelled promptly.
    const std::atomic<bool>* cancel = nullptr;
};

/// Sensible default C depth: 7 for ≤ 2 DOFs, 6 for 3, 5 for 4, 4 beyond.
int defaultDepth(std::size_t dofCount);

/// The resolutions a build will use (resolved defaults).
struct Resolution {
    std::vector<int> dofDepths;
    int workspaceDepth = 0;
    std::vector<double> dofSides; ///< C resolution box
    double workspaceSide = 0;     ///< workspace resolution cube
};
Resolution resolveResolution(const Omnimodel& om, const ProjectionOptions& options);

/// Projects the omnimodel into its C-space. Throws kernel::Cancelled, std::invalid_argument
/// (bad depths).
std::unique_ptr<CellTree> project(const Omnimodel& om, const ProjectionOptions& options);

/// The hook for `cspace map`: builds the scene's omnimodel and projects it. `method` is a
/// docs/maps.md method name; throws std::invalid_argument naming the method when it is not an
/// omnimodel one.
std::unique_ptr<CellTree> buildOmnimodelMap(const Scene& scene, std::string_view method,
                                            ProjectionOptions options);

} // namespace orienteer::mapmakers
