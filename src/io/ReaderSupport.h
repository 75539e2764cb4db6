#pragma once

// Private to src/io: what llum's PLY, OFF and STL readers share. They read the file whole,
// check each declared count against the bytes left before allocating for it, and hand their
// vertices and triangles to joinCorners, which builds the ImportedModel the way
// AssimpReader.cpp builds it from Assimp's unindexed meshes, so that both give the same mesh.

#include "DeclaredCounts.h"
#include "llum/io/ModelImport.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace llum::io {

/// What a vertex carries that llum uses: position, normal and colour, bit for bit (zeros
/// where absent): the key of the exact joins (joinCorners, AssimpReader.cpp's).
using VertexKey = std::array<std::uint32_t, 9>;

struct VertexKeyHash {
    std::size_t operator()(const VertexKey& k) const {
        std::uint64_t h = 0xcbf29ce484222325ull; // FNV-1a over the nine words
        for (std::uint32_t w : k)
            h = (h ^ w) * 0x100000001b3ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

inline std::uint32_t bitsOf(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

/// A model as a reader found it: per-vertex arrays (normals and colours empty when the file
/// has none) and three indices a triangle, polygons already fanned.
struct SourceMesh {
    std::vector<glm::vec3> positions, normals, colours;
    std::vector<std::uint32_t> triangles;
};

/// One vertex per distinct (position, normal, colour), bit for bit, in the order of the
/// source's vertices (all of them, used or not, as Assimp's loaders keep them and
/// AssimpReader.cpp's join numbers them); colours become kd and ka (SPEC §3), the default
/// material elsewhere. Throws ParseError naming `path` for a coordinate, normal or colour that is
/// not finite, an index out of range, or no triangles.
ImportedModel joinCorners(const std::filesystem::path& path, const SourceMesh& source);

/// Throws ParseError "path: the header declares COUNT WHAT, but ..." when `count` elements
/// of at least `minBytes` each cannot fit in the `bytesLeft` bytes left of the file, or
/// exceed MAX_ELEMENTS: checked before anything is allocated for them.
void checkCount(const std::filesystem::path& path, std::string_view what, std::uint64_t count,
                std::uint64_t minBytes, std::uint64_t bytesLeft);

/// Words of a text file, with the line each is on, for error messages. `#` starts a comment
/// to the end of the line when `hashComments`.
class TextCursor {
  public:
    /// `firstLine`: the number of the text's first line in its file.
    TextCursor(const std::filesystem::path& path, std::string_view text, bool hashComments,
               std::size_t firstLine = 1);

    /// The next word on any line; empty at the end of the text.
    std::string_view word();
    /// The next word if it is on the current line; empty at its end (the line is not left).
    std::string_view wordOnLine();
    /// Skips the rest of the current line; true if anything but blanks and comments was there.
    bool skipLine();
    bool atEnd();
    std::size_t line() const { return line_; }
    std::size_t offset() const { return pos_; }

    float number(std::string_view what);        ///< a finite float (word()), else ParseError
    std::uint64_t count(std::string_view what); ///< a non-negative integer (word())
    std::int64_t integer(std::string_view what);
    float toNumber(std::string_view word, std::string_view what) const;
    std::int64_t toInteger(std::string_view word, std::string_view what) const;
    /// ParseError "path:LINE: message" (the current line, or `line`).
    [[noreturn]] void fail(const std::string& message) const { failAt(line_, message); }
    [[noreturn]] void failAt(std::size_t line, const std::string& message) const;
    /// "where: the file ends inside it (truncated)" or "where: " + `early`, at the current
    /// line, for a value missing from a line.
    [[noreturn]] void failMissing(const std::string& where, const std::string& early);

  private:
    void skipBlanks(bool acrossLines);
    const std::filesystem::path& path_;
    std::string_view text_;
    bool hashComments_;
    std::size_t pos_ = 0, line_ = 1;
};

/// True if all of [first, last) is a float in std::from_chars's grammar (ObjReader.cpp's
/// numbers; ReaderSupport.cpp says why not from_chars itself).
bool isFloatText(const char* first, const char* last);

/// True if all of `text` is a float (isFloatText, or the same after a '+'); `out` gets its
/// value, as strtof reads it (correctly rounded).
bool parseFloat(std::string_view text, float& out);

/// True if all of `text` is a decimal integer (an optional sign, digits) that fits `out`.
bool parseInteger(std::string_view text, std::int64_t& out);

} // namespace llum::io
