#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"

#include "orienteer/mapmakers/io/cell_tree_file.hpp"
#include "orienteer/mapmakers/periodic.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace orienteer::mapmakers {

namespace {

constexpr std::size_t kMaxDepth = 4096;
constexpr char kPayloadMagic[4] = {'O', 'C', 'T', '1'};

struct Cell {
    std::vector<double> lo, hi;
};

/// Index one past the subtree rooted at i; validates as it goes.
std::size_t checkSubtree(const std::vector<CellTree::Node>& nodes, std::size_t i, Cell& cell,
                         std::size_t depth) {
    if (i >= nodes.size())
        throw std::invalid_argument("cell tree: a split node's child is missing");
    if (depth > kMaxDepth)
        throw std::invalid_argument("cell tree: deeper than " + std::to_string(kMaxDepth));
    const CellTree::Node& n = nodes[i];
    if (n.kind != CellTree::Kind::Split) {
        if (static_cast<unsigned>(n.kind) > 3)
            throw std::invalid_argument("cell tree: node " + std::to_string(i) + " has a bad kind");
        return i + 1;
    }
    if (n.dof >= cell.lo.size())
        throw std::invalid_argument("cell tree: node " + std::to_string(i) + " splits DOF " +
                                    std::to_string(n.dof) + " of " +
                                    std::to_string(cell.lo.size()));
    if (!(n.at >= cell.lo[n.dof] && n.at <= cell.hi[n.dof]))
        throw std::invalid_argument("cell tree: node " + std::to_string(i) +
                                    " splits outside its cell");
    const double hi = cell.hi[n.dof];
    cell.hi[n.dof] = n.at;
    const std::size_t lowerEnd = checkSubtree(nodes, i + 1, cell, depth + 1);
    cell.hi[n.dof] = hi;
    if (n.upper != lowerEnd)
        throw std::invalid_argument("cell tree: node " + std::to_string(i) +
                                    " has a misplaced upper child");
    const double lo = cell.lo[n.dof];
    cell.lo[n.dof] = n.at;
    const std::size_t end = checkSubtree(nodes, n.upper, cell, depth + 1);
    cell.lo[n.dof] = lo;
    return end;
}

/// Appends the merged subtree rooted at i to out; returns its kind if it is a leaf.
void mergeInto(const std::vector<CellTree::Node>& in, std::size_t i,
               std::vector<CellTree::Node>& out) {
    const CellTree::Node& n = in[i];
    if (n.kind != CellTree::Kind::Split) {
        out.push_back(n);
        return;
    }
    const std::size_t at = out.size();
    out.push_back(n);
    mergeInto(in, i + 1, out);
    const std::size_t upper = out.size();
    mergeInto(in, n.upper, out);
    const CellTree::Node& a = out[at + 1];
    const CellTree::Node& b = out[upper];
    if (a.kind != CellTree::Kind::Split && a.kind == b.kind && upper == at + 2 &&
        out.size() == at + 3) {
        const CellTree::Kind k = a.kind;
        out.resize(at);
        out.push_back(CellTree::Node{k, 0, 0, 0});
        return;
    }
    out[at].upper = static_cast<std::uint32_t>(upper);
}

struct Tracer {
    const std::vector<CellTree::Node>& nodes;
    std::span<const double> from;
    std::vector<double> dir;
    bool prohibitedOnly = false; ///< pass contact cells too (traceProhibited)

    /// First non-safe (or prohibited) cell in the subtree at i over the parameter range [t0, t1].
    TraceResult walk(std::size_t i, double t0, double t1) const {
        const CellTree::Node& n = nodes[i];
        if (n.kind != CellTree::Kind::Split) {
            if (n.kind == CellTree::Kind::Safe ||
                (prohibitedOnly && n.kind == CellTree::Kind::Contact))
                return {1.0, Classification::Safe};
            return {t0, CellTree::toClassification(n.kind)};
        }
        const double f = from[n.dof], d = dir[n.dof];
        const std::size_t lower = i + 1, upper = n.upper;
        if (d == 0.0) {
            if (f < n.at) return walk(lower, t0, t1);
            if (f > n.at) return walk(upper, t0, t1);
            const TraceResult a = walk(lower, t0, t1);
            const TraceResult b = walk(upper, t0, t1);
            if (a.classification == Classification::Safe) return b;
            if (b.classification == Classification::Safe) return a;
            return b.t < a.t ? b : a;
        }
        const double ta = (n.at - f) / d;
        // The half the segment is in first, then the other; closed cells share the plane.
        const std::size_t first = d > 0 ? lower : upper, second = d > 0 ? upper : lower;
        if (t0 <= std::min(t1, ta)) {
            const TraceResult r = walk(first, t0, std::min(t1, ta));
            if (r.classification != Classification::Safe) return r;
        }
        if (std::max(t0, ta) <= t1) return walk(second, std::max(t0, ta), t1);
        return {1.0, Classification::Safe};
    }
};

template <class T> void put(std::string& s, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    s.append(b, sizeof(T));
}

struct Reader {
    std::string_view s;
    std::size_t pos = 0;
    template <class T> T get(const char* what) {
        if (s.size() - pos < sizeof(T))
            throw std::runtime_error(std::string("cell tree payload truncated reading ") + what);
        T v;
        std::memcpy(&v, s.data() + pos, sizeof(T));
        pos += sizeof(T);
        return v;
    }
    std::string str(const char* what) {
        const auto n = get<std::uint32_t>(what);
        if (s.size() - pos < n)
            throw std::runtime_error(std::string("cell tree payload truncated reading ") + what);
        std::string r(s.substr(pos, n));
        pos += n;
        return r;
    }
};

std::string percent(double f) {
    std::ostringstream o;
    o.precision(4);
    o << 100.0 * f;
    return o.str();
}

} // namespace

Classification CellTree::toClassification(Kind k) {
    switch (k) {
    case Kind::Safe:
        return Classification::Safe;
    case Kind::Prohibited:
        return Classification::Prohibited;
    default:
        return Classification::Contact;
    }
}

CellTree::CellTree(std::string method, bool conservative, std::vector<DofRange> dofs,
                   std::vector<Node> nodes, MapStats extraStats)
    : method_(std::move(method)), conservative_(conservative), dofs_(std::move(dofs)),
      nodes_(std::move(nodes)), extra_(std::move(extraStats)) {
    if (nodes_.empty()) throw std::invalid_argument("cell tree: no nodes");
    if (nodes_.size() > std::numeric_limits<std::uint32_t>::max())
        throw std::invalid_argument("cell tree: too many nodes");
    Cell cell;
    for (DofRange& d : dofs_) {
        if (!(d.lo <= d.hi))
            throw std::invalid_argument("cell tree: DOF " + d.name + " has an empty range");
        d.periodic = d.periodic && d.hi - d.lo >= kFullTurn; // periodic.hpp wraps()
        cell.lo.push_back(d.lo);
        cell.hi.push_back(d.hi);
    }
    if (checkSubtree(nodes_, 0, cell, 0) != nodes_.size())
        throw std::invalid_argument("cell tree: nodes after the end of the tree");
}

Classification CellTree::classify(std::span<const double> q) const {
    if (q.size() != dofs_.size())
        throw std::invalid_argument("classify: expected " + std::to_string(dofs_.size()) +
                                    " DOF values, got " + std::to_string(q.size()));
    std::vector<double> wrapped; // docs/scene-format.md "Periodic DOFs": any turn will do
    for (std::size_t k = 0; k < dofs_.size(); ++k) {
        const DofRange& d = dofs_[k];
        if (!d.periodic || (q[k] >= d.lo && q[k] <= d.hi)) continue;
        if (wrapped.empty()) wrapped.assign(q.begin(), q.end());
        wrapped[k] = wrapTurn(q[k], d.lo, d.hi);
    }
    if (!wrapped.empty()) q = wrapped;
    std::size_t i = 0;
    while (nodes_[i].kind == Kind::Split)
        i = q[nodes_[i].dof] < nodes_[i].at ? i + 1 : nodes_[i].upper;
    return toClassification(nodes_[i].kind);
}

TraceResult CellTree::trace(std::span<const double> from, std::span<const double> to) const {
    return walkSegment(from, to, false);
}

TraceResult CellTree::traceProhibited(std::span<const double> from,
                                      std::span<const double> to) const {
    return walkSegment(from, to, true);
}

void CellTree::save(const std::string& path, const Scene& scene) const {
    writeCellTreeMap(path, scene, *this);
}

TraceResult CellTree::walkSegment(std::span<const double> from, std::span<const double> to,
                                  bool prohibitedOnly) const {
    const std::size_t n = dofs_.size();
    if (from.size() != n || to.size() != n)
        throw std::invalid_argument("trace: expected " + std::to_string(n) + " DOF values");
    Tracer tr{nodes_, from, std::vector<double>(n), prohibitedOnly};
    double t0 = 0, t1 = 1;
    for (std::size_t k = 0; k < n; ++k) {
        tr.dir[k] = to[k] - from[k];
        // Clip to the C-space box (the map says nothing outside it).
        if (tr.dir[k] == 0.0) {
            if (from[k] < dofs_[k].lo || from[k] > dofs_[k].hi) return {1.0, Classification::Safe};
            continue;
        }
        double a = (dofs_[k].lo - from[k]) / tr.dir[k], b = (dofs_[k].hi - from[k]) / tr.dir[k];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    if (t0 > t1) return {1.0, Classification::Safe};
    return tr.walk(0, t0, t1);
}

std::size_t CellTree::leafCount() const {
    return static_cast<std::size_t>(std::count_if(
        nodes_.begin(), nodes_.end(), [](const Node& n) { return n.kind != Kind::Split; }));
}

double CellTree::volumeFraction(Kind k) const {
    // Preorder walk carrying each node's share of the volume (splits are rarely at midpoints
    // exactly after merging, so use the stored coordinates).
    Cell cell;
    for (const DofRange& d : dofs_) {
        cell.lo.push_back(d.lo);
        cell.hi.push_back(d.hi);
    }
    double total = 0;
    struct Walk {
        const std::vector<Node>& nodes;
        Kind k;
        double operator()(std::size_t i, Cell& c, double frac) const {
            const Node& n = nodes[i];
            if (n.kind != Kind::Split) return n.kind == k ? frac : 0.0;
            const double lo = c.lo[n.dof], hi = c.hi[n.dof], w = hi - lo;
            const double fl = w > 0 ? (n.at - lo) / w : 0.5;
            c.hi[n.dof] = n.at;
            double r = (*this)(i + 1, c, frac * fl);
            c.hi[n.dof] = hi;
            c.lo[n.dof] = n.at;
            r += (*this)(n.upper, c, frac * (1 - fl));
            c.lo[n.dof] = lo;
            return r;
        }
    };
    total = Walk{nodes_, k}(0, cell, 1.0);
    return total;
}

CellTree CellTree::merged() const {
    std::vector<Node> out;
    out.reserve(nodes_.size());
    mergeInto(nodes_, 0, out);
    return CellTree(method_, conservative_, dofs_, std::move(out), extra_);
}

MapStats CellTree::stats() const {
    MapStats s = extra_;
    s.entries["method"] = method_;
    s.entries["leaves"] = std::to_string(leafCount());
    s.entries["contact_percent"] = percent(volumeFraction(Kind::Contact));
    s.entries["safe_percent"] = percent(volumeFraction(Kind::Safe));
    s.entries["prohibited_percent"] = percent(volumeFraction(Kind::Prohibited));
    s.entries["conservative"] = conservative_ ? "yes" : "no";
    return s;
}

std::string CellTree::payloadHead(const std::vector<DofRange>& dofs, std::uint64_t nodeCount) {
    std::string s(kPayloadMagic, 4);
    put<std::uint32_t>(s, static_cast<std::uint32_t>(dofs.size()));
    for (const DofRange& d : dofs) {
        put<std::uint32_t>(s, static_cast<std::uint32_t>(d.name.size()));
        s += d.name;
        put<double>(s, d.lo);
        put<double>(s, d.hi);
    }
    put<std::uint64_t>(s, nodeCount);
    return s;
}

std::string CellTree::payloadTail(const MapStats& extra) {
    std::string s;
    put<std::uint32_t>(s, static_cast<std::uint32_t>(extra.entries.size()));
    for (const auto& [k, v] : extra.entries) {
        put<std::uint32_t>(s, static_cast<std::uint32_t>(k.size()));
        s += k;
        put<std::uint32_t>(s, static_cast<std::uint32_t>(v.size()));
        s += v;
    }
    return s;
}

void CellTree::putNodeRecord(char* out, const Node& n) {
    const auto kind = static_cast<std::uint8_t>(n.kind);
    std::memcpy(out, &kind, 1);
    std::memcpy(out + 1, &n.dof, 4);
    std::memcpy(out + 5, &n.upper, 4);
    std::memcpy(out + 9, &n.at, 8);
}

CellTree::Node CellTree::nodeRecord(const char* in) {
    Node n;
    std::uint8_t kind = 0;
    std::memcpy(&kind, in, 1);
    n.kind = static_cast<Kind>(kind);
    std::memcpy(&n.dof, in + 1, 4);
    std::memcpy(&n.upper, in + 5, 4);
    std::memcpy(&n.at, in + 9, 8);
    return n;
}

std::string CellTree::serialize() const {
    std::string s = payloadHead(dofs_, nodes_.size());
    const std::size_t at = s.size();
    s.resize(at + nodes_.size() * kNodeRecordBytes);
    for (std::size_t i = 0; i < nodes_.size(); ++i)
        putNodeRecord(s.data() + at + i * kNodeRecordBytes, nodes_[i]);
    return s + payloadTail(extra_);
}

CellTree CellTree::deserialize(std::string_view payload, std::string method, bool conservative,
                               const std::vector<bool>& periodic) {
    if (payload.size() < 4 || payload.substr(0, 4) != std::string_view(kPayloadMagic, 4))
        throw std::runtime_error("cell tree payload: bad magic (not a cell-tree map)");
    Reader r{payload, 4};
    const auto ndofs = r.get<std::uint32_t>("DOF count");
    if (ndofs > 4096)
        throw std::runtime_error("cell tree payload: implausible DOF count " +
                                 std::to_string(ndofs));
    std::vector<DofRange> dofs;
    for (std::uint32_t i = 0; i < ndofs; ++i) {
        DofRange d;
        d.name = r.str("DOF name");
        d.lo = r.get<double>("DOF range");
        d.hi = r.get<double>("DOF range");
        d.periodic = i < periodic.size() && periodic[i];
        dofs.push_back(std::move(d));
    }
    const auto nnodes = r.get<std::uint64_t>("node count");
    if (nnodes == 0 || nnodes > (payload.size() - r.pos) / kNodeRecordBytes)
        throw std::runtime_error("cell tree payload: node count " + std::to_string(nnodes) +
                                 " does not fit the payload");
    std::vector<Node> nodes(nnodes);
    for (Node& n : nodes) {
        const auto k = r.get<std::uint8_t>("node");
        if (k > 3)
            throw std::runtime_error("cell tree payload: bad node kind " + std::to_string(k));
        n.kind = static_cast<Kind>(k);
        n.dof = r.get<std::uint32_t>("node");
        n.upper = r.get<std::uint32_t>("node");
        n.at = r.get<double>("node");
    }
    MapStats extra;
    const auto nstats = r.get<std::uint32_t>("stats count");
    for (std::uint32_t i = 0; i < nstats; ++i) {
        std::string k = r.str("stat name");
        extra.entries[k] = r.str("stat value");
    }
    if (r.pos != payload.size()) throw std::runtime_error("cell tree payload: trailing bytes");
    try {
        return CellTree(std::move(method), conservative, std::move(dofs), std::move(nodes),
                        std::move(extra));
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(std::string("cell tree payload: ") + e.what());
    }
}

} // namespace orienteer::mapmakers
