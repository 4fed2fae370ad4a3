// Scene files written atomically, mesh paths rebased (docs/scene-format.md "Meshes": a mesh's
// file is relative to the scene file).
#include "orienteer/mapmakers/io/scene_file.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace orienteer::mapmakers {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

fs::path absoluteDir(const std::string& dir) {
    return fs::absolute(dir.empty() ? fs::path(".") : fs::path(dir)).lexically_normal();
}

// A relative path written for a file in `from`, as written for one in `to`.
void rebasePath(ordered_json& f, const fs::path& from, const fs::path& to) {
    if (!f.is_string()) return;
    const fs::path file = f.get<std::string>();
    if (!file.is_relative()) return;
    const fs::path target = (from / file).lexically_normal();
    const fs::path rel = target.lexically_relative(to);
    f = rel.empty() ? target.generic_string() : rel.generic_string();
}

// Every {"mesh": {"file": F, ...}} below `j` (shapes nest through union, transform, ...), and a
// manipulator's "urdf" file and "package_path" folders.
void rebase(ordered_json& j, const fs::path& from, const fs::path& to) {
    if (j.is_object()) {
        if (auto m = j.find("mesh"); m != j.end() && m->is_object())
            if (auto f = m->find("file"); f != m->end()) rebasePath(*f, from, to);
        if (auto u = j.find("urdf"); u != j.end()) rebasePath(*u, from, to);
        if (auto p = j.find("package_path"); p != j.end() && p->is_array())
            for (auto& dir : *p)
                rebasePath(dir, from, to);
        for (auto& [key, value] : j.items())
            rebase(value, from, to);
    } else if (j.is_array()) {
        for (auto& value : j)
            rebase(value, from, to);
    }
}

} // namespace

std::string rebaseMeshPaths(const std::string& sceneJson, const std::string& fromDir,
                            const std::string& toDir) {
    ordered_json root;
    try {
        root = ordered_json::parse(sceneJson);
    } catch (const nlohmann::json::exception& e) {
        throw SceneWriteError(std::string("the scene is not valid JSON: ") + e.what());
    }
    rebase(root, absoluteDir(fromDir), absoluteDir(toDir));
    return root.dump(2) + "\n";
}

void writeFileAtomically(const std::string& path, const std::string& text) {
    const std::string staging = path + ".saving-" + std::to_string(::getpid());
    std::error_code ec;
    {
        std::ofstream f(staging, std::ios::binary | std::ios::trunc);
        if (f) {
            f << text;
            f.close();
        }
        if (!f) {
            fs::remove(staging, ec);
            throw SceneWriteError(path + ": cannot write the file");
        }
    }
    fs::rename(staging, path, ec);
    if (ec) {
        const std::string why = ec.message();
        fs::remove(staging, ec);
        throw SceneWriteError(path + ": cannot write the file (" + why + ")");
    }
}

} // namespace orienteer::mapmakers
