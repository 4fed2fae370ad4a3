#pragma once
// Exact tests of two placed convex cells, the ground-truth checker's own arbiter where FCL's two
// GJK solvers disagree: the separating-axis theorem for two polytopes (2-D: edge normals; 3-D:
// face normals and cross products of edge pairs), and distances by closest features.
#include "orienteer/mapmakers/truth/convex_cell.hpp"

#include <Eigen/Geometry>

namespace orienteer::mapmakers::truth {

/// Two polytopes placed by ta and tb: the largest gap between their projections over the
/// separating-axis candidates. > 0: they are apart (by at least that); < 0: their interiors
/// overlap, and it is minus the least translation that separates them; 0: they touch.
double satSeparation(const ConvexCell& a, const Eigen::Isometry3d& ta, const ConvexCell& b,
                     const Eigen::Isometry3d& tb, int dims);

/// Any two placed cells (polytopes or balls): > 0 their distance; < 0 their interiors overlap
/// (how deep is only roughly the penetration); 0 they touch.
double exactGap(const ConvexCell& a, const Eigen::Isometry3d& ta, const ConvexCell& b,
                const Eigen::Isometry3d& tb, int dims);

/// A quick exact proof that two cells are more than `margin` apart: some facet plane of one has
/// the other wholly beyond it by more than `margin` (for a ball: its centre beyond by more than
/// margin + radius). `bInA` places b's frame in a's (ta⁻¹ tb). False proves nothing.
bool apartByFacets(const ConvexCell& a, const ConvexCell& b, const Eigen::Isometry3d& bInA,
                   double margin);

} // namespace orienteer::mapmakers::truth
