#pragma once

// Private to src/io: checks the element counts a model file's header declares against what
// the file can hold, before a reader allocates for them (a "billion triangles" header on a
// tiny body made Assimp's PLY and OFF readers allocate 11 GB and run for minutes).

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace llum::io {

/// The most vertices or triangles llum reads from one file.
inline constexpr std::uint64_t MAX_ELEMENTS = 200'000'000;

/// For PLY and OFF text (recognised by their first bytes): throws ParseError naming the file
/// if a declared count exceeds MAX_ELEMENTS or cannot fit in the `fileSize` bytes of the file
/// (each element needs at least a few bytes). `head` is the start of the file (its header).
/// Other formats pass unchecked.
void checkDeclaredCounts(const std::filesystem::path& path, std::string_view head,
                         std::uint64_t fileSize);

} // namespace llum::io
