#pragma once
// A 2-D scene for periodic rotate DOFs (docs/scene-format.md "Periodic DOFs"): a bar from its
// pivot out to x = 4 turns about z (theta, [−π, π], periodic unless asked otherwise) and slides a
// little along x; one block sits across its path at theta = ±π (the seam), another at theta = 0.
// From theta = 3 to theta = −3 the short way round meets the seam block, the long way (through
// 0) the other one. The text alone, for the command-line tests; periodic_scene.hpp parses it.
#include <string>

namespace orienteer::test {

/// The scene file's text; `periodic` false adds "periodic": false to theta, `seamBlock` false
/// leaves the seam block out (the way round through ±π is then clear).
inline std::string periodicBarJson(bool periodic = true, bool seamBlock = true) {
    return std::string(R"({ "name": "periodic bar",
  "workspace": { "dims": 2, "box": [[-6, 6], [-6, 6]] },
  "obstacles": [ )") +
           (seamBlock ? R"({ "name": "seam", "shape": { "box": [[-3.3, -2.7], [-0.2, 0.2]] } },
                 )"
                      : "") +
           R"({ "name": "zero", "shape": { "box": [[2.7, 3.3], [-0.2, 0.2]] } } ],
  "nomads": [ { "name": "bar", "shape": { "hull": [[0, -0.1], [4, -0.1], [4, 0.1], [0, 0.1]] },
      "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-0.5, 0.5] },
        { "name": "theta", "type": "rotate", "axis": "z",
          "range": [-3.141592653589793, 3.141592653589793])" +
           (periodic ? "" : R"(, "periodic": false)") + R"( } ] } ] })";
}

} // namespace orienteer::test
