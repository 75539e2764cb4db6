#include "DeclaredCounts.h"

#include "llum/Error.h"

#include <charconv>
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

void checkPly(const std::filesystem::path& path, std::string_view head, std::uint64_t fileSize) {
    std::istringstream in{std::string(head)};
    std::string line;
    bool ascii = true;
    struct Element {
        std::string name;
        std::uint64_t count = 0, minBytes = 0;
    };
    std::vector<Element> elements;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string word;
        words >> word;
        if (word == "format") {
            words >> word;
            ascii = word == "ascii";
        } else if (word == "element") {
            Element e;
            words >> e.name >> e.count;
            if (!words)
                return; // malformed: the reader reports it
            elements.push_back(e);
        } else if (word == "property" && !elements.empty()) {
            std::string type, countType;
            words >> type;
            // Text: at least one digit and a separator per value. Binary: the value's size,
            // or the size of a list's count (the list may be empty).
            std::uint64_t bytes = 2;
            if (!ascii)
                bytes =
                    type == "list" ? (words >> countType, binarySize(countType)) : binarySize(type);
            elements.back().minBytes += bytes;
        } else if (word == "end_header") {
            break;
        }
    }
    for (const Element& e : elements)
        checkCount(path, e.name + " elements", e.count, std::max<std::uint64_t>(e.minBytes, 1),
                   fileSize);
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
