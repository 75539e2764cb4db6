// llum's own OFF reader (the page's; natively Assimp reads OFF, and the reader tests hold the
// two to the same result): OFF, and its COFF (vertex colours), NOFF (vertex normals) and
// CNOFF variants; `#` comments; polygons fanned. One vertex and one face a line, as Geomview
// writes them: what a line has past what llum reads (a face's colour) is named in a note.

#include "ReaderSupport.h"
#include "Readers.h"
#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"

namespace llum::io {

namespace {

bool isIntegerText(std::string_view w) {
    return !w.empty() && w.find_first_not_of("+-0123456789") == std::string_view::npos;
}

class OffParser {
  public:
    OffParser(const std::filesystem::path& path, std::string_view text)
        : path_(path), name_(path.string()), text_(text), in_(path, text, true) {}

    ImportedModel parse() {
        const std::string_view keyword = in_.word();
        if (keyword.empty())
            in_.fail("not an OFF file (empty)");
        if (keyword != "OFF" && keyword != "COFF" && keyword != "NOFF" && keyword != "CNOFF")
            in_.fail("not an OFF file llum reads: the first word is '" + std::string(keyword) +
                     "' (OFF, COFF, NOFF or CNOFF)");
        colours_ = keyword.front() == 'C';
        normals_ = keyword.find('N') != std::string_view::npos;
        const std::uint64_t vertices = in_.count("the vertex count");
        const std::uint64_t faces = in_.count("the face count");
        in_.wordOnLine(); // the edge count, which OFF readers ignore
        const std::size_t countsLine = in_.line();
        if (in_.skipLine())
            in_.failAt(countsLine, "the counts line has more than three numbers");
        const std::uint64_t left = text_.size() - in_.offset();
        // "x y z" and a line end are at least 6 bytes, a face line at least 2 ("n" and a
        // line end: one that says too few vertices is reported as such).
        checkCount(path_, "vertices", vertices, 6, left);
        checkCount(path_, "faces", faces, 2, left - vertices * 6);
        readVertices(vertices);
        readFaces(faces, vertices);
        ImportedModel model = joinCorners(path_, source_);
        model.notes = std::move(notes_);
        return model;
    }

  private:
    float value(const std::string& where) {
        const std::string_view w = in_.wordOnLine();
        if (w.empty())
            in_.failMissing(where, "the line ends early");
        return in_.toNumber(w, where);
    }

    void readVertices(std::uint64_t count) {
        source_.positions.resize(count);
        if (normals_)
            source_.normals.resize(count);
        if (colours_)
            source_.colours.resize(count);
        for (std::uint64_t i = 0; i < count; ++i) {
            in_.atEnd(); // to the next line with anything on it
            const std::string where = "vertex " + std::to_string(i);
            glm::vec3& p = source_.positions[i];
            for (int k = 0; k < 3; ++k)
                p[k] = value(where);
            if (normals_)
                for (int k = 0; k < 3; ++k)
                    source_.normals[i][k] = value(where + ", its normal");
            if (colours_)
                readColour(source_.colours[i], where);
            if (in_.skipLine())
                note(name_ + ": its vertex lines have more numbers than llum reads; the rest "
                             "is not used");
        }
    }

    // COFF's colour: r g b [a], integers 0-255 or numbers 0-1 (Geomview's convention, told
    // apart by the words: three integers are 0-255).
    void readColour(glm::vec3& c, const std::string& where) {
        std::string_view words[3];
        for (int k = 0; k < 3; ++k) {
            words[k] = in_.wordOnLine();
            if (words[k].empty())
                in_.fail(where + ": the colour has fewer than three numbers");
        }
        const bool bytes =
            isIntegerText(words[0]) && isIntegerText(words[1]) && isIntegerText(words[2]);
        for (int k = 0; k < 3; ++k)
            c[k] = bytes ? float(in_.toInteger(words[k], where + ", its colour")) / 255.0f
                         : in_.toNumber(words[k], where + ", its colour");
        in_.wordOnLine(); // alpha, which llum does not use
    }

    void readFaces(std::uint64_t count, std::uint64_t vertices) {
        std::vector<std::uint32_t> corners;
        for (std::uint64_t i = 0; i < count; ++i) {
            if (in_.atEnd())
                in_.fail("the file ends before face " + std::to_string(i) + " of " +
                         std::to_string(count) + " (truncated)");
            const std::string where = "face " + std::to_string(i);
            const std::int64_t n = in_.integer(where);
            if (n < 3)
                in_.fail(where + " has " + std::to_string(n) +
                         " vertices: a face needs at least 3");
            if (std::uint64_t(n) > (text_.size() - in_.offset()) / 2)
                in_.fail(where + " declares " + std::to_string(n) +
                         " vertices, more than the rest of the file holds");
            corners.clear();
            for (std::int64_t c = 0; c < n; ++c) {
                const std::string_view w = in_.wordOnLine();
                if (w.empty())
                    in_.fail(where + " has fewer than the " + std::to_string(n) +
                             " vertices it declares");
                const std::int64_t v = in_.toInteger(w, where);
                if (v < 0 || std::uint64_t(v) >= vertices)
                    in_.fail(where + " refers to vertex " + std::to_string(v) + ", of " +
                             std::to_string(vertices) + " (0 to " +
                             std::to_string(std::int64_t(vertices) - 1) + ")");
                corners.push_back(static_cast<std::uint32_t>(v));
            }
            if (in_.skipLine())
                note(name_ + ": its face colours are not used");
            if (source_.triangles.size() / 3 + std::uint64_t(n - 2) > MAX_ELEMENTS)
                in_.fail("more than " + std::to_string(MAX_ELEMENTS) +
                         " triangles, more than llum reads");
            for (std::size_t c = 1; c + 1 < corners.size(); ++c)
                source_.triangles.insert(source_.triangles.end(),
                                         {corners[0], corners[c], corners[c + 1]});
        }
    }

    void note(const std::string& text) {
        for (const std::string& n : notes_)
            if (n == text)
                return;
        notes_.push_back(text);
    }

    const std::filesystem::path& path_;
    std::string name_;
    std::string_view text_;
    TextCursor in_;
    bool colours_ = false, normals_ = false;
    SourceMesh source_;
    std::vector<std::string> notes_;
};

} // namespace

ImportedModel readOff(const std::filesystem::path& path) {
    const std::string text = readWholeFile(path);
    return OffParser(path, text).parse();
}

} // namespace llum::io
