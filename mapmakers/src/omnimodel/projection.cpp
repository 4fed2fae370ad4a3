#include "orienteer/mapmakers/omnimodel/projection.hpp"

#include "projection_engine.hpp"

#include "orienteer/kernel/memory_meter.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <sstream>

namespace orienteer::mapmakers {

namespace {

constexpr std::array<std::string_view, 5> kNames = {"collDetPoint", "collDetBox", "collDetBSD",
                                                    "isotropicBSD", "L-collDetBSD"};

std::string fmt(double v) {
    std::ostringstream o;
    o.precision(6);
    o << v;
    return o.str();
}

} // namespace

std::string_view methodName(ProjectionMethod m) {
    return kNames[static_cast<std::size_t>(m)];
}

std::optional<ProjectionMethod> projectionMethodFromName(std::string_view name) {
    for (std::size_t i = 0; i < kNames.size(); ++i)
        if (kNames[i] == name) return static_cast<ProjectionMethod>(i);
    return std::nullopt;
}

std::vector<std::string> projectionMethodNames() {
    return std::vector<std::string>(kNames.begin(), kNames.end());
}

int defaultDepth(std::size_t dofCount) {
    if (dofCount <= 2) return 7;
    if (dofCount == 3) return 6;
    if (dofCount == 4) return 5;
    return 4;
}

Resolution resolveResolution(const Omnimodel& om, const ProjectionOptions& options) {
    const std::size_t n = om.dofs().size();
    if (!options.dofDepths.empty() && options.dofDepths.size() != n)
        throw std::invalid_argument("projection: " + std::to_string(options.dofDepths.size()) +
                                    " per-DOF depths given for " + std::to_string(n) + " DOFs");
    constexpr int kMaxDepth = 30;
    const int depth = options.depth < 0 ? defaultDepth(n) : options.depth;
    if (depth > kMaxDepth)
        throw std::invalid_argument("projection: --depth must be 0.." + std::to_string(kMaxDepth) +
                                    ", got " + std::to_string(depth));
    Resolution r;
    double finestTranslate = 0;
    for (std::size_t k = 0; k < n; ++k) {
        int dk =
            options.dofDepths.empty() || options.dofDepths[k] < 0 ? depth : options.dofDepths[k];
        if (dk > kMaxDepth)
            throw std::invalid_argument("projection: depth of DOF " + om.dofs()[k].name +
                                        " must be 0.." + std::to_string(kMaxDepth));
        r.dofDepths.push_back(dk);
        const OmniDof& d = om.dofs()[k];
        const double side = (d.hi - d.lo) / std::ldexp(1.0, dk);
        r.dofSides.push_back(side);
        if (d.type == DofType::Translate && side > 0)
            finestTranslate = finestTranslate > 0 ? std::min(finestTranslate, side) : side;
    }
    double extent = 0;
    for (kernel::Dimension d : om.workspaceDims())
        extent = std::max(extent, om.workspaceBox()[d].width());
    if (options.workspaceDepth >= 0) {
        if (options.workspaceDepth > kMaxDepth)
            throw std::invalid_argument("projection: --workspace-depth must be 0.." +
                                        std::to_string(kMaxDepth) + ", got " +
                                        std::to_string(options.workspaceDepth));
        r.workspaceDepth = options.workspaceDepth;
    } else {
        const int deepest =
            r.dofDepths.empty() ? depth : *std::max_element(r.dofDepths.begin(), r.dofDepths.end());
        r.workspaceDepth = deepest;
        if (finestTranslate > 0 && extent > 0) {
            // §5.12.3: side = finest translational C side; at most one level below the deepest
            // C depth, so a short translation (a prismatic joint, a nomad confined to a slot)
            // does not demand a workspace grid far finer than the map can show.
            const int t = static_cast<int>(std::ceil(std::log2(extent / finestTranslate) - 1e-9));
            r.workspaceDepth = std::clamp(t, 0, deepest + 1);
        }
    }
    r.workspaceSide = extent / std::ldexp(1.0, r.workspaceDepth);
    return r;
}

MapStats detail::resolutionStats(const Resolution& res, const ProjectionOptions& options) {
    MapStats s;
    std::ostringstream depths;
    for (std::size_t k = 0; k < res.dofDepths.size(); ++k)
        depths << (k ? "," : "") << res.dofDepths[k];
    s.entries["depth"] = depths.str();
    s.entries["workspace_depth"] = std::to_string(res.workspaceDepth);
    s.entries["merged"] =
        options.merge || options.method == ProjectionMethod::IsotropicBSD ? "yes" : "no";
    return s;
}

std::unique_ptr<CellTree> project(const Omnimodel& om, const ProjectionOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const kernel::memory::PeakScope memory; // this build's own peak, not the process's
    const Resolution res = resolveResolution(om, options);
    detail::Engine engine(om, options, res);
    const detail::CellPtr root = engine.run();
    std::vector<CellTree::Node> nodes;
    detail::flatten(root, nodes);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    MapStats extra = detail::resolutionStats(res, options);
    extra.entries["time_s"] = fmt(seconds);
    extra.entries["peak_memory_mb"] = kernel::memory::formatMegabytes(memory.peakBytes());
    extra.entries["threads"] = std::to_string(engine.threads());
    extra.entries["boxes_examined"] = std::to_string(engine.boxesExamined());

    std::vector<CellTree::DofRange> dofs;
    for (const OmniDof& d : om.dofs())
        dofs.push_back({d.name, d.lo, d.hi, d.periodic});
    return std::make_unique<CellTree>(std::string(methodName(options.method)),
                                      options.method != ProjectionMethod::CollDetPoint,
                                      std::move(dofs), std::move(nodes), std::move(extra));
}

} // namespace orienteer::mapmakers
