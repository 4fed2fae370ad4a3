#pragma once
// The periodic bar scene of periodic_scene_json.hpp, parsed.
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "util/periodic_scene_json.hpp"

namespace orienteer::test {

inline mapmakers::Scene periodicBarScene(bool periodic = true, bool seamBlock = true) {
    return mapmakers::parseScene(periodicBarJson(periodic, seamBlock), "periodic bar");
}

} // namespace orienteer::test
