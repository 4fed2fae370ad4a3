// libFuzzer harness for mesh shapes (docs/scene-format.md "Meshes"): any bytes, written to a file
// whose extension the first byte picks, must either read, repair and decompose in 2-D and 3-D
// under every decompose mode, or throw MeshError; never crash, hang or trip a sanitizer.
//
//   build-fuzz/bin/mesh_fuzz -max_len=65536 -timeout=30 CORPUS_DIR tests/data/omplapp
#include "orienteer/mapmakers/scene/mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace orienteer::mapmakers;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    static const char* kExt[] = {".stl", ".obj", ".ply", ".dae", ".gltf", ".off"};
    const std::string path = "/tmp/orienteer_mesh_fuzz_" + std::to_string(::getpid()) +
                             kExt[data[0] % (sizeof kExt / sizeof *kExt)];
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1),
                                                static_cast<std::streamsize>(size - 1));
    RawMesh raw;
    try {
        raw = readMeshFile(path);
    } catch (const MeshError&) {
        return 0;
    }
    for (int dims : {2, 3})
        for (auto mode : {MeshDecompose::Exact, MeshDecompose::Auto, MeshDecompose::Hull}) {
            try {
                (void)buildMesh(raw, path, Eigen::Vector3d::Ones(), mode, dims);
            } catch (const MeshError&) {
            }
        }
    return 0;
}
