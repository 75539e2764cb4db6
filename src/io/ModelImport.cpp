#include "llum/ModelImport.h"

#include "Readers.h"
#include "llum/Error.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace llum {

namespace io {

std::string oneLine(std::string text) {
    std::replace_if(
        text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    while (!text.empty() && (text.back() == ' ' || text.back() == '.'))
        text.pop_back();
    return text;
}

} // namespace io

ImportedModel importModel(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw IoError(name + ": cannot open: it is a directory, not a model file");
    // Open it here so that a missing or unreadable file says so, whatever the reader.
    if (!std::ifstream(path, std::ios::binary))
        throw IoError(name + ": cannot open: " + std::strerror(errno));

    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    ImportedModel model = ext == ".obj" ? io::readObj(path) : io::readWithAssimp(path);
    model.mesh.validate(name);
    return model;
}

} // namespace llum
