#pragma once

#include "llum/core/Mesh.h"
#include "llum/io/ObjExport.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace llum {

/// The mesh formats an output's extension names (SPEC §4).
enum class MeshFormat { Obj, Ply };

/// `.obj` or `.ply` (any case); throws UsageError naming the path for any other extension, so
/// that a command can refuse it before it does any work.
MeshFormat meshFormatOf(const std::filesystem::path& path);

/// The most vertices a PLY written by llum holds: its face indices are `int` (the type every
/// PLY reader knows), which holds no larger index.
inline constexpr std::uint64_t MAX_PLY_VERTICES = 2147483647u;

/// Binary little-endian PLY: each vertex as it is in the mesh (`float x y z`, and
/// `nx ny nz` when it has normals, so that positions and normals read back bit-exact), faces
/// as `list uchar int vertex_indices`. Throws Error naming `where` when the mesh has more
/// vertices than MAX_PLY_VERTICES.
std::string plyBytes(const Mesh& mesh, const std::string& where = "mesh",
                     std::uint64_t maxVertices = MAX_PLY_VERTICES);

/// Writes the mesh in the format its extension names (OBJ through writeObj, with its .mtl
/// when `materials`, named from `names`; PLY through plyBytes, which has no materials), whole or
/// not at all. Throws UsageError for another extension, IoError.
void writeMesh(const Mesh& mesh, const std::filesystem::path& path,
               ObjNormals normals = ObjNormals::PerWeldedVertex, bool materials = false,
               const MaterialNames* names = nullptr);

} // namespace llum
