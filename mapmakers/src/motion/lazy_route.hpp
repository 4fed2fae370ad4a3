#pragma once
// Lazy refinement of a precise map's division along the route (thesis §9.6.2; §3.2.10: divide
// only where the answer is still open). A weighted A* runs over the leaves of the division that
// are not prohibited, a unit of length in a contact leaf costing more than one in a safe leaf,
// contact leaves already at the deepest division left out; the contact leaves of the route it
// finds are halved in place and the search goes on from where it was, until the route is all
// safe or no route is left. The search is kept between refinements: only the leaves whose
// search-tree path ran through a refined leaf are searched again (a lifelong A*, in the manner
// of Koenig and Likhachev's LPA*).
//
// It decides nothing itself: the verdict (path, proof, undecided) is CellPlanner's over the
// division it leaves, so only the cells near the routes tried are divided deep. Private to
// motion/.
#include "cell_planner.hpp"
#include "precise_division.hpp"

#include <cstddef>
#include <queue>
#include <vector>

namespace orienteer::mapmakers::detail {

enum class LazyRoute {
    Safe,    ///< the route found crosses only safe leaves
    Refined, ///< it crossed contact leaves, now refined: search again
    None,    ///< no route avoids prohibited leaves and contact leaves at the deepest division
             ///< (or the time limit ran out)
};

/// The searches of one plan over one division, which only this router refines meanwhile.
class LazyRouter {
  public:
    using Node = PreciseDivision::Node;
    /// `from` and `to` are full configurations (fixed DOFs included) whose leaves are all safe
    /// (refineAround).
    LazyRouter(PreciseDivision& division, const std::vector<Dof>& dofs, std::vector<double> from,
               std::vector<double> to, PlanBudget& budget);
    /// Searches on to a goal leaf and refines the route's contact leaves; `expanded` counts the
    /// leaves expanded.
    LazyRoute step(std::size_t& expanded);

  private:
    struct Entry {
        double f, g;
        Node leaf;
        bool operator>(const Entry& o) const { return f != o.f ? f > o.f : leaf > o.leaf; }
    };
    void grow();
    const std::vector<PreciseDivision::Adjacency>& neighbours(Node n);
    /// 0: the search leaves the leaf out.
    double weight(Node n) const;
    double distance(const std::vector<double>& a, const std::vector<double>& b) const;
    double heuristic(const std::vector<double>& c) const;
    void centre(Node n, std::vector<double>& c) const;
    void facePoints(Node a, const PreciseDivision::Adjacency& e, std::vector<double>& fa,
                    std::vector<double>& fb) const;
    void push(Node n);
    /// Halves the route's contact leaves, forgets the search below them and reopens the leaves
    /// next to what was forgotten.
    void refine(const std::vector<Node>& route);

    PreciseDivision& division_;
    const std::vector<Dof>& dofs_;
    std::vector<double> from_, to_;
    PlanBudget& budget_;
    std::vector<char> wraps_;
    std::vector<std::vector<double>> goals_;
    // Per node of the division (grown with it):
    std::vector<std::vector<PreciseDivision::Adjacency>> neighbours_;
    std::vector<char> known_;                        ///< neighbours_[n] is current
    std::vector<char> goal_;                         ///< a leaf holding a goal representative
    std::vector<double> g_;                          ///< cost from the start; infinite: not reached
    std::vector<PreciseDivision::Adjacency> parent_; ///< leaf: the parent, as in CellPlanner
    std::vector<std::vector<Node>> children_;        ///< the search tree (entries go stale)
    std::vector<char> closed_;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open_;
};

} // namespace orienteer::mapmakers::detail
