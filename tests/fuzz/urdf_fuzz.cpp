// libFuzzer harness for URDF manipulators (docs/scene-format.md "URDF manipulators"): any bytes,
// written as a .urdf file that a scene's manipulator names, must either load or throw SceneError
// naming the scene, the key and the URDF; never crash, hang or trip a sanitizer.
//
//   build-fuzz/bin/urdf_fuzz -max_len=16384 -timeout=30 CORPUS_DIR resources/robots
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace orienteer::mapmakers;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string dir = "/tmp";
    const std::string urdf = "orienteer_urdf_fuzz_" + std::to_string(::getpid()) + ".urdf";
    std::ofstream(dir + "/" + urdf, std::ios::binary)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    const std::string scene = R"({"workspace": {"dims": 3, "box": [[-2, 2], [-2, 2], [-2, 2]]},
      "obstacles": [{"name": "block", "shape": {"box": [[1, 1.5], [-0.2, 0.2], [0, 1]]}}],
      "manipulators": [{"name": "arm", "urdf": ")" +
                              urdf + R"(", "package_path": ["."]}]})";
    try {
        (void)parseScene(scene, dir + "/fuzz_scene.json");
    } catch (const SceneError&) {
    }
    return 0;
}
