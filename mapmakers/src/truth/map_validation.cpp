#include "orienteer/mapmakers/truth/map_validation.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <random>
#include <span>
#include <stdexcept>

namespace orienteer::mapmakers {

namespace {

/// The class of a disagreement (a != t) by the rules of map_validation.hpp.
DisagreementKind kindOf(Classification answer, Classification truth, double gap, double band) {
    if (truth == Classification::Contact || gap <= band) return DisagreementKind::WithinBand;
    if (answer == Classification::Contact) return DisagreementKind::SpuriousContact;
    return answer == Classification::Safe ? DisagreementKind::WrongSafe
                                          : DisagreementKind::WrongProhibited;
}

} // namespace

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
    // Design parameters (docs/scene-format.md "Design parameters"): the checker poses the
    // concrete design of every sample, so samples share kDesigns random designs (each built
    // once) rather than drawing a design each.
    constexpr std::size_t kDesigns = 16;
    const std::size_t first = scene.firstParameter();
    if (first < d && n > 0) {
        std::vector<double> designs(kDesigns * (d - first));
        for (std::size_t j = 0; j < kDesigns; ++j)
            for (std::size_t k = first; k < d; ++k)
                designs[j * (d - first) + k - first] =
                    std::uniform_real_distribution<double>(scene.dofs[k].lo, scene.dofs[k].hi)(rng);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t k = first; k < d; ++k)
                flat[i * d + k] = designs[(i % kDesigns) * (d - first) + k - first];
    }
    std::vector<Classification> answers(n), truth(n);
    // The map's batches are thread-safe too; a large map's full tape is the slow side then.
    constexpr std::size_t kBatch = 4096;
    tbb::parallel_for(std::size_t{0}, (n + kBatch - 1) / kBatch, [&](std::size_t b) {
        const std::size_t lo = b * kBatch, count = std::min(kBatch, n - lo);
        map.classifyBatch(std::span<const double>(flat).subspan(lo * d, count * d),
                          std::span<Classification>(answers).subspan(lo, count));
    });
    auto config = [&](std::size_t i) {
        Configuration q;
        q.values.assign(flat.begin() + static_cast<std::ptrdiff_t>(i * d),
                        flat.begin() + static_cast<std::ptrdiff_t>((i + 1) * d));
        return q;
    };
    // The checker is the slow side; its queries are thread-safe.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i)
                              truth[i] = checker.classify(config(i));
                      });
    // Gaps of the disagreements (all samples of a map that answers contact everywhere).
    std::vector<std::size_t> differ;
    for (std::size_t i = 0; i < n; ++i)
        if (truth[i] != answers[i]) differ.push_back(i);
    std::vector<PairReport> worst(differ.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, differ.size(), 64),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t j = r.begin(); j != r.end(); ++j)
                              worst[j] = checker.check(config(differ[j])).worst;
                      });

    ValidationReport rep;
    rep.samples = n;
    rep.contactMeaning = map.contactMeaning();
    rep.conservative = map.conservative();
    for (std::size_t i = 0; i < n; ++i) {
        if (truth[i] == Classification::Prohibited) ++rep.prohibited;
        if (answers[i] == Classification::Contact) ++rep.contactAnswers;
    }
    rep.agree = n - differ.size();
    std::vector<Disagreement> others; // kept after the wrong ones
    for (std::size_t j = 0; j < differ.size(); ++j) {
        const std::size_t i = differ[j];
        Disagreement x;
        x.map = answers[i];
        x.truth = truth[i];
        x.gap = truth[i] == Classification::Prohibited ? worst[j].penetration : worst[j].distance;
        x.body = worst[j].b;
        x.kind = kindOf(x.map, x.truth, x.gap, options.band);
        rep.largestGap = std::max(rep.largestGap, x.gap);
        switch (x.kind) {
        case DisagreementKind::WithinBand:
            ++rep.withinBand;
            rep.largestBandGap = std::max(rep.largestBandGap, x.gap);
            break;
        case DisagreementKind::WrongSafe:
            ++rep.wrongSafe;
            break;
        case DisagreementKind::WrongProhibited:
            ++rep.wrongProhibited;
            break;
        case DisagreementKind::SpuriousContact:
            ++rep.spuriousContact;
            break;
        }
        x.wrong = x.kind == DisagreementKind::WrongSafe ||
                  x.kind == DisagreementKind::WrongProhibited ||
                  (x.kind == DisagreementKind::SpuriousContact &&
                   rep.contactMeaning == ContactMeaning::Surface);
        std::vector<Disagreement>& into = x.wrong ? rep.kept : others;
        if (into.size() < options.keep) {
            x.q = config(i);
            into.push_back(std::move(x));
        }
    }
    for (std::size_t j = 0; j < others.size() && rep.kept.size() < options.keep; ++j)
        rep.kept.push_back(std::move(others[j]));
    return rep;
}

} // namespace orienteer::mapmakers
