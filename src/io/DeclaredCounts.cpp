#include "DeclaredCounts.h"

#include "llum/core/Error.h"

#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace llum::io {

namespace {

[[noreturn]] void tooMany(const std::filesystem::path& path, const std::string& what,
                          std::uint64_t count, const std::string& why) {
    throw ParseError(path.string() + ": the header declares " + std::to_string(count) + " " + what +
                     ", " + why);
}

void checkCount(const std::filesystem::path& path, const std::string& what, std::uint64_t count,
                std::uint64_t minBytes, std::uint64_t fileSize) {
    if (count > MAX_ELEMENTS)
        tooMany(path, what, count, "more than llum reads (" + std::to_string(MAX_ELEMENTS) + ")");
    if (count * minBytes > fileSize)
        tooMany(path, what, count,
                "but the file has only " + std::to_string(fileSize) +
                    " bytes: truncated or corrupt");
}

std::uint64_t binarySize(const std::string& type) {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
        return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
        return 2;
    if (type == "double" || type == "float64")
        return 8;
    return 4; // int, uint, float and their sized names
}

bool isNumberType(const std::string& type) {
    for (const char* t :
         {"char", "uchar", "short", "ushort", "int", "uint", "float", "double", "int8", "uint8",
          "int16", "uint16", "int32", "uint32", "float32", "float64"})
        if (type == t)
            return true;
    return false;
}

std::string colourNames(unsigned bits) {
    std::string out;
    const char* names[] = {"red", "green", "blue"};
    for (int k = 0; k < 3; ++k)
        if (bits & (1u << k))
            out += (out.empty() ? "" : ", ") + std::string(names[k]);
    return out;
}

// A vertex colour property (red, green, blue; r, g, b as Assimp also reads them) must be one
// number: a list, or a type PLY does not have, is refused here with the file named, rather
// than read as something else.
void checkColourProperty(const std::filesystem::path& path, const std::string& type,
                         const std::string& line, unsigned& colours) {
    std::istringstream words(line);
    std::string word, name;
    words >> word >> word; // "property", type
    if (type == "list")
        words >> word >> word; // count type, item type
    words >> name;
    int bit = -1;
    if (name == "red" || name == "r")
        bit = 0;
    else if (name == "green" || name == "g")
        bit = 1;
    else if (name == "blue" || name == "b")
        bit = 2;
    if (bit < 0)
        return;
    if (type == "list" || !isNumberType(type))
        throw ParseError(path.string() + ": vertex property " + name + " is " +
                         (type == "list" ? std::string("a list") : "of type \"" + type + "\"") +
                         ": a colour is one number (uchar 0-255, or float 0-1)");
    colours |= 1u << bit;
}

struct PlyElement {
    std::string name;
    std::uint64_t count = 0, minBytes = 0;
    std::size_t scalars = 0; ///< properties that are one number
    bool hasList = false;
};

// ASCII PLY: each row of the elements before the first with a list (the vertices, in every
// file seen) has as many numbers as its element declares. Assimp reads numbers across line
// ends, so a row cut short (a colour missing its blue) would take the next row's numbers.
void checkAsciiRows(const std::filesystem::path& path, const std::vector<PlyElement>& elements) {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    std::uint64_t lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.rfind("end_header", 0) == 0)
            break;
    }
    for (const PlyElement& e : elements) {
        if (e.hasList)
            return;
        for (std::uint64_t i = 0; i < e.count; ++i) {
            if (!std::getline(in, line))
                return; // short of rows: the count check and the reader say so
            ++lineNo;
            std::size_t numbers = 0;
            for (std::size_t k = 0; k < line.size();) {
                while (k < line.size() && std::isspace(static_cast<unsigned char>(line[k])))
                    ++k;
                if (k == line.size())
                    break;
                ++numbers;
                while (k < line.size() && !std::isspace(static_cast<unsigned char>(line[k])))
                    ++k;
            }
            if (numbers != e.scalars)
                throw ParseError(path.string() + ":" + std::to_string(lineNo) + ": " + e.name +
                                 " " + std::to_string(i) + " has " + std::to_string(numbers) +
                                 " numbers, the header declares " + std::to_string(e.scalars));
        }
    }
}

void checkPly(const std::filesystem::path& path, std::string_view head, std::uint64_t fileSize) {
    std::istringstream in{std::string(head)};
    std::string line;
    bool ascii = true;
    std::vector<PlyElement> elements;
    unsigned colours = 0; // bits: red, green, blue seen in the vertex element
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string word;
        words >> word;
        if (word == "format") {
            words >> word;
            ascii = word == "ascii";
        } else if (word == "element") {
            PlyElement e;
            words >> e.name >> e.count;
            if (!words)
                return; // malformed: the reader reports it
            elements.push_back(e);
        } else if (word == "property" && !elements.empty()) {
            std::string type, countType;
            words >> type;
            if (elements.back().name == "vertex")
                checkColourProperty(path, type, line, colours);
            // Text: at least one digit and a separator per value. Binary: the value's size,
            // or the size of a list's count (the list may be empty).
            std::uint64_t bytes = 2;
            if (!ascii)
                bytes =
                    type == "list" ? (words >> countType, binarySize(countType)) : binarySize(type);
            elements.back().minBytes += bytes;
            if (type == "list")
                elements.back().hasList = true;
            else
                ++elements.back().scalars;
        } else if (word == "end_header") {
            break;
        }
    }
    if (colours != 0 && colours != 7)
        throw ParseError(path.string() + ": the vertex element has " + colourNames(colours) +
                         " but not " + colourNames(7 & ~colours) +
                         ": a vertex colour needs red, green and blue");
    for (const PlyElement& e : elements)
        checkCount(path, e.name + " elements", e.count, std::max<std::uint64_t>(e.minBytes, 1),
                   fileSize);
    if (ascii)
        checkAsciiRows(path, elements);
}

void checkOff(const std::filesystem::path& path, std::string_view head, std::uint64_t fileSize) {
    std::istringstream in{std::string(head)};
    std::string line;
    bool seenKeyword = false;
    while (std::getline(in, line)) {
        const auto hash = line.find('#');
        if (hash != std::string::npos)
            line.erase(hash);
        std::istringstream words(line);
        std::string first;
        if (!(words >> first))
            continue;
        if (!seenKeyword && first.find("OFF") != std::string::npos) {
            seenKeyword = true;
            if (!(words >> first)) // the counts may follow the keyword on the same line
                continue;
        }
        std::uint64_t vertices = 0, faces = 0;
        const auto r = std::from_chars(first.data(), first.data() + first.size(), vertices);
        if (r.ec != std::errc() || !(words >> faces))
            return; // malformed: the reader reports it
        // "x y z" is at least 6 bytes a vertex; "3 a b c" at least 8 a face.
        checkCount(path, "vertices", vertices, 6, fileSize);
        checkCount(path, "faces", faces, 8, fileSize);
        return;
    }
}

} // namespace

void checkDeclaredCounts(const std::filesystem::path& path, std::string_view head,
                         std::uint64_t fileSize) {
    if (head.substr(0, 3) == "ply")
        checkPly(path, head, fileSize);
    else if (head.find("OFF") != std::string_view::npos && head.find("OFF") < 8)
        checkOff(path, head, fileSize);
}

} // namespace llum::io
