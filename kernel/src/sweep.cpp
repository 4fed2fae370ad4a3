#include "orienteer/kernel/sweep.hpp"

#include "rewrite.hpp"

#include <stdexcept>

namespace orienteer::kernel {
namespace {

using Matrix3 = std::array<std::array<Set, 3>, 3>;

Matrix3 identity() {
    Matrix3 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m[i][j] = Set::constant(i == j ? 1.0 : 0.0);
    return m;
}

/// The right-handed rotation by `angle` about `axis`, entries as expressions.
Matrix3 elementary(Axis axis, Dimension angle) {
    const Set c = cos(Set::var(angle)), s = sin(Set::var(angle)), ms = detail::neg(s);
    const int i = axis == Axis::X ? 1 : axis == Axis::Y ? 2 : 0; // the plane (i, j) it turns
    const int j = (i + 1) % 3;
    Matrix3 m = identity();
    // Rx turns (y, z), Ry turns (z, x), Rz turns (x, y): m[i][i] = m[j][j] = c, m[j][i] = s.
    m[i][i] = c;
    m[j][j] = c;
    m[i][j] = ms;
    m[j][i] = s;
    return m;
}

Matrix3 product(const Matrix3& a, const Matrix3& b) {
    Matrix3 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            Set sum = Set::constant(0.0);
            for (int k = 0; k < 3; ++k)
                sum = detail::add(sum, detail::mul(a[i][k], b[k][j]));
            m[i][j] = sum;
        }
    return m;
}

/// p_d ↦ (Rᵀ p)_d = Σ_k R_kd p_k for each of the given coordinates.
template <std::size_t N>
Set rotateBy(const Set& body, const std::array<Dimension, N>& dims,
             const std::array<std::array<Set, N>, N>& r) {
    detail::DimensionMap map;
    for (std::size_t d = 0; d < N; ++d) {
        detail::AffineImage& image = map[dims[d]];
        for (std::size_t k = 0; k < N; ++k)
            if (!(r[k][d].isConstant() && r[k][d].node()->value() == 0.0))
                image.coefficients.emplace_back(dims[k], r[k][d]);
    }
    return detail::substituteAffine(body, map);
}

} // namespace

Set sweepTranslate(const Set& body, Dimension spatial, Dimension dof) {
    if (spatial == dof)
        throw std::invalid_argument("sweepTranslate: the degree of freedom '" + dof.name() +
                                    "' must differ from the spatial dimension");
    detail::DimensionMap map;
    map[spatial].coefficients = {{spatial, Set::constant(1.0)}, {dof, Set::constant(-1.0)}};
    return detail::substituteAffine(body, map);
}

Set sweepTranslate(const Set& body,
                   const std::vector<std::pair<Dimension, Dimension>>& spatialDof) {
    detail::DimensionMap map;
    for (const auto& [spatial, dof] : spatialDof) {
        for (const auto& other : spatialDof)
            if (other.first == dof)
                throw std::invalid_argument("sweepTranslate: the degree of freedom '" + dof.name() +
                                            "' is also a spatial dimension");
        auto& coefficients = map[spatial].coefficients;
        if (coefficients.empty()) coefficients.emplace_back(spatial, Set::constant(1.0));
        coefficients.emplace_back(dof, Set::constant(-1.0));
    }
    return detail::substituteAffine(body, map);
}

Set sweepRotatePlane(const Set& body, Dimension x, Dimension y, Dimension theta) {
    if (x == y || theta == x || theta == y)
        throw std::invalid_argument("sweepRotatePlane: x, y and theta must be three different "
                                    "dimensions");
    const Set c = cos(Set::var(theta)), s = sin(Set::var(theta));
    const std::array<std::array<Set, 2>, 2> r{{{c, detail::neg(s)}, {s, c}}};
    return rotateBy<2>(body, {x, y}, r);
}

Set sweepRotateAxes(const Set& body, const std::array<Dimension, 3>& xyz,
                    const std::vector<AxisRotation<Dimension>>& rotations) {
    if (xyz[0] == xyz[1] || xyz[1] == xyz[2] || xyz[0] == xyz[2])
        throw std::invalid_argument("sweepRotateAxes: x, y and z must be different dimensions");
    Matrix3 r = identity();
    for (const AxisRotation<Dimension>& rotation : rotations) {
        for (Dimension d : xyz)
            if (rotation.angle == d)
                throw std::invalid_argument("sweepRotateAxes: angle dimension '" + d.name() +
                                            "' is also a spatial dimension");
        r = product(r, elementary(rotation.axis, rotation.angle));
    }
    return rotateBy<3>(body, xyz, r);
}

Set sweepPose(const Set& body, const std::array<Dimension, 3>& xyz,
              const std::vector<AxisTranslation>& translations,
              const std::vector<AxisRotation<Dimension>>& rotations) {
    const Set rotated = rotations.empty() ? body : sweepRotateAxes(body, xyz, rotations);
    std::vector<std::pair<Dimension, Dimension>> spatialDof;
    for (const AxisTranslation& t : translations)
        spatialDof.emplace_back(xyz[static_cast<int>(t.axis)], t.offset);
    return spatialDof.empty() ? rotated : sweepTranslate(rotated, spatialDof);
}

} // namespace orienteer::kernel
