#pragma once
// A thin wall and a square nomad that translates in x and y: the scene for act solid against a
// real map. Wall: [0, 0.02] x [-3, 3]; nomad: the unit square about its origin. Worked out by
// hand (Minkowski sum), the C-space obstacle is the box x in [-0.5, 0.52], y in [-3.5, 3.5]:
// thinner than any step of a slider drag, so only a trace of the whole step sees it.
#include <string>

namespace orienteer::test {

inline constexpr const char* kThinWall = R"({
  "name": "thin_wall",
  "description": "A thin wall and a unit square nomad translating in x, y (act-solid tests).",
  "workspace": { "dims": 2, "box": [[-10, 10], [-10, 10]] },
  "obstacles": [ { "name": "wall", "shape": { "box": [[0, 0.02], [-3, 3]] } } ],
  "nomads": [
    { "name": "square",
      "shape": { "hull": [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]] },
      "dofs": [
        { "name": "x", "type": "translate", "axis": "x", "range": [-8, 8] },
        { "name": "y", "type": "translate", "axis": "y", "range": [-8, 8] }
      ],
      "initial": { "x": -4, "y": 0 } }
  ],
  "manipulators": [],
  "mapmaker": { "method": "analytic" }
})";

/// The C-space obstacle's faces (see above).
inline constexpr double kWallLeft = -0.5, kWallRight = 0.52, kWallTop = 3.5;

} // namespace orienteer::test
