// Mesh files through Assimp (docs/scene-format.md "Meshes"). The post-processing flags are those
// OMPL.app reads its problems with, so a COLLADA file's <up_axis> is applied the same way (Assimp
// rotates a Z-up file to Y-up in the root node's transform, and every node transform is applied
// here) and the vertex mean matches the one OMPL.app moves its robots about.
#include "orienteer/mapmakers/scene/mesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>

namespace orienteer::mapmakers {

const char* decomposeName(MeshDecompose mode) {
    switch (mode) {
    case MeshDecompose::Exact:
        return "exact";
    case MeshDecompose::Auto:
        return "auto";
    case MeshDecompose::Hull:
        return "hull";
    }
    return "?";
}

namespace {

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, RawMesh& out) {
    const aiMatrix4x4 t = parent * node.mTransformation;
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
        const aiMesh& m = *scene.mMeshes[node.mMeshes[i]];
        const int base = static_cast<int>(out.vertices.size());
        for (unsigned v = 0; v < m.mNumVertices; ++v) {
            const aiVector3D p = t * m.mVertices[v];
            const Eigen::Vector3d q(p.x, p.y, p.z);
            if (!q.allFinite())
                throw MeshError("vertex " + std::to_string(out.vertices.size()) +
                                " has a non-finite coordinate (NaN or infinity)");
            out.vertices.push_back(q);
        }
        for (unsigned f = 0; f < m.mNumFaces; ++f) {
            const aiFace& face = m.mFaces[f];
            if (face.mNumIndices != 3) continue; // points and lines bound nothing
            std::array<int, 3> tri{};
            for (int k = 0; k < 3; ++k) {
                if (face.mIndices[k] >= m.mNumVertices)
                    throw MeshError("a face refers to vertex " + std::to_string(face.mIndices[k]) +
                                    " of a mesh with " + std::to_string(m.mNumVertices));
                tri[k] = base + static_cast<int>(face.mIndices[k]);
            }
            out.triangles.push_back(tri);
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        collect(scene, *node.mChildren[c], t, out);
}

} // namespace

RawMesh readMeshFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw MeshError("cannot open the mesh file");
    Assimp::Importer importer;
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* scene = importer.ReadFile(
        path, aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                  aiProcess_SortByPType | aiProcess_OptimizeGraph);
    if (!scene || !scene->mRootNode) {
        std::string why = importer.GetErrorString();
        if (why.empty()) why = "unknown reason";
        throw MeshError("cannot read the mesh file: " + why);
    }
    if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || !scene->HasMeshes())
        throw MeshError("the mesh file holds no triangles");
    RawMesh out;
    collect(*scene, *scene->mRootNode, aiMatrix4x4(), out);
    if (out.triangles.empty()) throw MeshError("the mesh file holds no triangles");
    return out;
}

Eigen::Vector3d vertexMean(const RawMesh& mesh) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& v : mesh.vertices)
        sum += v;
    return mesh.vertices.empty() ? sum : Eigen::Vector3d(sum / double(mesh.vertices.size()));
}

} // namespace orienteer::mapmakers
