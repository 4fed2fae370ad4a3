#include "fixed_dofs.hpp"

#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"

#include <algorithm>
#include <sstream>

namespace orienteer::mapmakers::detail {

bool FixedDofs::any() const {
    return std::any_of(at.begin(), at.end(), [](const auto& v) { return v.has_value(); });
}

std::vector<double> FixedDofs::searched(std::span<const double> q) const {
    std::vector<double> out;
    for (std::size_t k = 0; k < at.size(); ++k)
        if (!at[k]) out.push_back(q[k]);
    return out;
}

std::vector<double> FixedDofs::full(std::span<const double> searched) const {
    std::vector<double> out;
    std::size_t i = 0;
    for (const auto& v : at)
        out.push_back(v ? *v : searched[i++]);
    return out;
}

std::vector<Dof> FixedDofs::searchedDofs(const std::vector<Dof>& dofs) const {
    std::vector<Dof> out;
    for (std::size_t k = 0; k < at.size(); ++k)
        if (!at[k]) out.push_back(dofs[k]);
    return out;
}

void FixedDofs::expand(PlanResult& r) const {
    for (auto& q : r.path)
        q = full(q);
    for (CellBox& b : r.wall) {
        b.lo = full(b.lo);
        b.hi = full(b.hi);
    }
}

FixedDofs fixedParameters(const std::vector<Dof>& dofs, const std::vector<double>& from,
                          const std::vector<double>& to, const PlanOptions& options) {
    if (from.size() != dofs.size() || to.size() != dofs.size())
        throw std::invalid_argument("plan: expected " + std::to_string(dofs.size()) +
                                    " DOF values");
    for (const std::string& name : options.free) {
        const auto it = std::find_if(dofs.begin(), dofs.end(), [&](const Dof& d) {
            return d.type == DofType::Parameter && d.fullName == name;
        });
        if (it == dofs.end()) {
            std::string known;
            for (const Dof& d : dofs)
                if (d.type == DofType::Parameter) known += (known.empty() ? "" : ", ") + d.fullName;
            throw std::invalid_argument("--free: '" + name +
                                        "' is no design parameter of the map (" +
                                        (known.empty() ? "it has none" : "it has " + known) + ")");
        }
    }
    FixedDofs fixed;
    fixed.at.resize(dofs.size());
    for (std::size_t k = 0; k < dofs.size(); ++k) {
        const Dof& d = dofs[k];
        if (d.type != DofType::Parameter ||
            std::find(options.free.begin(), options.free.end(), d.fullName) != options.free.end())
            continue;
        if (!(from[k] >= d.lo && from[k] <= d.hi))
            throw PlanInputError(PlanInputError::End::Start,
                                 "start is outside the map's range of " + d.fullName);
        if (to[k] != from[k]) {
            std::ostringstream o;
            o << "goal has " << d.fullName << "=" << to[k] << ", the start " << from[k]
              << ": a plan keeps the design (give --free " << d.fullName
              << " to let the path change it)";
            throw PlanInputError(PlanInputError::End::Goal, o.str());
        }
        fixed.at[k] = from[k];
    }
    return fixed;
}

namespace {

struct Slicer {
    const std::vector<CellTree::Node>& in;
    const FixedDofs& fixed;
    std::vector<std::uint32_t> index; ///< full DOF index → searched index
    std::vector<CellTree::Node> out;

    void emit(std::size_t i) {
        for (;;) {
            const CellTree::Node& n = in[i];
            if (n.kind != CellTree::Kind::Split) {
                out.push_back({n.kind, 0, 0, 0});
                return;
            }
            if (const auto& v = fixed.at[n.dof]) { // only the side holding the value
                i = *v >= n.at ? n.upper : i + 1;
                continue;
            }
            const std::size_t self = out.size();
            out.push_back({CellTree::Kind::Split, index[n.dof], 0, n.at});
            emit(i + 1);
            out[self].upper = static_cast<std::uint32_t>(out.size());
            i = n.upper;
        }
    }
};

} // namespace

CellTree sliceCellTree(const CellTree& tree, const FixedDofs& fixed) {
    Slicer s{tree.nodes(), fixed, std::vector<std::uint32_t>(tree.dofCount(), 0), {}};
    std::vector<CellTree::DofRange> ranges;
    for (std::size_t k = 0; k < tree.dofCount(); ++k)
        if (!fixed.at[k]) {
            s.index[k] = static_cast<std::uint32_t>(ranges.size());
            ranges.push_back(tree.dofs()[k]);
        }
    s.emit(0);
    return CellTree(tree.method(), tree.conservative(), std::move(ranges), std::move(s.out));
}

std::size_t FixedDofsMap::dofCount() const {
    std::size_t n = 0;
    for (const auto& v : fixed_.at)
        n += v ? 0 : 1;
    return n;
}

Classification FixedDofsMap::classify(std::span<const double> q) const {
    return map_.classify(fixed_.full(q));
}

TraceResult FixedDofsMap::trace(std::span<const double> from, std::span<const double> to) const {
    return map_.trace(fixed_.full(from), fixed_.full(to));
}

TraceResult FixedDofsMap::traceProhibited(std::span<const double> from,
                                          std::span<const double> to) const {
    return map_.traceProhibited(fixed_.full(from), fixed_.full(to));
}

} // namespace orienteer::mapmakers::detail
