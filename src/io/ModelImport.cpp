#include "llum/io/ModelImport.h"

#include "DeclaredCounts.h"
#include "Readers.h"
#include "llum/core/Error.h"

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
    // A FIFO or a device (/dev/zero, /dev/stdin) would make opening or reading block or never
    // end: look before opening.
    const auto status = std::filesystem::status(path, ec);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
        throw IoError(name + ": cannot read: not a regular file");
    // Open it here so that a missing or unreadable file says so, whatever the reader.
    std::ifstream file(path, std::ios::binary);
    if (!file)
        throw IoError(name + ": cannot open: " + std::strerror(errno));
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    if (ec)
        throw IoError(name + ": cannot read: " + ec.message());
    if (size > MAX_MODEL_FILE_BYTES)
        throw IoError(name + ": the file has " + std::to_string(size) +
                      " bytes, more than llum reads (" + std::to_string(MAX_MODEL_FILE_BYTES) +
                      ")");
    std::string head(4096, '\0');
    file.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(file.gcount()));
    io::checkDeclaredCounts(path, head, size);

    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    ImportedModel model = ext == ".obj" ? io::readObj(path) : io::readWithAssimp(path);
    model.mesh.validate(name);
    return model;
}

} // namespace llum
