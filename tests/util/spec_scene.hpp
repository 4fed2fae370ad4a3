#pragma once
// The example scene of docs/scene-format.md, verbatim (also resources/scenes/rectangles.json's
// geometry), for tests that need a known scene as text.

namespace orienteer::test {

inline constexpr const char* kSpecRectangles = R"({
  "name": "rectangles",
  "workspace": { "dims": 2, "box": [[-10, 10], [-10, 10]] },
  "obstacles": [ { "name": "block", "shape": { "box": [[2, 4], [-1, 1]] } } ],
  "nomads": [
    { "name": "slider",
      "shape": { "hull": [[-1, -0.5], [1, -0.5], [1, 0.5], [-1, 0.5]] },
      "dofs": [
        { "name": "x", "type": "translate", "axis": "x", "range": [-9, 9] },
        { "name": "y", "type": "translate", "axis": "y", "range": [-9, 9] },
        { "name": "theta", "type": "rotate", "axis": "z", "range": [-3.14159265, 3.14159265] }
      ],
      "initial": { "x": -5, "y": 0, "theta": 0 } }
  ],
  "manipulators": [],
  "mapmaker": { "method": "analytic" }
})";

} // namespace orienteer::test
