#include "JsonLocator.h"

#include <algorithm>
#include <cctype>
#include <cstdint>

namespace llum {

namespace {

constexpr int MAX_DEPTH = 512; // deeper than any scene; keeps the recursion bounded

void appendUtf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

} // namespace

/// Recursive descent over the text; returns false at the first thing that is not JSON.
class JsonScanner {
  public:
    JsonScanner(JsonLocator& loc, std::string_view text) : loc_(loc), s_(text) {}

    void run() {
        // nlohmann skips a UTF-8 byte order mark; so do we.
        if (s_.substr(0, 3) == "\xEF\xBB\xBF")
            i_ = 3;
        bool ok = value("", std::nullopt, 0);
        if (ok) {
            ws();
            ok = i_ == s_.size();
        }
        if (!ok)
            loc_.syntaxError_ = i_;
    }

  private:
    void ws() {
        while (i_ < s_.size() &&
               (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r'))
            ++i_;
    }
    bool at(char c) const { return i_ < s_.size() && s_[i_] == c; }

    bool hex4(std::uint32_t& out) {
        if (i_ + 4 > s_.size())
            return false;
        out = 0;
        for (int k = 0; k < 4; ++k) {
            const char c = s_[i_++];
            out <<= 4;
            if (c >= '0' && c <= '9')
                out |= static_cast<std::uint32_t>(c - '0');
            else if (c >= 'a' && c <= 'f')
                out |= static_cast<std::uint32_t>(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F')
                out |= static_cast<std::uint32_t>(c - 'A' + 10);
            else
                return false;
        }
        return true;
    }

    // Decodes the string at i_ (which is at the opening quote) the way nlohmann does, so that
    // key paths match the parsed document's keys.
    bool string(std::string& out) {
        ++i_;
        while (i_ < s_.size()) {
            const char c = s_[i_++];
            if (c == '"')
                return true;
            if (c != '\\') {
                out += c;
                continue;
            }
            if (i_ >= s_.size())
                return false;
            const char e = s_[i_++];
            switch (e) {
            case '"':
                out += '"';
                break;
            case '\\':
                out += '\\';
                break;
            case '/':
                out += '/';
                break;
            case 'b':
                out += '\b';
                break;
            case 'f':
                out += '\f';
                break;
            case 'n':
                out += '\n';
                break;
            case 'r':
                out += '\r';
                break;
            case 't':
                out += '\t';
                break;
            case 'u': {
                std::uint32_t cp = 0;
                if (!hex4(cp))
                    return false;
                if (cp >= 0xD800 && cp < 0xDC00 && s_.substr(i_, 2) == "\\u") {
                    i_ += 2;
                    std::uint32_t lo = 0;
                    if (!hex4(lo))
                        return false;
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                }
                appendUtf8(out, cp);
                break;
            }
            default:
                return false;
            }
        }
        return false;
    }

    bool value(const std::string& path, std::optional<std::size_t> keyOffset, int depth) {
        if (depth > MAX_DEPTH)
            return false;
        ws();
        if (i_ >= s_.size())
            return false;
        JsonLocator::Entry entry;
        entry.valueOffset = i_;
        if (keyOffset) {
            entry.hasKey = true;
            entry.keyOffset = *keyOffset;
        }
        // A duplicate key was noted by the caller; the first place is kept.
        const bool fresh = loc_.entries_.emplace(path, entry).second;
        bool ok = true;
        const char c = s_[i_];
        if (c == '{')
            ok = object(path, depth);
        else if (c == '[')
            ok = array(path, depth);
        else if (c == '"') {
            std::string ignored;
            ok = string(ignored);
        } else {
            // A number or a literal; nlohmann checks a number's syntax, a word must be one of
            // the three so that a bad one is reported where it starts.
            const std::size_t start = i_;
            while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) ||
                                      s_[i_] == '-' || s_[i_] == '+' || s_[i_] == '.'))
                ++i_;
            const std::string_view word = s_.substr(start, i_ - start);
            const bool number = c == '-' || std::isdigit(static_cast<unsigned char>(c));
            ok = !word.empty() && (number || word == "true" || word == "false" || word == "null");
            if (!ok)
                i_ = start;
        }
        if (fresh)
            loc_.entries_[path].valueEnd = i_;
        return ok;
    }

    bool object(const std::string& path, int depth) {
        ++i_;
        ws();
        if (at('}')) {
            ++i_;
            return true;
        }
        while (true) {
            ws();
            if (!at('"'))
                return false;
            const std::size_t keyOffset = i_;
            std::string key;
            if (!string(key))
                return false;
            const std::string child = path.empty() ? key : path + "." + key;
            if (auto found = loc_.entries_.find(child);
                found != loc_.entries_.end() && !loc_.duplicate_)
                loc_.duplicate_ = JsonLocator::Duplicate{
                    child, loc_.position(found->second.keyOffset), loc_.position(keyOffset)};
            ws();
            if (!at(':'))
                return false;
            ++i_;
            if (!value(child, keyOffset, depth + 1))
                return false;
            ws();
            if (at(',')) {
                ++i_;
                continue;
            }
            if (at('}')) {
                ++i_;
                return true;
            }
            return false;
        }
    }

    bool array(const std::string& path, int depth) {
        ++i_;
        ws();
        if (at(']')) {
            ++i_;
            return true;
        }
        for (std::size_t index = 0;; ++index) {
            if (!value(path + "[" + std::to_string(index) + "]", std::nullopt, depth + 1))
                return false;
            ws();
            if (at(',')) {
                ++i_;
                continue;
            }
            if (at(']')) {
                ++i_;
                return true;
            }
            return false;
        }
    }

    JsonLocator& loc_;
    std::string_view s_;
    std::size_t i_ = 0;
};

JsonLocator::JsonLocator(std::string_view text) : text_(text) {
    lineStarts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n')
            lineStarts_.push_back(i + 1);
    JsonScanner(*this, text).run();
}

TextPosition JsonLocator::position(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    const auto line = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset) - 1;
    TextPosition p;
    p.offset = offset;
    p.line = static_cast<int>(line - lineStarts_.begin()) + 1;
    // Count characters, not bytes: UTF-8 continuation bytes do not start a column.
    for (std::size_t i = *line; i < offset; ++i)
        if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80)
            ++p.column;
    return p;
}

std::string_view JsonLocator::parent(std::string_view path) {
    const std::size_t cut = path.find_last_of(".[");
    return cut == std::string_view::npos ? std::string_view{} : path.substr(0, cut);
}

const JsonLocator::Entry* JsonLocator::find(std::string_view path) const {
    const auto it = entries_.find(std::string(path));
    return it == entries_.end() ? nullptr : &it->second;
}

bool JsonLocator::contains(std::string_view path) const {
    return find(path) != nullptr;
}

TextPosition JsonLocator::value(std::string_view path) const {
    while (true) {
        if (const Entry* e = find(path))
            return position(e->valueOffset);
        if (path.empty())
            return position(0);
        path = parent(path);
    }
}

TextPosition JsonLocator::key(std::string_view path) const {
    if (const Entry* e = find(path); e && e->hasKey)
        return position(e->keyOffset);
    return value(path);
}

std::string_view JsonLocator::raw(std::string_view path) const {
    const Entry* e = find(path);
    if (!e || e->valueEnd < e->valueOffset)
        return {};
    return text_.substr(e->valueOffset, e->valueEnd - e->valueOffset);
}

std::optional<std::string> JsonLocator::pathAt(std::size_t offset) const {
    for (const auto& [path, e] : entries_)
        if (e.valueOffset == offset)
            return path;
    return std::nullopt;
}

} // namespace llum
