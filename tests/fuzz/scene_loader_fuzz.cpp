// libFuzzer harness for the scene loader (docs/scene-format.md): any byte string must either load
// or throw SceneError, never crash, hang or trip a sanitizer. Loaded scenes are taken further
// through the initial configuration, poses and convex pieces, where degenerate geometry would
// surface.
//
//   build-fuzz/bin/scene_loader_fuzz -max_len=4096 -timeout=10 CORPUS_DIR resources/scenes
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/pose.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

using namespace orienteer::mapmakers;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    Scene scene;
    try {
        scene = parseScene(text, "fuzz.json");
    } catch (const SceneError&) {
        return 0;
    }
    const Configuration q = initialConfiguration(scene);
    checkInRange(scene, q);
    (void)movingPoses(scene, q);
    (void)collisionPairs(scene);
    (void)formatConfiguration(scene, q);
    try {
        (void)parseConfiguration(scene, formatConfiguration(scene, q));
    } catch (const ConfigError&) {
        __builtin_trap(); // the formatted initial configuration must parse back
    }
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
        try {
            (void)obstaclePieces(scene, i);
        } catch (const PieceError&) {
        }
    }
    for (const auto& ref : scene.movingBodies()) {
        try {
            (void)movingPieces(scene, ref);
        } catch (const PieceError&) {
        }
    }
    return 0;
}
