#pragma once

// Private to src/io: the two model readers behind importModel.

#include "llum/ModelImport.h"

#include <filesystem>
#include <string>

namespace llum::io {

/// OBJ with llum's own parser (MTL through tinyobjloader's reader). Keeps the file's `v`
/// indices as positionIds, one vertex per (position, normal, material) corner, polygons as
/// fans. Throws ParseError ("file:line: ...") / IoError naming the file.
ImportedModel readObj(const std::filesystem::path& path);

/// Every other format through Assimp (triangulated, node transforms applied, points and lines
/// dropped, no normals generated). Throws ParseError naming the file.
ImportedModel readWithAssimp(const std::filesystem::path& path);

/// `text` on one line (a reader's message may span several).
std::string oneLine(std::string text);

} // namespace llum::io
