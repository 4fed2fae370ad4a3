#include "orienteer/mapmakers/omnimodel/partition.hpp"

#include "projection_engine.hpp"

#include <numeric>
#include <stdexcept>
#include <string>

namespace orienteer::mapmakers {

namespace {

using Kind = CellTree::Kind;

/// The placeholders of the levels above, in preorder (= slot order: the first halving is the
/// slot id's most significant bit, lower half first).
void collectSlots(const detail::CellPtr& c, std::vector<std::uint64_t>& out) {
    if (c->slot >= 0) {
        out.push_back(static_cast<std::uint64_t>(c->slot));
        return;
    }
    if (c->kind != Kind::Split) return;
    collectSlots(c->lo, out);
    collectSlots(c->hi, out);
}

} // namespace

PartitionedProjection::PartitionedProjection(const Omnimodel& om, ProjectionOptions options,
                                             int splitDepth)
    : options_(std::move(options)), split_(splitDepth) {
    options_.progress = nullptr;
    res_ = resolveResolution(om, options_);
    const int deepest = maxSplitDepth(res_);
    if (split_ < 1 || split_ > deepest)
        throw std::invalid_argument("partitioned projection: split depth must be 1.." +
                                    std::to_string(deepest) + ", got " + std::to_string(split_));
    method_ = std::string(methodName(options_.method));
    for (const OmniDof& d : om.dofs())
        dofs_.push_back({d.name, d.lo, d.hi});
    engine_ = std::make_unique<detail::Engine>(om, options_, res_);
    top_ = engine_->runTop(split_);
    collectSlots(top_, slots_);
}

PartitionedProjection::~PartitionedProjection() = default;

int PartitionedProjection::maxSplitDepth(const Resolution& res) {
    return std::accumulate(res.dofDepths.begin(), res.dofDepths.end(), 0);
}

unsigned PartitionedProjection::threads() const {
    return engine_->threads();
}

bool PartitionedProjection::conservative() const {
    return options_.method != ProjectionMethod::CollDetPoint;
}

Subtree PartitionedProjection::buildSlot(std::size_t i) {
    const std::uint64_t id = slots_.at(i);
    const detail::CellPtr c = engine_->runSlot(id, engine_->visits().at(id));
    Subtree nodes;
    detail::flatten(c, nodes);
    return nodes;
}

std::uint64_t PartitionedProjection::boxesExamined() const {
    return engine_->boxesExamined();
}

MapStats PartitionedProjection::parameters() const {
    return detail::resolutionStats(res_, options_);
}

// --- assembly --------------------------------------------------------------------------------

SubtreeAssembly::SubtreeAssembly(const PartitionedProjection& p)
    : slots_(p.slots_.size()),
      merge_(p.options_.merge || p.options_.method == ProjectionMethod::IsotropicBSD) {
    std::size_t next = 0;
    const auto copy = [&](const auto& self, const detail::CellPtr& c) -> std::int32_t {
        const auto i = static_cast<std::int32_t>(top_.size());
        top_.push_back(Top{c->kind, c->dof, c->at, -1, -1, -1});
        if (c->slot >= 0) {
            top_[static_cast<std::size_t>(i)].slot = static_cast<std::int64_t>(next++);
        } else if (c->kind == Kind::Split) {
            const std::int32_t lo = self(self, c->lo);
            const std::int32_t hi = self(self, c->hi);
            top_[static_cast<std::size_t>(i)].lo = lo;
            top_[static_cast<std::size_t>(i)].hi = hi;
        }
        return i;
    };
    copy(copy, p.top_);
}

void SubtreeAssembly::setSlot(std::size_t i, std::uint64_t nodeCount, Kind rootKind) {
    if (nodeCount == 0) throw std::invalid_argument("subtree assembly: an empty subtree");
    Slot& s = slots_.at(i);
    s.nodes = nodeCount;
    s.kind = nodeCount == 1 ? rootKind : Kind::Split;
    s.set = true;
}

bool SubtreeAssembly::complete() const {
    for (const Slot& s : slots_)
        if (!s.set) return false;
    return true;
}

// The levels above rebuilt bottom-up with the slots in place, sibling leaves of one kind merged
// as the one-process build merges them when it joins two halves (projection_engine.cpp join()).
std::int32_t SubtreeAssembly::assemble(std::int32_t t, std::vector<Assembled>& out) const {
    const Top& n = top_[static_cast<std::size_t>(t)];
    const auto i = static_cast<std::int32_t>(out.size());
    if (n.slot >= 0) {
        const Slot& s = slots_[static_cast<std::size_t>(n.slot)];
        if (!s.set)
            throw std::logic_error("subtree assembly: slot " + std::to_string(n.slot) +
                                   " was never set");
        out.push_back(Assembled{s.kind, 0, 0, n.slot, s.nodes, -1, -1});
        return i;
    }
    if (n.kind != Kind::Split) {
        out.push_back(Assembled{n.kind, 0, 0, -1, 1, -1, -1});
        return i;
    }
    out.push_back(Assembled{Kind::Split, n.dof, n.at, -1, 0, -1, -1});
    const std::int32_t lo = assemble(n.lo, out);
    const std::int32_t hi = assemble(n.hi, out);
    Assembled& a = out[static_cast<std::size_t>(i)];
    const Assembled &l = out[static_cast<std::size_t>(lo)], &h = out[static_cast<std::size_t>(hi)];
    if (merge_ && l.kind != Kind::Split && l.kind == h.kind) {
        a = Assembled{l.kind, 0, 0, -1, 1, -1, -1}; // one leaf, owned by no slot
        out.resize(static_cast<std::size_t>(i) + 1);
        return i;
    }
    a.lo = lo;
    a.hi = hi;
    a.size = 1 + l.size + h.size;
    return i;
}

std::uint64_t SubtreeAssembly::nodeCount() const {
    std::vector<Assembled> a;
    assemble(0, a);
    return a.front().size;
}

void SubtreeAssembly::emitFrom(const std::vector<Assembled>& a, std::int32_t i, std::uint64_t base,
                               const std::function<void(const CellTree::Node&)>& node,
                               const std::function<void(std::size_t, std::uint64_t)>& slot) const {
    const Assembled& n = a[static_cast<std::size_t>(i)];
    if (n.slot >= 0) {
        slot(static_cast<std::size_t>(n.slot), base);
        return;
    }
    if (n.kind != Kind::Split) {
        node(CellTree::Node{n.kind, 0, 0, 0});
        return;
    }
    const std::uint64_t lower = a[static_cast<std::size_t>(n.lo)].size;
    const std::uint64_t upper = base + 1 + lower;
    if (upper > UINT32_MAX)
        throw std::length_error("subtree assembly: the map has more than 2^32 nodes");
    node(CellTree::Node{Kind::Split, n.dof, static_cast<std::uint32_t>(upper), n.at});
    emitFrom(a, n.lo, base + 1, node, slot);
    emitFrom(a, n.hi, upper, node, slot);
}

void SubtreeAssembly::emit(const std::function<void(const CellTree::Node&)>& node,
                           const std::function<void(std::size_t, std::uint64_t)>& slot) const {
    std::vector<Assembled> a;
    assemble(0, a);
    emitFrom(a, 0, 0, node, slot);
}

} // namespace orienteer::mapmakers
