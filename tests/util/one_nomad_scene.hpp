#pragma once
// A 2-D scene of one obstacle and one nomad with DOFs x, y (translate, [-9, 9]) and t (rotate
// about z, [-4, 4]), both shapes given as scene-file JSON (docs/scene-format.md "Shapes"): the
// fixture of the hand-computed ground-truth cases.
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <string>

namespace orienteer::test {

inline mapmakers::Scene planarScene(const std::string& obstacle, const std::string& nomad) {
    return mapmakers::parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "obstacles":[{"name":"o","shape":)" +
                                     obstacle + R"(}],
      "nomads":[{"name":"n","shape":)" +
                                     nomad + R"(,"dofs":[
        {"name":"x","type":"translate","axis":"x","range":[-9,9]},
        {"name":"y","type":"translate","axis":"y","range":[-9,9]},
        {"name":"t","type":"rotate","axis":"z","range":[-4,4]}]}]})",
                                 "planar scene");
}

} // namespace orienteer::test
