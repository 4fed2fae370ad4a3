// Omnimodel maps of scenes judged by the ground truth (InterferenceChecker, FCL): the
// conservative methods give no wrong safe or prohibited answer, curved bodies included.
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace orienteer::mapmakers;

namespace {

struct SceneCase {
    const char* name;
    const char* json;
    int depth;
};

const SceneCase kCases[] = {
    {"2-D medium spheres", R"({
  "name": "medium spheres 2d",
  "workspace": { "dims": 2, "box": [[-1, 1], [-1, 1]] },
  "obstacles": [ { "name": "o", "shape": { "ball": { "center": [0, 0], "radius": 0.25 } } } ],
  "nomads": [ { "name": "s", "shape": { "ball": { "center": [0, 0], "radius": 0.25 } },
    "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-2, 2] },
              { "name": "y", "type": "translate", "axis": "y", "range": [-2, 2] } ] } ],
  "manipulators": [] })",
     7},
    {"2-D rotating bar by a disc and a block", R"({
  "name": "bar",
  "workspace": { "dims": 2, "box": [[-6, 6], [-6, 6]] },
  "obstacles": [ { "name": "o", "shape": { "ball": { "center": [0, 1.5], "radius": 1 } } },
                 { "name": "b", "shape": { "box": [[3, 5], [-3, -1]] } } ],
  "nomads": [ { "name": "bar", "shape": { "box": [[-2, 2.5], [-0.4, 0.4]] },
    "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-3, 3] },
              { "name": "theta", "type": "rotate", "axis": "z", "range": [-3.1416, 3.1416] } ] } ],
  "manipulators": [] })",
     6},
    {"2-D two discs moving", R"({
  "name": "two discs",
  "workspace": { "dims": 2, "box": [[-3, 3], [-3, 3]] },
  "obstacles": [ { "name": "o", "shape": { "box": [[-0.5, 0.5], [-3, -2]] } } ],
  "nomads": [ { "name": "a", "shape": { "ball": { "center": [0, 0], "radius": 0.7 } },
    "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-2, 2] } ] },
              { "name": "b", "shape": { "ball": { "center": [0, 0], "radius": 0.5 } },
    "dofs": [ { "name": "y", "type": "translate", "axis": "y", "range": [-2.5, 2] } ] } ],
  "manipulators": [] })",
     6},
    {"3-D big spheres, 3 DOFs", R"({
  "name": "big spheres 3d",
  "workspace": { "dims": 3, "box": [[-1, 1], [-1, 1], [-1, 1]] },
  "obstacles": [ { "name": "o", "shape": { "ball": { "center": [0, 0, 0], "radius": 0.5 } } } ],
  "nomads": [ { "name": "s", "shape": { "ball": { "center": [0, 0, 0], "radius": 0.5 } },
    "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-2, 2] },
              { "name": "y", "type": "translate", "axis": "y", "range": [-2, 2] },
              { "name": "z", "type": "translate", "axis": "z", "range": [-2, 2] } ] } ],
  "manipulators": [] })",
     4},
};

} // namespace

TEST(OmnimodelMap, ConservativeMethodsAgreeWithTheInterferenceChecker) {
    for (const SceneCase& sc : kCases) {
        const Scene scene = parseScene(sc.json, sc.name);
        const InterferenceChecker checker(scene);
        for (const std::string& method : projectionMethodNames()) {
            if (method == "collDetPoint") continue;
            ProjectionOptions o;
            o.depth = sc.depth;
            o.threads = 2;
            const auto map = buildOmnimodelMap(scene, method, o);
            std::mt19937_64 rng(23);
            int wrong = 0, safe = 0, prohibited = 0;
            // 10^5 ground-truth checks for one curved-body map, 2500 for the others.
            const int n = &sc == &kCases[0] && method == "L-collDetBSD" ? 100000 : 2500;
            for (int i = 0; i < n; ++i) {
                Configuration q;
                for (const Dof& d : scene.dofs)
                    q.values.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
                const Classification m = map->classify(q.values);
                if (m == Classification::Contact) continue;
                (m == Classification::Safe ? safe : prohibited)++;
                wrong += checker.classify(q) != m;
            }
            EXPECT_EQ(wrong, 0) << sc.name << " " << method;
            EXPECT_GT(safe, n / 10) << sc.name << " " << method;
            EXPECT_GT(prohibited, 0) << sc.name << " " << method;
        }
    }
}

TEST(OmnimodelMap, UnknownMethodIsRefusedByName) {
    const Scene scene = parseScene(kCases[0].json, "x.json");
    try {
        buildOmnimodelMap(scene, "collDetBSd", {});
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("collDetBSd"), std::string::npos);
    }
}
