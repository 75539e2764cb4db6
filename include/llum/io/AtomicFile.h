#pragma once

#include <cstddef>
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

/// Writes all `size` bytes to the descriptor (a file, a pipe), again after a signal and after
/// a short write; blocks while a pipe is full. Returns 0, or the errno that stopped it (EPIPE:
/// the reader has gone).
int writeAll(int fd, const void* data, std::size_t size);
inline int writeAll(int fd, std::string_view bytes) {
    return writeAll(fd, bytes.data(), bytes.size());
}

} // namespace llum
