#include "orienteer/mapmakers/cspace_map.hpp"

#include <algorithm>
#include <stdexcept>

namespace orienteer::mapmakers {

void CSpaceMap::classifyBatch(std::span<const double> configs,
                              std::span<Classification> out) const {
    const std::size_t n = dofCount();
    if (configs.size() != out.size() * n)
        throw std::invalid_argument(
            "classifyBatch: configs must hold out.size() * dofCount() values");
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = classify(configs.subspan(i * n, n));
}

void CSpaceMap::sampleSlice(std::span<const double> base, const SliceAxis& u, const SliceAxis& v,
                            std::span<Classification> out) const {
    const std::size_t n = dofCount();
    if (base.size() != n || u.dof >= n || v.dof >= n || out.size() != u.samples * v.samples)
        throw std::invalid_argument("sampleSlice: base, axes and output size disagree");
    std::vector<double> configs(out.size() * n);
    for (std::size_t j = 0; j < v.samples; ++j) {
        const double qv = v.lo + (static_cast<double>(j) + 0.5) * (v.hi - v.lo) / v.samples;
        for (std::size_t i = 0; i < u.samples; ++i) {
            double* q = &configs[(j * u.samples + i) * n];
            for (std::size_t k = 0; k < n; ++k)
                q[k] = base[k];
            q[u.dof] = u.lo + (static_cast<double>(i) + 0.5) * (u.hi - u.lo) / u.samples;
            q[v.dof] = qv;
        }
    }
    classifyBatch(configs, out);
}

double fieldCode(Classification c) {
    switch (c) {
    case Classification::Safe:
        return 1;
    case Classification::Contact:
        return -1.0 / 3;
    case Classification::Prohibited:
        break;
    }
    return -1;
}

void checkFieldGrid(std::size_t dofCount, std::span<const double> base, const FieldGrid& grid) {
    if (base.size() != dofCount)
        throw std::invalid_argument("3-D field: the configuration has " +
                                    std::to_string(base.size()) + " values for " +
                                    std::to_string(dofCount) + " DOFs");
    for (std::size_t k = 0; k < 3; ++k)
        if (grid.dofs[k] >= dofCount || grid.dofs[k] == grid.dofs[(k + 1) % 3])
            throw std::invalid_argument("3-D field: the axes must be three different DOFs");
    for (std::size_t k = 0; k < 3; ++k)
        if (!(grid.lo[k] <= grid.hi[k]))
            throw std::invalid_argument("3-D field: an axis runs from above its end");
    if (grid.n < 2) throw std::invalid_argument("3-D field: at least 2 samples a side");
}

SampledField sampleClassificationField(const BatchClassifier& classify, std::size_t dofCount,
                                       std::span<const double> base, const FieldGrid& grid) {
    checkFieldGrid(dofCount, base, grid);
    const std::size_t n = grid.n, m = dofCount;
    SampledField field{grid.dofs, n, std::vector<double>(n * n * n)};
    std::vector<double> configs(n * n * m);
    std::vector<Classification> out(n * n);
    for (std::size_t c = 0; c < n; ++c) {
        for (std::size_t b = 0; b < n; ++b)
            for (std::size_t a = 0; a < n; ++a) {
                double* q = &configs[(b * n + a) * m];
                std::copy(base.begin(), base.end(), q);
                q[grid.dofs[0]] = grid.coordinate(0, a);
                q[grid.dofs[1]] = grid.coordinate(1, b);
                q[grid.dofs[2]] = grid.coordinate(2, c);
            }
        classify(configs, out);
        for (std::size_t i = 0; i < n * n; ++i)
            field.values[c * n * n + i] = fieldCode(out[i]);
    }
    return field;
}

SampledField CSpaceMap::sampleField(std::span<const double> base, const FieldGrid& grid) const {
    return sampleClassificationField(
        [this](std::span<const double> q, std::span<Classification> out) { classifyBatch(q, out); },
        dofCount(), base, grid);
}

void CSpaceMap::save(const std::string&, const Scene&) const {
    throw std::logic_error("maps of method " + method() + " cannot be saved");
}

} // namespace orienteer::mapmakers
