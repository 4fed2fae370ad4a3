#pragma once
// Shapes as unions of convex pieces, each with both representations: halfspaces (for kernel flats
// and the Minkowski construction of the precise mapmaker) and vertices (for FCL and drawing).
// Balls stay curved pieces. 2-D pieces have z = 0 and normals with z = 0.
#include "orienteer/mapmakers/scene/scene.hpp"

#include <Eigen/Core>

#include <array>
#include <stdexcept>
#include <vector>

namespace orienteer::mapmakers {

/// n·p + d ≤ 0, |n| = 1.
struct Halfspace {
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    double offset = 0;
    double eval(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
};

/// A bounded convex polytope with non-empty interior, or a ball (curved).
struct ConvexPiece {
    bool isBall = false;
    // polytope
    std::vector<Halfspace> halfspaces;     ///< irredundant facets
    std::vector<Eigen::Vector3d> vertices; ///< 2-D: counter-clockwise order
    /// 3-D only: triangles of the boundary as vertex-index triples, outward (counter-clockwise
    /// seen from outside).
    std::vector<std::array<int, 3>> triangles;
    /// Design parameters (docs/scene-format.md "Design parameters"), filled by the analytic
    /// mapmaker only: per vertex / per halfspace, the rate of the vertex / of the offset in each
    /// parameter (vertexRates[i][k] = d vertices[i] / d p_k). Empty otherwise.
    std::vector<std::vector<Eigen::Vector3d>> vertexRates;
    std::vector<std::vector<double>> offsetRates;
    // ball
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0;

    /// True when p is in the closed piece (within `tol`).
    bool contains(const Eigen::Vector3d& p, double tol = 0) const;
};

/// A shape that cannot be split into convex pieces (e.g. ball ∩ polytope, polytope − ball).
class PieceError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The convex pieces of `shape` (interiors may overlap; their union is the shape, up to
/// boundaries). `clip`, when given, intersects every piece with that box first (obstacles are
/// clipped to the workspace; halfspaces become bounded). Throws PieceError for curved
/// intersections/differences, or an unbounded piece without a clip box.
std::vector<ConvexPiece> convexPieces(const Shape& shape, int dims,
                                      const Eigen::AlignedBox3d* clip = nullptr);

/// Pieces of an obstacle, clipped to the workspace box.
std::vector<ConvexPiece> obstaclePieces(const Scene& scene, std::size_t obstacle);
/// Pieces of a moving body (nomad or link) in its own frame.
std::vector<ConvexPiece> movingPieces(const Scene& scene, const MovingRef& ref);

/// Polytope from halfspaces: computes vertices (and triangles in 3-D), drops redundant
/// halfspaces. Returns false when the intersection has an empty interior.
bool finishPolytope(ConvexPiece& piece, int dims);
/// Polytope hull of points (2-D: monotone chain; 3-D: qhull). Throws PieceError when degenerate.
ConvexPiece hullPiece(const std::vector<Eigen::Vector3d>& points, int dims);

} // namespace orienteer::mapmakers
