#include "ReaderSupport.h"

#include "DeclaredCounts.h"
#include "llum/core/Error.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace llum::io {

namespace {

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

/// True if all of [first, last) is a float in std::from_chars's grammar (an optional '-', then
/// digits with an optional point and exponent, or inf, infinity, nan, nan(...)): no blanks,
/// no '+', no hex. strtof, which reads more than that, then converts it: emscripten's libc++ 13
/// (scripts/web.sh) has no float from_chars, and this one path serves both builds.
bool isFloatText(const char* first, const char* last) {
    const char* p = first;
    if (p < last && *p == '-')
        ++p;
    std::string word(p, last);
    std::transform(word.begin(), word.end(), word.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (word == "inf" || word == "infinity" || word == "nan")
        return true;
    if (word.size() > 5 && word.compare(0, 4, "nan(") == 0 && word.back() == ')')
        return std::all_of(word.begin() + 4, word.end() - 1,
                           [](unsigned char c) { return std::isalnum(c) != 0 || c == '_'; });
    const char* digits = p;
    while (p < last && isDigit(*p))
        ++p;
    std::ptrdiff_t count = p - digits;
    if (p < last && *p == '.') {
        const char* fraction = ++p;
        while (p < last && isDigit(*p))
            ++p;
        count += p - fraction;
    }
    if (count == 0)
        return false;
    if (p < last && (*p == 'e' || *p == 'E')) {
        ++p;
        if (p < last && (*p == '+' || *p == '-'))
            ++p;
        const char* exponent = p;
        while (p < last && isDigit(*p))
            ++p;
        if (p == exponent)
            return false;
    }
    return p == last;
}

bool parseFloat(std::string_view text, float& out) {
    const char* first = text.data();
    const char* last = first + text.size();
    if (first < last && *first == '+')
        ++first;
    if (!isFloatText(first, last))
        return false;
    // strtof needs a terminated string; a word is short.
    char buffer[64];
    if (text.size() >= sizeof buffer)
        return false;
    std::memcpy(buffer, text.data(), text.size());
    buffer[text.size()] = '\0';
    out = std::strtof(buffer, nullptr);
    return true;
}

void checkCount(const std::filesystem::path& path, std::string_view what, std::uint64_t count,
                std::uint64_t minBytes, std::uint64_t bytesLeft) {
    const std::string declared =
        path.string() + ": the header declares " + std::to_string(count) + " " + std::string(what);
    if (count > MAX_ELEMENTS)
        throw ParseError(declared + ", more than llum reads (" + std::to_string(MAX_ELEMENTS) +
                         ")");
    if (minBytes != 0 && count > bytesLeft / minBytes)
        throw ParseError(declared + ", but only " + std::to_string(bytesLeft) +
                         " bytes of the file are left for them: truncated or corrupt");
}

ImportedModel joinCorners(const std::filesystem::path& path, const SourceMesh& source) {
    const std::string name = path.string();
    const std::size_t n = source.positions.size();
    const bool hasNormals = !source.normals.empty(), hasColours = !source.colours.empty();
    if ((hasNormals && source.normals.size() != n) || (hasColours && source.colours.size() != n))
        throw ParseError(name + ": per-vertex attribute arrays differ in size");
    if (source.triangles.empty())
        throw ParseError(name + ": the mesh has no triangles");
    // One vertex per distinct (position, normal, colour), in the file's vertex order: Assimp's
    // PLY and OFF loaders keep the file's vertices (used or not) and AssimpReader.cpp's join
    // numbers them so; an STL's vertices are its corners, in order.
    std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> first;
    first.reserve(n);
    std::vector<std::uint32_t> joined(n);
    std::vector<std::uint32_t> origin; // the source vertex of each joined vertex
    for (std::size_t v = 0; v < n; ++v) {
        VertexKey k{};
        const glm::vec3& p = source.positions[v];
        if (!finite(p))
            throw ParseError(name + ": vertex " + std::to_string(v) +
                             " has a coordinate that is not a finite number");
        k[0] = bitsOf(p.x), k[1] = bitsOf(p.y), k[2] = bitsOf(p.z);
        if (hasNormals) {
            const glm::vec3& q = source.normals[v];
            if (!finite(q))
                throw ParseError(name + ": vertex " + std::to_string(v) +
                                 ": the normal is not finite");
            k[3] = bitsOf(q.x), k[4] = bitsOf(q.y), k[5] = bitsOf(q.z);
        }
        if (hasColours) {
            const glm::vec3& q = source.colours[v];
            if (!finite(q))
                throw ParseError(name + ": vertex " + std::to_string(v) +
                                 ": the colour is not finite");
            k[6] = bitsOf(q.x), k[7] = bitsOf(q.y), k[8] = bitsOf(q.z);
        }
        const auto [it, added] = first.emplace(k, static_cast<std::uint32_t>(origin.size()));
        if (added)
            origin.push_back(static_cast<std::uint32_t>(v));
        joined[v] = it->second;
    }
    ImportedModel model;
    Mesh& mesh = model.mesh;
    mesh.indices.reserve(source.triangles.size());
    for (std::size_t c = 0; c < source.triangles.size(); ++c) {
        const std::uint32_t v = source.triangles[c];
        if (v >= n)
            throw ParseError(name + ": triangle " + std::to_string(c / 3) + " refers to vertex " +
                             std::to_string(v) + " of " + std::to_string(n));
        mesh.indices.push_back(joined[v]);
    }
    mesh.positions.reserve(origin.size());
    for (std::uint32_t v : origin)
        mesh.positions.push_back(source.positions[v]);
    mesh.setMaterial(Material::defaults());
    if (hasNormals)
        for (std::uint32_t v : origin)
            mesh.normals.push_back(source.normals[v]);
    if (hasColours)
        for (std::size_t i = 0; i < origin.size(); ++i) {
            mesh.diffuse[i] = source.colours[origin[i]];
            mesh.ambient[i] = Material::ambientFor(mesh.diffuse[i]);
        }
    model.hasFileNormals = hasNormals;
    model.hasVertexColors = hasColours;
    return model;
}

TextCursor::TextCursor(const std::filesystem::path& path, std::string_view text, bool hashComments,
                       std::size_t firstLine)
    : path_(path), text_(text), hashComments_(hashComments), line_(firstLine) {}

void TextCursor::skipBlanks(bool acrossLines) {
    while (pos_ < text_.size()) {
        const char c = text_[pos_];
        if (c == '\n') {
            if (!acrossLines)
                return;
            ++line_;
            ++pos_;
        } else if (isSpace(c)) {
            ++pos_;
        } else if (hashComments_ && c == '#') {
            while (pos_ < text_.size() && text_[pos_] != '\n')
                ++pos_;
        } else {
            return;
        }
    }
}

std::string_view TextCursor::word() {
    skipBlanks(true);
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_]) && !(hashComments_ && text_[pos_] == '#'))
        ++pos_;
    return text_.substr(start, pos_ - start);
}

std::string_view TextCursor::wordOnLine() {
    skipBlanks(false);
    if (pos_ < text_.size() && text_[pos_] == '\n')
        return {};
    return word();
}

bool TextCursor::skipLine() {
    bool more = false;
    while (!wordOnLine().empty())
        more = true;
    if (pos_ < text_.size() && text_[pos_] == '\n') {
        ++pos_;
        ++line_;
    }
    return more;
}

bool TextCursor::atEnd() {
    skipBlanks(true);
    return pos_ >= text_.size();
}

void TextCursor::failAt(std::size_t line, const std::string& message) const {
    throw ParseError(path_.string() + ":" + std::to_string(line) + ": " + message);
}

void TextCursor::failMissing(const std::string& where, const std::string& early) {
    const std::size_t line = line_;
    failAt(line, where + (atEnd() ? ": the file ends inside it (truncated)" : ": " + early));
}

float TextCursor::number(std::string_view what) {
    const std::string_view w = word();
    if (w.empty())
        fail("the file ends where " + std::string(what) + " should be");
    return toNumber(w, what);
}

float TextCursor::toNumber(std::string_view w, std::string_view what) const {
    float f = 0;
    if (!parseFloat(w, f))
        fail("'" + std::string(w) + "' is not a number (" + std::string(what) + ")");
    if (!std::isfinite(f))
        fail("'" + std::string(w) + "' is not a finite number (" + std::string(what) + ")");
    return f;
}

std::int64_t TextCursor::integer(std::string_view what) {
    const std::string_view w = word();
    if (w.empty())
        fail("the file ends where " + std::string(what) + " should be");
    return toInteger(w, what);
}

bool parseInteger(std::string_view text, std::int64_t& out) {
    const char* first = text.data();
    const char* last = first + text.size();
    if (first < last && *first == '+')
        ++first;
    const auto r = std::from_chars(first, last, out);
    return first < last && r.ec == std::errc() && r.ptr == last;
}

std::int64_t TextCursor::toInteger(std::string_view w, std::string_view what) const {
    std::int64_t value = 0;
    if (!parseInteger(w, value))
        fail("'" + std::string(w) + "' is not an integer (" + std::string(what) + ")");
    return value;
}

std::uint64_t TextCursor::count(std::string_view what) {
    const std::int64_t value = integer(what);
    if (value < 0)
        fail(std::string(what) + " is negative (" + std::to_string(value) + ")");
    return static_cast<std::uint64_t>(value);
}

} // namespace llum::io
