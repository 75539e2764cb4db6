#pragma once

#include "llum/Mesh.h"

#include <filesystem>
#include <string>

namespace llum {

/// How `vn` lines are shared (SPEC §4).
enum class ObjNormals {
    PerWeldedVertex, ///< one `vn` per distinct normal of a welded position (smoothed normals)
    PerCorner,       ///< one `vn` per triangle corner (`--normals face`)
};

/// OBJ text with one `v` per welded position (weldIds; 9 significant digits, which read back
/// bit-exact), `vn` lines as `normals` says and `f a//n b//n c//n` faces. With a `mtllib`
/// name and per-vertex materials, faces are preceded by `mtllib` and a `usemtl` line wherever
/// the material (ka, kd, ks, n of a triangle's first corner) changes, named as mtlText names
/// them.
std::string objText(const Mesh& mesh, ObjNormals normals = ObjNormals::PerWeldedVertex,
                    const std::string& mtllib = "");

/// The .mtl for objText: one `newmtl material_K` per distinct material in the order the
/// triangles first use them (Ka, Kd, Ks, Ns, 9 significant digits); empty when the mesh has
/// no per-vertex materials.
std::string mtlText(const Mesh& mesh);

/// Writes objText atomically; with `materials`, the .mtl beside it first (the output's name
/// with .mtl), referenced by `mtllib`. Throws IoError.
void writeObj(const Mesh& mesh, const std::filesystem::path& path,
              ObjNormals normals = ObjNormals::PerWeldedVertex, bool materials = false);

} // namespace llum
