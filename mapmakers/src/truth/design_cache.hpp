#pragma once
// Ground truth over design parameters (docs/scene-format.md "Design parameters"): a query's
// parameter values select a concrete design (designAt(), the shapes re-read at those values)
// and the checker of that design answers for the DOF part of the configuration. Designs are
// built once per distinct parameter vector and kept (up to kMaxDesigns, then started afresh), so
// sampling few designs with many configurations each is cheap. Thread-safe. Private to truth/.
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace orienteer::mapmakers::truth {

template <class Checker> class DesignCache {
  public:
    DesignCache(const Scene& scene, double tolerance) : scene_(scene), tolerance_(tolerance) {}

    /// The DOF part of q and, when q's parameters differ from the scene's values, the checker of
    /// that design (nullptr: the scene's own design answers).
    std::pair<std::shared_ptr<const Checker>, Configuration> at(const Configuration& q) const {
        if (q.size() != scene_.dimension())
            throw std::invalid_argument("interference check: expected " +
                                        std::to_string(scene_.dimension()) + " values, got " +
                                        std::to_string(q.size()));
        const std::size_t first = scene_.firstParameter();
        Configuration dofs;
        dofs.values.assign(q.values.begin(), q.values.begin() + static_cast<long>(first));
        std::vector<double> params(q.values.begin() + static_cast<long>(first), q.values.end());
        bool base = true;
        for (std::size_t k = 0; k < params.size(); ++k)
            base = base && params[k] == scene_.parameters[k].value;
        if (base) return {nullptr, std::move(dofs)};
        std::lock_guard lock(mutex_);
        auto& slot = designs_[params];
        if (!slot) {
            if (designs_.size() > kMaxDesigns) {
                designs_.clear();
                return {std::make_shared<const Checker>(designAt(scene_, params), tolerance_),
                        std::move(dofs)};
            }
            slot = std::make_shared<const Checker>(designAt(scene_, params), tolerance_);
        }
        return {slot, std::move(dofs)};
    }

  private:
    static constexpr std::size_t kMaxDesigns = 256;
    const Scene& scene_;
    double tolerance_;
    mutable std::mutex mutex_;
    mutable std::map<std::vector<double>, std::shared_ptr<const Checker>> designs_;
};

} // namespace orienteer::mapmakers::truth
