// The page's stand-in for src/io's Assimp readers (AssimpReader.cpp, ImportChild.cpp): a page
// has no child processes and Debian has no Assimp for emscripten, so PLY, OFF and STL go to
// llum's own readers (natively the tests hold them to Assimp's result), and any other format
// (glTF, 3DS, ...) is an error that says what the page reads.

#include "Readers.h"
#include "llum/core/Error.h"

#include <algorithm>
#include <cctype>

namespace llum::io {

ImportedModel readWithAssimp(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".ply")
        return readPly(path);
    if (ext == ".off")
        return readOff(path);
    if (ext == ".stl")
        return readStl(path);
    throw ParseError(path.string() + ": the page reads OBJ, PLY, OFF and STL models (" +
                     (ext.empty() ? std::string("a file without an extension") : ext) +
                     " needs Assimp, which llum's command line has and the page has not)");
}

ImportedModel readWithAssimpInProcess(const std::filesystem::path& path) {
    return readWithAssimp(path);
}

} // namespace llum::io
