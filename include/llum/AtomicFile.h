#pragma once

#include <filesystem>
#include <string_view>

namespace llum {

/// Writes `bytes` to a temporary file beside `path`, then renames it onto `path`: the file
/// appears whole or not at all, and an existing file is kept when anything fails.
/// Throws IoError naming the path.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

} // namespace llum
