#include "orienteer/mapmakers/truth/map_validation.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <random>
#include <stdexcept>

namespace orienteer::mapmakers {

ValidationReport validateMap(const Scene& scene, const CSpaceMap& map,
                             const InterferenceChecker& checker, const ValidationOptions& options) {
    const std::size_t n = options.samples, d = scene.dofs.size();
    if (map.dofCount() != d)
        throw std::invalid_argument("validateMap: the map has " + std::to_string(map.dofCount()) +
                                    " DOFs, the scene " + std::to_string(d));
    std::mt19937_64 rng(options.seed);
    std::vector<double> flat(n * d);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < d; ++k)
            flat[i * d + k] =
                std::uniform_real_distribution<double>(scene.dofs[k].lo, scene.dofs[k].hi)(rng);
    std::vector<Classification> answers(n), truth(n);
    map.classifyBatch(flat, answers);
    auto config = [&](std::size_t i) {
        Configuration q;
        q.values.assign(flat.begin() + static_cast<std::ptrdiff_t>(i * d),
                        flat.begin() + static_cast<std::ptrdiff_t>((i + 1) * d));
        return q;
    };
    // FCL is the slow side; the checker's queries are thread-safe.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i)
                              truth[i] = checker.classify(config(i));
                      });

    ValidationReport rep;
    rep.samples = n;
    for (std::size_t i = 0; i < n; ++i) {
        if (truth[i] == Classification::Prohibited) ++rep.prohibited;
        if (truth[i] == answers[i]) {
            ++rep.agree;
            continue;
        }
        Disagreement x;
        x.q = config(i);
        x.map = answers[i];
        x.truth = truth[i];
        const CheckReport r = checker.check(x.q);
        x.gap = truth[i] == Classification::Prohibited ? r.worst.penetration : r.worst.distance;
        x.body = r.worst.b;
        x.near = truth[i] == Classification::Contact || answers[i] == Classification::Contact ||
                 x.gap <= options.band;
        rep.largestGap = std::max(rep.largestGap, x.gap);
        if (x.near) {
            ++rep.nearContact;
            rep.largestNearGap = std::max(rep.largestNearGap, x.gap);
        } else if (answers[i] == Classification::Safe) {
            ++rep.wrongSafe;
        } else if (answers[i] == Classification::Prohibited) {
            ++rep.wrongProhibited;
        } else {
            ++rep.wrongOther;
        }
        if (rep.kept.size() < options.keep) rep.kept.push_back(std::move(x));
    }
    return rep;
}

} // namespace orienteer::mapmakers
