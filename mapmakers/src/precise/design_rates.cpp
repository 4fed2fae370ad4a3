#include "design_rates.hpp"

#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <cmath>

namespace orienteer::mapmakers {

DesignEnds designEnds(const Scene& scene) {
    DesignEnds ends;
    for (std::size_t k = 0; k < scene.parameters.size(); ++k) {
        const Parameter& p = scene.parameters[k];
        ends.lo.push_back(designAt(scene, {{p.name, p.lo}}));
        ends.hi.push_back(designAt(scene, {{p.name, p.hi}}));
    }
    return ends;
}

void attachDesignRates(const Scene& scene, const DesignEnds& ends,
                       const std::function<std::vector<ConvexPiece>(const Scene&)>& piecesOf,
                       std::vector<ConvexPiece>& pieces, const std::string& what) {
    const std::size_t np = scene.parameters.size();
    for (ConvexPiece& piece : pieces) {
        piece.vertexRates.assign(piece.vertices.size(), std::vector<Eigen::Vector3d>(np));
        piece.offsetRates.assign(piece.halfspaces.size(), std::vector<double>(np, 0.0));
    }
    const double tol = 1e-9 * scene.size();
    for (std::size_t k = 0; k < np; ++k) {
        const Parameter& par = scene.parameters[k];
        const std::vector<ConvexPiece> lo = piecesOf(ends.lo[k]), hi = piecesOf(ends.hi[k]);
        auto refuse = [&](const std::string& why) {
            throw PreciseMapError(
                what + ": its convex pieces do not move affinely with param." + par.name + " (" +
                why +
                "); the analytic mapmaker maps parameters that move faces without turning "
                "them. Fix the parameter (--fix) or use an omnimodel method");
        };
        if (lo.size() != pieces.size() || hi.size() != pieces.size())
            refuse("the number of pieces changes over its range");
        const double span = par.hi - par.lo, t = par.value - par.lo;
        for (std::size_t i = 0; i < pieces.size(); ++i) {
            ConvexPiece& p = pieces[i];
            const ConvexPiece &a = lo[i], &b = hi[i];
            if (p.isBall || a.isBall || b.isBall) refuse("a curved piece");
            if (a.vertices.size() != p.vertices.size() || b.vertices.size() != p.vertices.size() ||
                a.halfspaces.size() != p.halfspaces.size() ||
                b.halfspaces.size() != p.halfspaces.size())
                refuse("a piece gains or loses a vertex");
            for (std::size_t v = 0; v < p.vertices.size(); ++v) {
                const Eigen::Vector3d rate = (b.vertices[v] - a.vertices[v]) / span;
                if ((a.vertices[v] + t * rate - p.vertices[v]).norm() > tol)
                    refuse("a vertex does not move on a straight line");
                p.vertexRates[v][k] = rate;
            }
            for (std::size_t h = 0; h < p.halfspaces.size(); ++h) {
                const Halfspace &f = p.halfspaces[h], &fa = a.halfspaces[h], &fb = b.halfspaces[h];
                if ((fa.normal - f.normal).norm() > 1e-9 || (fb.normal - f.normal).norm() > 1e-9)
                    refuse("a face turns");
                const double rate = (fb.offset - fa.offset) / span;
                if (std::abs(fa.offset + t * rate - f.offset) > tol)
                    refuse("a face does not move linearly");
                p.offsetRates[h][k] = rate;
            }
        }
    }
}

} // namespace orienteer::mapmakers
