#pragma once

#include "llum/Mesh.h"

#include <filesystem>
#include <string>

namespace llum {

/// OBJ text with `v` (full float precision), `vn` and `f a//a b//b c//c` lines. Vertices
/// that share a position (weldIds) and a normal are written once.
std::string objText(const Mesh& mesh);

/// Writes objText atomically. Throws IoError.
void writeObj(const Mesh& mesh, const std::filesystem::path& path);

} // namespace llum
