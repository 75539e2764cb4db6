// llum's own PLY reader (the page's; natively Assimp reads PLY, and PlyReaderTest holds the
// two to the same result): ascii, binary_little_endian and binary_big_endian; the vertex
// element's x y z, nx ny nz and red green blue; the face element's vertex_indices, fanned.
// Every other element and property is skipped by its declared type, and named in a note.

#include "ReaderSupport.h"
#include "Readers.h"
#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"

#include <cmath>
#include <cstring>
#include <optional>

namespace llum::io {

namespace {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Type> typeNamed(std::string_view name) {
    struct Named {
        const char* name;
        Type type;
    };
    static constexpr Named TYPES[] = {
        {"char", Type::Int8},      {"int8", Type::Int8},       {"uchar", Type::UInt8},
        {"uint8", Type::UInt8},    {"short", Type::Int16},     {"int16", Type::Int16},
        {"ushort", Type::UInt16},  {"uint16", Type::UInt16},   {"int", Type::Int32},
        {"int32", Type::Int32},    {"uint", Type::UInt32},     {"uint32", Type::UInt32},
        {"float", Type::Float32},  {"float32", Type::Float32}, {"double", Type::Float64},
        {"float64", Type::Float64}};
    for (const Named& t : TYPES)
        if (name == t.name)
            return t.type;
    return std::nullopt;
}

std::size_t sizeOf(Type t) {
    switch (t) {
    case Type::Int8:
    case Type::UInt8:
        return 1;
    case Type::Int16:
    case Type::UInt16:
        return 2;
    case Type::Float64:
        return 8;
    default:
        return 4;
    }
}

bool isInteger(Type t) {
    return t != Type::Float32 && t != Type::Float64;
}

// A colour of an integer type is a fraction of the type's largest value (uchar: /255).
float colourScale(Type t) {
    switch (t) {
    case Type::Int8:
        return 127.0f;
    case Type::UInt8:
        return 255.0f;
    case Type::Int16:
        return 32767.0f;
    case Type::UInt16:
        return 65535.0f;
    case Type::Int32:
        return 2147483647.0f;
    case Type::UInt32:
        return 4294967295.0f;
    default:
        return 1.0f;
    }
}

struct Property {
    std::string name;
    Type type = Type::Float32; ///< a list's items
    bool isList = false;
    Type countType = Type::UInt8;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
};

enum class Format { Ascii, LittleEndian, BigEndian };

// One value of the body after another, from text or from bytes.
class Body {
  public:
    Body(const std::filesystem::path& path, std::string_view text, std::size_t start,
         std::size_t firstLine, Format f)
        : path_(path), bytes_(text), start_(start), pos_(start), format_(f),
          text_(path, text.substr(start), false, firstLine) {}

    /// Text: a row starts on the next line that has anything.
    void beginRow() {
        if (format_ == Format::Ascii)
            text_.atEnd();
    }

    // The value as a double (exact for every PLY type but float64, which llum reads as float).
    double value(Type t, const char* element, std::uint64_t index) {
        if (format_ == Format::Ascii) {
            const std::string_view w = text_.wordOnLine();
            std::int64_t i = 0;
            float f = 0;
            if (isInteger(t) ? parseInteger(w, i) : parseFloat(w, f) && std::isfinite(f))
                return isInteger(t) ? double(i) : double(f);
            // The message, built only for an error: what is missing or wrong, and where.
            const std::string where = std::string(element) + " " + std::to_string(index);
            if (w.empty())
                text_.failMissing(where, "fewer numbers than the header declares");
            return isInteger(t) ? double(text_.toInteger(w, where))
                                : double(text_.toNumber(w, where));
        }
        const std::size_t n = sizeOf(t);
        if (bytes_.size() - pos_ < n)
            throw ParseError(path_.string() + ": byte " + std::to_string(pos_) +
                             ": the file ends inside " + element + " " + std::to_string(index) +
                             " (truncated)");
        unsigned char b[8];
        std::memcpy(b, bytes_.data() + pos_, n);
        pos_ += n;
        if (format_ == Format::BigEndian)
            for (std::size_t k = 0; k < n / 2; ++k)
                std::swap(b[k], b[n - 1 - k]);
        switch (t) {
        case Type::Int8:
            return double(static_cast<std::int8_t>(b[0]));
        case Type::UInt8:
            return double(b[0]);
        case Type::Int16: {
            std::int16_t v;
            std::memcpy(&v, b, 2);
            return v;
        }
        case Type::UInt16: {
            std::uint16_t v;
            std::memcpy(&v, b, 2);
            return v;
        }
        case Type::Int32: {
            std::int32_t v;
            std::memcpy(&v, b, 4);
            return v;
        }
        case Type::UInt32: {
            std::uint32_t v;
            std::memcpy(&v, b, 4);
            return v;
        }
        case Type::Float32: {
            float v;
            std::memcpy(&v, b, 4);
            return v;
        }
        case Type::Float64: {
            double v;
            std::memcpy(&v, b, 8);
            return v;
        }
        }
        return 0;
    }

    std::uint64_t bytesLeft() const {
        return format_ == Format::Ascii ? bytes_.size() - start_ - text_.offset()
                                        : bytes_.size() - pos_;
    }

    /// "path:LINE: " for text, "path: byte N: " for binary (here, or at `at`).
    [[noreturn]] void fail(const std::string& message) const { failAt(pos_, message); }
    [[noreturn]] void failAt(std::size_t at, const std::string& message) const {
        if (format_ == Format::Ascii)
            text_.fail(message);
        throw ParseError(path_.string() + ": byte " + std::to_string(at) + ": " + message);
    }
    std::size_t position() const { return pos_; }

    /// Text: the rest of a row must be empty (a row with more numbers than declared).
    void endRow(const char* element, std::uint64_t index) {
        if (format_ != Format::Ascii)
            return;
        const std::size_t line = text_.line();
        if (text_.skipLine())
            text_.failAt(line, std::string(element) + " " + std::to_string(index) +
                                   " has more numbers than the header declares");
    }

    bool atEnd() { return format_ == Format::Ascii ? text_.atEnd() : pos_ == bytes_.size(); }

  private:
    const std::filesystem::path& path_;
    std::string_view bytes_;
    std::size_t start_, pos_;
    Format format_;
    TextCursor text_;
};

bool isTexcoord(const std::string& n) {
    for (const char* t : {"s", "t", "u", "v", "texture_u", "texture_v", "texture_s", "texture_t"})
        if (n == t)
            return true;
    return false;
}

int colourChannel(const std::string& n) {
    if (n == "red" || n == "r" || n == "diffuse_red")
        return 0;
    if (n == "green" || n == "g" || n == "diffuse_green")
        return 1;
    if (n == "blue" || n == "b" || n == "diffuse_blue")
        return 2;
    return -1;
}

class PlyParser {
  public:
    PlyParser(const std::filesystem::path& path, std::string_view text)
        : path_(path), name_(path.string()), text_(text) {}

    ImportedModel parse() {
        const std::size_t bodyStart = readHeader();
        Body body(path_, text_, bodyStart, headerLines_ + 1, format_);
        checkCounts(body.bytesLeft());
        for (const Element& e : elements_) {
            if (e.name == "vertex")
                readVertices(e, body);
            else if (e.name == "face")
                readFaces(e, body);
            else
                skip(e, body);
        }
        ImportedModel model = joinCorners(path_, source_);
        model.notes = std::move(notes_);
        return model;
    }

  private:
    [[noreturn]] void headerError(std::size_t line, const std::string& message) const {
        throw ParseError(name_ + ":" + std::to_string(line) + ": " + message);
    }

    // The header's lines up to end_header; returns the offset of the body's first byte.
    std::size_t readHeader() {
        std::size_t pos = 0, line = 0;
        bool sawFormat = false;
        for (;;) {
            const std::size_t end = text_.find('\n', pos);
            ++line;
            if (end == std::string_view::npos)
                headerError(line, line == 1 ? std::string("not a PLY file (empty)")
                                            : "the header has no end_header line (truncated)");
            std::string_view row = text_.substr(pos, end - pos);
            if (!row.empty() && row.back() == '\r')
                row.remove_suffix(1);
            pos = end + 1;
            TextCursor words(path_, row, false);
            const std::string_view keyword = words.word();
            if (line == 1) {
                if (keyword != "ply" || !words.word().empty())
                    headerError(line, "not a PLY file (the first line is not 'ply')");
            } else if (keyword == "format") {
                const std::string_view f = words.word();
                if (f == "ascii")
                    format_ = Format::Ascii;
                else if (f == "binary_little_endian")
                    format_ = Format::LittleEndian;
                else if (f == "binary_big_endian")
                    format_ = Format::BigEndian;
                else
                    headerError(line, "unknown format '" + std::string(f) + "'");
                sawFormat = true;
            } else if (keyword == "element") {
                Element e;
                e.name = std::string(words.word());
                const std::string_view count = words.word();
                e.count = parseCount(count, line);
                if (e.name.empty())
                    headerError(line, "an element without a name");
                elements_.push_back(std::move(e));
            } else if (keyword == "property") {
                if (elements_.empty())
                    headerError(line, "a property before any element");
                Property p;
                std::string_view type = words.word();
                if (type == "list") {
                    p.isList = true;
                    p.countType = typeOf(words.word(), line);
                    if (!isInteger(p.countType))
                        headerError(line, "a list's count must be of an integer type");
                    type = words.word();
                }
                p.type = typeOf(type, line);
                p.name = std::string(words.word());
                if (p.name.empty())
                    headerError(line, "a property without a name");
                elements_.back().properties.push_back(std::move(p));
            } else if (keyword == "end_header") {
                if (!sawFormat)
                    headerError(line, "the header has no format line");
                headerLines_ = line;
                return pos;
            } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
                // Blender 2.47 wrote its name on a line of its own (assimp-testmodels'
                // Wuson.ply); Assimp reads past such lines, and so does llum, saying so.
                note(name_ + ":" + std::to_string(line) + ": a header line PLY does not have ('" +
                     std::string(row.substr(0, 40)) + "'), not used");
            }
        }
    }

    std::uint64_t parseCount(std::string_view word, std::size_t line) const {
        std::uint64_t n = 0;
        if (word.empty())
            headerError(line, "an element count must be a non-negative integer");
        for (char c : word) {
            if (c < '0' || c > '9')
                headerError(line, "an element count must be a non-negative integer");
            if (n > (UINT64_MAX - 9) / 10)
                headerError(line, "an element count too large to read");
            n = n * 10 + std::uint64_t(c - '0');
        }
        return n;
    }

    Type typeOf(std::string_view word, std::size_t line) const {
        const std::optional<Type> t = typeNamed(word);
        if (!t)
            headerError(line, "unknown property type '" + std::string(word) + "'");
        return *t;
    }

    // Before anything is allocated: each element's rows need at least their fixed-size
    // values (binary) or a digit and a separator a value (text).
    void checkCounts(std::uint64_t bytesLeft) {
        for (const Element& e : elements_) {
            std::uint64_t minBytes = 0;
            for (const Property& p : e.properties)
                minBytes += format_ == Format::Ascii ? 2 : sizeOf(p.isList ? p.countType : p.type);
            checkCount(path_, e.name + " elements", e.count, minBytes, bytesLeft);
            bytesLeft -= e.count * minBytes;
        }
    }

    void note(const std::string& text) {
        for (const std::string& n : notes_)
            if (n == text)
                return;
        notes_.push_back(text);
    }

    void readVertices(const Element& e, Body& body) {
        if (sawVertices_)
            throw ParseError(name_ + ": the header declares two vertex elements");
        sawVertices_ = true;
        vertexCount_ = e.count;
        int xyz[3] = {-1, -1, -1}, normal[3] = {-1, -1, -1}, colour[3] = {-1, -1, -1};
        const char* names[3][3] = {{"x", "y", "z"}, {"nx", "ny", "nz"}, {"red", "green", "blue"}};
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
            const Property& p = e.properties[k];
            bool used = false;
            for (int axis = 0; axis < 3; ++axis) {
                if (p.name == names[0][axis])
                    xyz[axis] = int(k), used = true;
                if (p.name == names[1][axis])
                    normal[axis] = int(k), used = true;
            }
            if (const int c = colourChannel(p.name); c >= 0)
                colour[c] = int(k), used = true;
            if (used && p.isList)
                throw ParseError(name_ + ": vertex property " + p.name +
                                 " is a list: it must be one number");
            if (!used)
                note(isTexcoord(p.name)
                         ? name_ + ": its texture coordinates are not used"
                         : name_ + ": its vertex property " + p.name + " is not used");
        }
        for (int axis = 0; axis < 3; ++axis)
            if (xyz[axis] < 0)
                throw ParseError(name_ + ": the vertex element has no " + names[0][axis]);
        const auto all = [](const int* k) { return k[0] >= 0 && k[1] >= 0 && k[2] >= 0; };
        const auto any = [](const int* k) { return k[0] >= 0 || k[1] >= 0 || k[2] >= 0; };
        if (any(normal) && !all(normal))
            throw ParseError(name_ + ": the vertex element has some of nx, ny, nz, not all");
        if (any(colour) && !all(colour))
            throw ParseError(name_ + ": the vertex element has some of red, green, blue, not all");
        const bool hasNormals = all(normal), hasColours = all(colour);
        source_.positions.resize(e.count);
        if (hasNormals)
            source_.normals.resize(e.count);
        if (hasColours)
            source_.colours.resize(e.count);
        std::vector<double> row(e.properties.size());
        for (std::uint64_t i = 0; i < e.count; ++i) {
            body.beginRow();
            const std::size_t rowStart = body.position();
            for (std::size_t k = 0; k < e.properties.size(); ++k) {
                const Property& p = e.properties[k];
                if (p.isList)
                    skipList(p, body, "vertex", i);
                else
                    row[k] = body.value(p.type, "vertex", i);
            }
            glm::vec3& v = source_.positions[i];
            v = glm::vec3(float(row[xyz[0]]), float(row[xyz[1]]), float(row[xyz[2]]));
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
                body.failAt(rowStart, "vertex " + std::to_string(i) +
                                          " has a coordinate that is not a finite number");
            body.endRow("vertex", i);
            if (hasNormals)
                source_.normals[i] =
                    glm::vec3(float(row[normal[0]]), float(row[normal[1]]), float(row[normal[2]]));
            if (hasColours)
                for (int c = 0; c < 3; ++c) {
                    const Type t = e.properties[colour[c]].type;
                    source_.colours[i][c] = float(row[colour[c]]) / colourScale(t);
                }
        }
    }

    void readFaces(const Element& e, Body& body) {
        int indices = -1;
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
            const Property& p = e.properties[k];
            if ((p.name == "vertex_indices" || p.name == "vertex_index") && indices < 0) {
                if (!p.isList || !isInteger(p.type))
                    throw ParseError(name_ + ": the face property " + p.name +
                                     " must be a list of integers");
                indices = int(k);
            } else {
                note(name_ + ": its face property " + p.name + " is not used");
            }
        }
        if (indices < 0)
            throw ParseError(name_ + ": the face element has no vertex_indices list");
        if (!sawVertices_)
            throw ParseError(name_ + ": the face element comes before any vertex element");
        std::vector<std::uint32_t> corners;
        for (std::uint64_t i = 0; i < e.count; ++i) {
            body.beginRow();
            for (std::size_t k = 0; k < e.properties.size(); ++k) {
                const Property& p = e.properties[k];
                if (int(k) != indices) {
                    if (p.isList)
                        skipList(p, body, "face", i);
                    else
                        body.value(p.type, "face", i);
                    continue;
                }
                const std::uint64_t n = listSize(p, body, "face", i);
                if (n < 3)
                    body.fail("face " + std::to_string(i) + " has " + std::to_string(n) +
                              " vertices: a face needs at least 3");
                corners.clear();
                for (std::uint64_t c = 0; c < n; ++c) {
                    const double v = body.value(p.type, "face", i);
                    if (v < 0 || v >= double(vertexCount_))
                        body.fail("face " + std::to_string(i) + " refers to vertex " +
                                  std::to_string(std::int64_t(v)) + ", of " +
                                  std::to_string(vertexCount_) + " (0 to " +
                                  std::to_string(std::int64_t(vertexCount_) - 1) + ")");
                    corners.push_back(static_cast<std::uint32_t>(v));
                }
                if (source_.triangles.size() / 3 + (n - 2) > MAX_ELEMENTS)
                    body.fail("more than " + std::to_string(MAX_ELEMENTS) +
                              " triangles, more than llum reads");
                for (std::uint64_t c = 1; c + 1 < n; ++c)
                    source_.triangles.insert(source_.triangles.end(),
                                             {corners[0], corners[c], corners[c + 1]});
            }
            body.endRow("face", i);
        }
    }

    // A list's size, checked against what is left of the file before it is read.
    std::uint64_t listSize(const Property& p, Body& body, const char* element, std::uint64_t i) {
        const double n = body.value(p.countType, element, i);
        if (n < 0)
            body.fail(std::string(element) + " " + std::to_string(i) + ": a list of size " +
                      std::to_string(std::int64_t(n)));
        const std::uint64_t size = static_cast<std::uint64_t>(n);
        const std::uint64_t each = format_ == Format::Ascii ? 2 : sizeOf(p.type);
        if (size > body.bytesLeft() / each)
            body.fail(std::string(element) + " " + std::to_string(i) + ": a list of " +
                      std::to_string(size) + " items, more than the rest of the file holds");
        return size;
    }

    void skipList(const Property& p, Body& body, const char* element, std::uint64_t i) {
        const std::uint64_t n = listSize(p, body, element, i);
        for (std::uint64_t k = 0; k < n; ++k)
            body.value(p.type, element, i);
    }

    void skip(const Element& e, Body& body) {
        note(name_ + ": its element " + e.name + " is not used");
        for (std::uint64_t i = 0; i < e.count; ++i) {
            body.beginRow();
            for (const Property& p : e.properties)
                if (p.isList)
                    skipList(p, body, e.name.c_str(), i);
                else
                    body.value(p.type, e.name.c_str(), i);
            body.endRow(e.name.c_str(), i);
        }
    }

    const std::filesystem::path& path_;
    std::string name_;
    std::string_view text_;
    Format format_ = Format::Ascii;
    std::vector<Element> elements_;
    SourceMesh source_;
    std::vector<std::string> notes_;
    bool sawVertices_ = false;
    std::size_t headerLines_ = 0;
    std::uint64_t vertexCount_ = 0;
};

} // namespace

ImportedModel readPly(const std::filesystem::path& path) {
    const std::string text = readWholeFile(path);
    return PlyParser(path, text).parse();
}

} // namespace llum::io
