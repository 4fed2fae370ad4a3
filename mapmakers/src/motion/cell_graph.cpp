#include "orienteer/mapmakers/motion/cell_graph.hpp"

#include "glued_faces.hpp"

#include <cmath>
#include <stdexcept>

namespace orienteer::mapmakers {

CellGraph::CellGraph(const CellTree& tree, std::vector<Dof> dofs)
    : tree_(tree), dofs_(std::move(dofs)) {
    const std::size_t n = dofs_.size();
    if (n != tree.dofs().size())
        throw std::invalid_argument("cell graph: " + std::to_string(n) + " DOFs for a map of " +
                                    std::to_string(tree.dofs().size()));
    for (std::size_t k = 0; k < n; ++k)
        if (dofs_[k].lo != tree.dofs()[k].lo || dofs_[k].hi != tree.dofs()[k].hi)
            throw std::invalid_argument("cell graph: DOF " + tree.dofs()[k].name +
                                        " has another range in the map");
    const auto& nodes = tree.nodes();
    leafOfNode_.assign(nodes.size(), 0);
    std::vector<double> lo(n), hi(n);
    for (std::size_t k = 0; k < n; ++k) {
        lo[k] = dofs_[k].lo;
        hi[k] = dofs_[k].hi;
    }
    // Preorder walk keeping the current cell; the tree was validated when it was built.
    struct Frame {
        std::size_t node;
        bool upperDone; ///< lower subtree done, upper next
        double saved;
    };
    std::vector<Frame> stack;
    std::size_t i = 0;
    for (;;) {
        while (nodes[i].kind == CellTree::Kind::Split) {
            stack.push_back({i, false, hi[nodes[i].dof]});
            hi[nodes[i].dof] = nodes[i].at;
            i = i + 1;
        }
        leafOfNode_[i] = static_cast<Leaf>(kinds_.size());
        kinds_.push_back(nodes[i].kind);
        lo_.insert(lo_.end(), lo.begin(), lo.end());
        hi_.insert(hi_.end(), hi.begin(), hi.end());
        // Climb to the nearest split whose upper subtree is still to do.
        while (!stack.empty() && stack.back().upperDone) {
            const Frame f = stack.back();
            stack.pop_back();
            lo[nodes[f.node].dof] = f.saved;
        }
        if (stack.empty()) break;
        Frame& f = stack.back();
        const CellTree::Node& s = nodes[f.node];
        hi[s.dof] = f.saved;
        f.saved = lo[s.dof];
        lo[s.dof] = s.at;
        f.upperDone = true;
        i = s.upper;
    }
}

std::vector<double> CellGraph::centre(Leaf leaf) const {
    const auto l = lo(leaf), h = hi(leaf);
    std::vector<double> c(dofs_.size());
    for (std::size_t k = 0; k < c.size(); ++k)
        c[k] = 0.5 * (l[k] + h[k]);
    return c;
}

int CellGraph::depth(Leaf leaf, std::size_t k) const {
    const double w = hi(leaf)[k] - lo(leaf)[k], range = dofs_[k].hi - dofs_[k].lo;
    if (!(w > 0) || !(range > 0)) return 0;
    return static_cast<int>(std::lround(std::log2(range / w)));
}

double CellGraph::volumeFraction(Leaf leaf) const {
    double f = 1;
    for (std::size_t k = 0; k < dofs_.size(); ++k) {
        const double range = dofs_[k].hi - dofs_[k].lo;
        if (range > 0) f *= (hi(leaf)[k] - lo(leaf)[k]) / range;
    }
    return f;
}

void CellGraph::collect(std::span<const double> qlo, std::span<const double> qhi,
                        std::vector<Leaf>& out) const {
    const auto& nodes = tree_.nodes();
    std::vector<std::size_t> stack{0};
    while (!stack.empty()) {
        const std::size_t i = stack.back();
        stack.pop_back();
        const CellTree::Node& n = nodes[i];
        if (n.kind != CellTree::Kind::Split) {
            out.push_back(leafOfNode_[i]);
            continue;
        }
        // Closed cells: a query touching the split plane meets both sides. Lower first.
        if (qhi[n.dof] >= n.at) stack.push_back(n.upper);
        if (qlo[n.dof] <= n.at) stack.push_back(i + 1);
    }
}

std::vector<CellGraph::Leaf> CellGraph::leavesAt(std::span<const double> q) const {
    if (q.size() != dofs_.size())
        throw std::invalid_argument("cell graph: expected " + std::to_string(dofs_.size()) +
                                    " DOF values");
    std::vector<Leaf> out;
    for (std::size_t k = 0; k < q.size(); ++k)
        if (!(q[k] >= dofs_[k].lo && q[k] <= dofs_[k].hi)) return out;
    collect(q, q, out);
    return out;
}

template <class Accept>
void CellGraph::acrossPlane(Leaf leaf, std::size_t k, double myValue, double planeAt, Accept accept,
                            std::vector<Adjacency>& out) const {
    const std::size_t n = dofs_.size();
    std::vector<double> qlo(lo(leaf).begin(), lo(leaf).end()),
        qhi(hi(leaf).begin(), hi(leaf).end());
    qlo[k] = qhi[k] = planeAt;
    std::vector<Leaf> found;
    collect(qlo, qhi, found);
    const auto al = lo(leaf), ah = hi(leaf);
    for (const Leaf b : found) {
        if (b == leaf) continue;
        const auto bl = lo(b), bh = hi(b);
        if (!accept(bl[k], bh[k])) continue;
        bool patch = true; // a face patch of positive measure: overlap in every other DOF
        for (std::size_t j = 0; j < n && patch; ++j)
            if (j != k) patch = std::min(ah[j], bh[j]) > std::max(al[j], bl[j]);
        if (patch) out.push_back({b, static_cast<std::uint32_t>(k), myValue, planeAt});
    }
}

void CellGraph::neighbours(Leaf leaf, std::vector<Adjacency>& out) const {
    const auto l = lo(leaf), h = hi(leaf);
    for (std::size_t k = 0; k < dofs_.size(); ++k)
        detail::forEachGluedFace(dofs_[k], l[k], h[k],
                                 [&](double myValue, double planeAt, auto accept) {
                                     acrossPlane(leaf, k, myValue, planeAt, accept, out);
                                 });
}

void CellGraph::facePoint(Leaf leaf, const Adjacency& a, std::vector<double>& mine,
                          std::vector<double>& theirs) const {
    const std::size_t n = dofs_.size();
    mine.resize(n);
    const auto al = lo(leaf), ah = hi(leaf), bl = lo(a.leaf), bh = hi(a.leaf);
    for (std::size_t j = 0; j < n; ++j)
        mine[j] = 0.5 * (std::max(al[j], bl[j]) + std::min(ah[j], bh[j]));
    theirs = mine;
    mine[a.dof] = a.mine;
    theirs[a.dof] = a.theirs;
}

} // namespace orienteer::mapmakers
