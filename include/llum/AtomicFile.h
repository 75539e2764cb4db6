#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace llum {

/// Writes `bytes` to a temporary file beside `path`, then renames it onto `path`: the file
/// appears whole or not at all, and an existing file is kept when anything fails.
/// Throws IoError naming the path.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

/// The file's bytes, or nothing when it cannot be read: what a child process left in a file
/// it was given (its error, its answer), where a file it never wrote means it said nothing.
std::string readWholeFile(const std::filesystem::path& path);

} // namespace llum
