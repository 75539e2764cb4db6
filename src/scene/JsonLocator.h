#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace llum {

/// A place in a text: 1-based line and column (the column counts UTF-8 characters), and the
/// 0-based byte offset.
struct TextPosition {
    int line = 1;
    int column = 1;
    std::size_t offset = 0;
};

/// Where the values of a JSON text are. nlohmann::json keeps no positions, so this small
/// scanner maps each key path (`objects[1].material.shininess`, the root is "") to where its
/// key and its value start. It stops at the first syntax error and keeps what it has seen, so
/// it also serves a text that nlohmann rejected.
class JsonLocator {
  public:
    explicit JsonLocator(std::string_view text);

    /// Where the value at `path` starts; for a path not in the text, its nearest enclosing one.
    TextPosition value(std::string_view path) const;
    /// Where the key of the member `path` starts; for an array element, the root or a path not
    /// in the text, the same as value().
    TextPosition key(std::string_view path) const;
    bool contains(std::string_view path) const;
    /// The source text of the value at `path` (a number as written), empty if unknown.
    std::string_view raw(std::string_view path) const;
    /// The path of the value that starts at byte `offset`, if any.
    std::optional<std::string> pathAt(std::size_t offset) const;

    /// The first key given twice in one object (nlohmann would silently keep the last).
    struct Duplicate {
        std::string path;
        TextPosition first, second; ///< of the keys
    };
    const std::optional<Duplicate>& duplicate() const { return duplicate_; }

    /// Where the scanner found the first thing that is not JSON (the start of the offending
    /// token, or the end of the text), if it did.
    std::optional<std::size_t> syntaxError() const { return syntaxError_; }

    /// Line and column of byte `offset` in the text.
    TextPosition position(std::size_t offset) const;

    /// `path` without its last step (`a.b[2]` -> `a.b`, `a.b` -> `a`, `a` -> "").
    static std::string_view parent(std::string_view path);

  private:
    struct Entry {
        std::size_t keyOffset = 0;
        std::size_t valueOffset = 0;
        std::size_t valueEnd = 0;
        bool hasKey = false;
    };
    const Entry* find(std::string_view path) const;

    std::string_view text_;
    std::vector<std::size_t> lineStarts_;
    std::unordered_map<std::string, Entry> entries_;
    std::optional<Duplicate> duplicate_;
    std::optional<std::size_t> syntaxError_;

    friend class JsonScanner;
};

} // namespace llum
