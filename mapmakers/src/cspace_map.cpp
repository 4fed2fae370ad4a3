#include "orienteer/mapmakers/cspace_map.hpp"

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

} // namespace orienteer::mapmakers
