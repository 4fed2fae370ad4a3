#include "orienteer/mapmakers/scene/polygonise.hpp"

#include "orienteer/mapmakers/scene/convex_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace orienteer::mapmakers {

namespace {
// Rounding in the vertices may pull a facet a few ulps inside the solid; growing by this factor
// keeps the polytope a container (a conservative excess far below any tolerance that matters).
constexpr double kGrow = 1 + 1e-9;
} // namespace

std::vector<Eigen::Vector3d> circumscribedCylinder(double radius, double length, int sides) {
    if (sides < 3) throw std::invalid_argument("circumscribedCylinder: sides must be at least 3");
    // A regular n-gon with inradius r has circumradius r / cos(π/n).
    const double rc = kGrow * radius / std::cos(std::numbers::pi / sides);
    const double h = kGrow * length / 2;
    std::vector<Eigen::Vector3d> out;
    for (int k = 0; k < sides; ++k) {
        const double a = 2 * std::numbers::pi * k / sides;
        for (double z : {-h, h})
            out.emplace_back(rc * std::cos(a), rc * std::sin(a), z);
    }
    return out;
}

std::vector<Eigen::Vector3d> circumscribedSphere(double radius, int sides) {
    if (sides < 3) throw std::invalid_argument("circumscribedSphere: sides must be at least 3");
    const int bands = std::max(2, sides / 2);
    std::vector<Eigen::Vector3d> unit{Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
    for (int b = 1; b < bands; ++b) {
        const double polar = std::numbers::pi * b / bands;
        for (int k = 0; k < sides; ++k) {
            const double a = 2 * std::numbers::pi * k / sides;
            unit.emplace_back(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a),
                              std::cos(polar));
        }
    }
    // Inscribed in the unit sphere, the polytope's facets come within ρ < 1 of the centre;
    // scaling by radius / ρ puts the nearest facet at `radius`.
    const ConvexPiece hull = hullPiece(unit, 3);
    double rho = 1;
    for (const Halfspace& h : hull.halfspaces)
        rho = std::min(rho, -h.offset);
    std::vector<Eigen::Vector3d> out;
    for (const auto& p : unit)
        out.push_back(p * (kGrow * radius / rho));
    return out;
}

} // namespace orienteer::mapmakers
