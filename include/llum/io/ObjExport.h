#pragma once

#include "llum/io/MaterialNames.h"
#include "llum/core/Mesh.h"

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
/// the material (ka, kd, ks, n of a triangle's first corner, and its name in `names`)
/// changes, named as mtlText names them.
std::string objText(const Mesh& mesh, ObjNormals normals = ObjNormals::PerWeldedVertex,
                    const std::string& mtllib = "", const MaterialNames* names = nullptr);

/// The first line of every .mtl llum writes (then its version): how writeObj knows a .mtl
/// it may replace.
inline constexpr const char* MTL_HEADER = "# written by llum ";

/// The .mtl for objText: MTL_HEADER, then one `newmtl` per distinct material in the order the
/// triangles first use them (Ka, Kd, Ks, Ns, 9 significant digits), named as the file named
/// it (`names`, one per triangle; a name whose faces differ in value, by vertex colours, as
/// `red_2`...) or else `material_K`; empty when the mesh has no per-vertex materials.
std::string mtlText(const Mesh& mesh, const MaterialNames* names = nullptr);

/// Whether the file's first line is MTL_HEADER's.
bool writtenByLlum(const std::filesystem::path& mtl);

/// Writes objText atomically; with `materials`, the .mtl beside it first (the output's name
/// with .mtl), referenced by `mtllib`, its materials named from `names`. A .mtl there that
/// llum did not write (writtenByLlum) is never replaced: IoError naming it, nothing written.
/// Throws IoError.
void writeObj(const Mesh& mesh, const std::filesystem::path& path,
              ObjNormals normals = ObjNormals::PerWeldedVertex, bool materials = false,
              const MaterialNames* names = nullptr);

} // namespace llum
