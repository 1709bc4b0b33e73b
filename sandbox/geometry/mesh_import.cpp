#include "sandbox/geometry/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <sstream>

#include "sandbox/core/errors.h"

namespace rasp {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
    throw InputError("cannot read mesh '" + path + "': " + why);
}

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, TriMesh& out,
             const std::string& path) {
    const aiMatrix4x4 global = parent * node.mTransformation;
    const bool mirrored = aiMatrix3x3(global).Determinant() < 0;
    for (unsigned mi = 0; mi < node.mNumMeshes; ++mi) {
        if (node.mMeshes[mi] >= scene.mNumMeshes) fail(path, "node references a missing mesh");
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[mi]];
        const int base = static_cast<int>(out.vertices.size());
        const unsigned nv = mesh.mNumVertices;
        out.vertices.reserve(out.vertices.size() + nv);
        for (unsigned v = 0; v < nv; ++v) {
            const aiVector3D p = global * mesh.mVertices[v];
            out.vertices.emplace_back(static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z));
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points / lines (polygons are triangulated)
            std::array<int, 3> t;
            for (int k = 0; k < 3; ++k) {
                if (face.mIndices[k] >= nv) fail(path, "face index out of range");
                t[k] = base + static_cast<int>(face.mIndices[k]);
            }
            if (mirrored) std::swap(t[1], t[2]);
            out.triangles.push_back(t);
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], global, out, path);
}

}  // namespace

TriMesh importMesh(const std::string& path, double scale) {
    if (!(scale > 0) || !std::isfinite(scale)) {
        std::ostringstream s;
        s << "scale must be finite and > 0, got " << scale;
        fail(path, s.str());
    }
    Assimp::Importer importer;
    // DropNormals: STL carries per-face normals, which would otherwise stop JoinIdenticalVertices from
    // merging the corners of neighbouring faces (docs/physics.md, "The software stack").
    // Read without post-processing first: JoinIdenticalVertices silently merges a NaN vertex into
    // another one, so non-finite coordinates must be caught on the raw data.
    const aiScene* raw = importer.ReadFile(path, 0);
    if (!raw) fail(path, importer.GetErrorString());
    if ((raw->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !raw->mRootNode) fail(path, "incomplete scene");
    for (unsigned m = 0; m < raw->mNumMeshes; ++m) {
        const aiMesh& mesh = *raw->mMeshes[m];
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D& p = mesh.mVertices[v];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                std::ostringstream s;
                s << "vertex " << v << " of mesh " << m << " is not finite (" << p.x << ", " << p.y << ", " << p.z << ")";
                fail(path, s.str());
            }
        }
    }
    const aiScene* scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                        aiProcess_DropNormals);
    if (!scene) fail(path, importer.GetErrorString());

    TriMesh mesh;
    aiMatrix4x4 identity;
    collect(*scene, *scene->mRootNode, identity, mesh, path);
    if (mesh.triangles.empty()) fail(path, "no triangles");
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        mesh.vertices[i] *= scale;
        if (!mesh.vertices[i].allFinite()) {  // e.g. a node transform or the scale overflowed
            std::ostringstream s;
            s << "vertex " << i << " is not finite after transforms and scaling";
            fail(path, s.str());
        }
    }
    mesh.weldIdenticalVertices();
    return mesh;
}

}  // namespace rasp
