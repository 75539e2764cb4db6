// llum's own STL reader (the page's; natively Assimp reads STL, and the reader tests hold the
// two to the same result): ASCII (one or more solids) and binary. Each corner gets its
// facet's normal, as Assimp gives it: the file's normals (`--normals file` draws the facets
// flat). They do not stop smoothing: `--normals vertex` welds by position (SPEC §3), so a
// smoothed STL is smooth across its facets. Corners equal bit for bit are one vertex.

#include "ReaderSupport.h"
#include "Readers.h"
#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

namespace llum::io {

namespace {

constexpr std::size_t HEADER_BYTES = 84, FACET_BYTES = 50;

bool sameWord(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == y;
           });
}

float floatAt(std::string_view bytes, std::size_t at) {
    float f; // STL is little-endian, as every machine llum runs on
    std::memcpy(&f, bytes.data() + at, 4);
    return f;
}

ImportedModel readBinary(const std::filesystem::path& path, std::string_view bytes) {
    const std::string name = path.string();
    if (bytes.size() < HEADER_BYTES)
        throw ParseError(name + ": " + std::to_string(bytes.size()) +
                         " bytes: too short for a binary STL (84 bytes of header and count) "
                         "and not an ASCII STL (no 'solid')");
    std::uint32_t count;
    std::memcpy(&count, bytes.data() + 80, 4);
    checkCount(path, "triangles", count, FACET_BYTES, bytes.size() - HEADER_BYTES);
    SourceMesh source;
    source.positions.reserve(std::size_t(count) * 3);
    source.normals.reserve(std::size_t(count) * 3);
    for (std::uint32_t f = 0; f < count; ++f) {
        const std::size_t at = HEADER_BYTES + std::size_t(f) * FACET_BYTES;
        const glm::vec3 normal(floatAt(bytes, at), floatAt(bytes, at + 4), floatAt(bytes, at + 8));
        for (int c = 0; c < 3; ++c) {
            const std::size_t v = at + 12 + std::size_t(c) * 12;
            const glm::vec3 p(floatAt(bytes, v), floatAt(bytes, v + 4), floatAt(bytes, v + 8));
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                throw ParseError(name + ": byte " + std::to_string(v) + ": triangle " +
                                 std::to_string(f) +
                                 " has a coordinate that is not a finite number");
            source.triangles.push_back(static_cast<std::uint32_t>(source.positions.size()));
            source.positions.push_back(p);
            source.normals.push_back(normal);
        }
    }
    ImportedModel model = joinCorners(path, source);
    const std::string_view header = bytes.substr(0, 80);
    if (header.find("COLOR=") != std::string_view::npos)
        model.notes.push_back(name + ": its facet colours are not used");
    return model;
}

class AsciiStl {
  public:
    AsciiStl(const std::filesystem::path& path, std::string_view text)
        : path_(path), in_(path, text, false) {}

    ImportedModel parse() {
        if (!sameWord(in_.word(), "solid"))
            in_.fail("not an ASCII STL: it does not start with 'solid'");
        in_.skipLine(); // the solid's name
        for (;;) {
            const std::string_view w = in_.word();
            if (w.empty())
                in_.fail("the file ends inside a solid (no 'endsolid': truncated)");
            if (sameWord(w, "endsolid")) {
                in_.skipLine();
                if (in_.atEnd())
                    break;
                if (!sameWord(in_.word(), "solid"))
                    in_.fail("'solid' or the end of the file expected after 'endsolid'");
                in_.skipLine();
            } else if (sameWord(w, "facet")) {
                readFacet();
            } else {
                in_.fail("'facet' or 'endsolid' expected, not '" + std::string(w) + "'");
            }
        }
        return joinCorners(path_, source_);
    }

  private:
    void expect(std::string_view keyword) {
        const std::string_view w = in_.word();
        if (!sameWord(w, keyword))
            in_.fail("'" + std::string(keyword) + "' expected, not '" + std::string(w) + "'");
    }

    void readFacet() {
        const std::string where = "triangle " + std::to_string(facets_);
        expect("normal");
        glm::vec3 normal;
        for (int k = 0; k < 3; ++k)
            normal[k] = in_.number(where + ", its normal");
        expect("outer");
        expect("loop");
        for (int c = 0; c < 3; ++c) {
            const std::string_view w = in_.word();
            if (!sameWord(w, "vertex"))
                in_.fail(where + " has " + std::to_string(c) +
                         " vertices: a facet has 3 ('vertex' expected, not '" + std::string(w) +
                         "')");
            glm::vec3 p;
            for (int k = 0; k < 3; ++k)
                p[k] = in_.number(where);
            source_.triangles.push_back(static_cast<std::uint32_t>(source_.positions.size()));
            source_.positions.push_back(p);
            source_.normals.push_back(normal);
        }
        const std::string_view w = in_.word();
        if (!sameWord(w, "endloop"))
            in_.fail(where + " has more than 3 vertices or no 'endloop' ('" + std::string(w) +
                     "')");
        expect("endfacet");
        if (++facets_ > MAX_ELEMENTS)
            in_.fail("more than " + std::to_string(MAX_ELEMENTS) +
                     " triangles, more than llum reads");
    }

    const std::filesystem::path& path_;
    TextCursor in_;
    SourceMesh source_;
    std::uint64_t facets_ = 0;
};

} // namespace

ImportedModel readStl(const std::filesystem::path& path) {
    const std::string bytes = readWholeFile(path);
    // Binary files may start with "solid" too: a size that is exactly a binary STL's says so.
    std::size_t start = 0;
    while (start < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[start])))
        ++start;
    const bool saysSolid = sameWord(std::string_view(bytes).substr(start, 5), "solid");
    bool binarySize = false;
    if (bytes.size() >= HEADER_BYTES) {
        std::uint32_t count;
        std::memcpy(&count, bytes.data() + 80, 4);
        binarySize = HEADER_BYTES + std::uint64_t(count) * FACET_BYTES == bytes.size();
    }
    if (saysSolid && !binarySize)
        return AsciiStl(path, bytes).parse();
    return readBinary(path, bytes);
}

} // namespace llum::io
