#pragma once
// Triangle meshes from files (STL ASCII/binary, OBJ, PLY) via assimp.
#include <string>

#include "sandbox/geometry/tri_mesh.h"

namespace rasp {

/// Reads every mesh of the file's scene graph (node transforms applied, meshes instanced by several
/// nodes appear once per node), multiplies coordinates by `scale` (file units → m, e.g. 1e-3 for mm),
/// and merges bit-identical vertices across sub-meshes. Points and lines are ignored; polygons are
/// triangulated. A node transform with negative determinant (mirror) reverses the winding so that
/// normals keep their side.
/// Throws InputError "cannot read mesh '<path>': <reason>" when assimp fails (with assimp's message),
/// when the file holds no triangles, when a vertex is not finite, or when scale is not finite and > 0.
TriMesh importMesh(const std::string& path, double scale);

}  // namespace rasp
