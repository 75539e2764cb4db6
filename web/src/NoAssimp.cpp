// The page's stand-in for src/io's Assimp readers (AssimpReader.cpp, ImportChild.cpp): a page
// has no child processes and Debian has no Assimp for emscripten, so llum's own OBJ reader is
// the only one; any other format is an error that says so.

#include "Readers.h"
#include "llum/Error.h"

namespace llum::io {

ImportedModel readWithAssimp(const std::filesystem::path& path) {
    throw ParseError(path.string() + ": the page reads OBJ models only (" +
                     path.extension().string() +
                     " needs Assimp, which llum's command line has and the page has not)");
}

ImportedModel readWithAssimpInProcess(const std::filesystem::path& path) {
    return readWithAssimp(path);
}

} // namespace llum::io
