#pragma once
// One problem's plans over the seeds, tallied for a bench table (mapmakers_plan_bench,
// mapmakers_precise_plan_bench): paths found, the verdict of those not found, path lengths, and
// every returned segment re-traced by the map (short way round); and the problems' rows begun.
#include "orienteer/mapmakers/motion/plan.hpp"
#include "orienteer/mapmakers/periodic.hpp"

#include "orienteer/mapmakers/scene/scene.hpp"

#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace orienteer::bench {

struct PlanTally {
    std::size_t found = 0, segments = 0, traced = 0;
    std::string verdict; ///< of the last plan not found: "no path" or "undecided"
    std::vector<double> length;

    /// Adds one result; false when it found no path.
    bool add(const mapmakers::PlanResult& r, const mapmakers::CSpaceMap& map,
             const std::vector<mapmakers::Dof>& dofs) {
        using mapmakers::PlanStatus;
        if (r.status != PlanStatus::Found) {
            verdict = r.status == PlanStatus::NoPath ? "no path" : "undecided";
            return false;
        }
        ++found;
        length.push_back(r.length);
        for (std::size_t i = 0; i + 1 < r.path.size(); ++i, ++segments)
            traced += traceShortWay(map, dofs, r.path[i], r.path[i + 1]).classification ==
                      mapmakers::Classification::Safe;
        return true;
    }
    /// "found/runs", or the verdict when none was found.
    std::string ok(std::size_t runs) const {
        return found ? std::to_string(found) + "/" + std::to_string(runs) : verdict;
    }
};

/// The scene's initial configuration (goal false) or its goal (the initial where a nomad has none).
inline std::vector<double> sceneValues(const mapmakers::Scene& s, bool goal) {
    std::vector<double> q;
    for (const mapmakers::Nomad& n : s.nomads) {
        const auto& v = goal && n.goal ? *n.goal : n.initial;
        q.insert(q.end(), v.begin(), v.end());
    }
    return q;
}

/// Starts the problem's table row (its name, `width` wide) and loads its scene; nullopt, the row
/// ended "skipped: <why>", when it cannot be loaded.
inline std::optional<mapmakers::Scene> openProblem(const std::string& name, int width,
                                                   const std::function<mapmakers::Scene()>& load) {
    std::printf("%-*s ", width, name.c_str());
    std::fflush(stdout);
    try {
        return load();
    } catch (const std::exception& e) {
        std::printf("skipped: %s\n", e.what());
        return std::nullopt;
    }
}

} // namespace orienteer::bench
