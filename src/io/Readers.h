#pragma once

// Private to src/io: the model readers behind importModel.

#include "llum/io/ModelImport.h"

#include <filesystem>
#include <string>

namespace llum::io {

/// OBJ with llum's own parser (MTL through tinyobjloader's reader). Keeps the file's `v`
/// indices as positionIds, one vertex per (position, normal, material) corner, polygons as
/// fans. Throws ParseError ("file:line: ...") / IoError naming the file.
ImportedModel readObj(const std::filesystem::path& path);

/// PLY (ascii and binary), OFF (and COFF, NOFF, CNOFF) and STL (ASCII and binary) with
/// llum's own readers (PlyReader.cpp, OffReader.cpp, StlReader.cpp): the page's, with no
/// Assimp; natively the tests hold them to Assimp's result. Corners joined bit for bit as
/// readWithAssimpInProcess joins them. Throws ParseError naming the file and the line (text)
/// or byte / element (binary) / IoError.
ImportedModel readPly(const std::filesystem::path& path);
ImportedModel readOff(const std::filesystem::path& path);
ImportedModel readStl(const std::filesystem::path& path);

/// Every other format through Assimp (triangulated, node transforms applied, points and lines
/// dropped, no normals generated), read by the `llum-import` program in a child process
/// (ImportChild.cpp): a crash or an endless loop of Assimp's is an error naming the file.
/// Throws ParseError naming the file.
ImportedModel readWithAssimp(const std::filesystem::path& path);

/// The importer program readWithAssimp runs (llum-import: LLUM_IMPORTER if set, else beside the
/// running program, else where `cmake --install` puts it, else this build's own), or an empty
/// path where there is none. In a source of its own (ImporterPath.cpp): the build's folder is
/// compiled into it, and into nothing else.
std::filesystem::path importerProgram();

/// The same read in this process (AssimpReader.cpp): what `llum-import` runs.
ImportedModel readWithAssimpInProcess(const std::filesystem::path& path);

/// What `llum-import` sends back on its standard output: a version tag, then 'M' and the
/// model, or 'E' and the message of the error.
std::string importAnswer(const std::filesystem::path& path);

/// `text` on one line (a reader's message may span several).
std::string oneLine(std::string text);

} // namespace llum::io
