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
/// bit-exact), `vn` lines as `normals` says and `f a//n b//n c//n` faces.
std::string objText(const Mesh& mesh, ObjNormals normals = ObjNormals::PerWeldedVertex);

/// Writes objText atomically. Throws IoError.
void writeObj(const Mesh& mesh, const std::filesystem::path& path,
              ObjNormals normals = ObjNormals::PerWeldedVertex);

} // namespace llum
