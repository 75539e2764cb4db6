#pragma once

#include "JsonLocator.h"
#include "llum/core/Error.h"
#include "llum/core/Names.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

// Typed reading of a parsed JSON document with one-line errors "source:line:col: path: what".
// Private to the scene parser.

namespace llum::json_reader {

using Json = nlohmann::json;
inline std::string member(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
}
inline std::string element(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
}

inline const char* typeName(const Json& v) {
    switch (v.type()) {
    case Json::value_t::null:
        return "null";
    case Json::value_t::boolean:
        return "a boolean";
    case Json::value_t::string:
        return "a string";
    case Json::value_t::array:
        return "an array";
    case Json::value_t::object:
        return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
        return "a number";
    default:
        return "something else";
    }
}

inline std::string oneLine(std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    std::replace(s.begin(), s.end(), '\r', ' ');
    return s;
}

inline std::string formatNumber(double d) {
    std::ostringstream out;
    out.precision(9);
    out << d;
    return out.str();
}

inline std::string joinList(const std::vector<std::string_view>& names) {
    std::string out;
    for (std::string_view n : names)
        out += (out.empty() ? "" : ", ") + std::string(n);
    return out;
}

/// Parses the text with nlohmann::json and reads values out of it; every complaint names the
/// source, the line and column (from the locator) and the key path.
class JsonReader {
  public:
    JsonReader(std::string_view text, std::string_view source)
        : text_(text), source_(source.empty() ? "<scene>" : source), loc_(text) {}

  protected:
    // --- errors ---------------------------------------------------------------------------

    [[noreturn]] void failAt(const TextPosition& p, const std::string& path,
                             const std::string& message) const {
        std::string text =
            source_ + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) + ": ";
        if (!path.empty())
            text += path + ": ";
        throw ParseError(oneLine(text + message));
    }
    [[noreturn]] void fail(const std::string& path, const std::string& message) const {
        failAt(loc_.value(path), path, message);
    }
    [[noreturn]] void failAtKey(const std::string& path, const std::string& message) const {
        failAt(loc_.key(path), path, message);
    }
    /// The first of `paths` that the file gives, for a complaint about a default value.
    std::string given(std::initializer_list<std::string> paths) const {
        for (const std::string& p : paths)
            if (loc_.contains(p))
                return p;
        return *paths.begin();
    }
    std::string got(const Json& v, const std::string& path) const {
        const std::string_view raw = loc_.raw(path);
        if (v.is_number() && !raw.empty() && raw.size() <= 32)
            return std::string(raw);
        if (v.is_number())
            return formatNumber(v.get<double>());
        return v.dump();
    }

    // --- JSON -----------------------------------------------------------------------------

    // nlohmann's DOM parser, but its errors come back with their byte position instead of
    // as an exception without one (an overflowing number has no position otherwise).
    struct Sax : nlohmann::detail::json_sax_dom_parser<Json> {
        explicit Sax(Json& root) : json_sax_dom_parser(root, false) {}
        template <class Exception>
        bool parse_error(std::size_t position, const std::string& token, const Exception& ex) {
            failed = true;
            bytePosition = position;
            lastToken = token;
            message = ex.what();
            id = ex.id;
            return false;
        }
        bool failed = false;
        std::size_t bytePosition = 0;
        std::string lastToken, message;
        int id = 0;
    };

    Json parse() {
        Json doc;
        Sax sax(doc);
        Json::sax_parse(text_, &sax);
        if (!sax.failed)
            return doc;
        // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
        std::string message = sax.message;
        if (const std::size_t bracket = message.find("] "); bracket != std::string::npos)
            message.erase(0, bracket + 2);
        if (message.rfind("parse error", 0) == 0)
            if (const std::size_t colon = message.find(": "); colon != std::string::npos)
                message.erase(0, colon + 2);
        // nlohmann counts 1-based bytes up to the last character it read, which may be the end
        // of a well-formed token that is merely unexpected there ("a" "b"); the locator's
        // scanner stops at that token's start.
        std::size_t offset = sax.bytePosition > 0 ? sax.bytePosition - 1 : 0;
        if (const auto stop = loc_.syntaxError(); stop && *stop <= offset)
            offset = *stop;
        if (sax.id == 406) { // number overflow: point at the number and name its key
            offset = sax.bytePosition >= sax.lastToken.size()
                         ? sax.bytePosition - sax.lastToken.size()
                         : 0;
            const std::string path = loc_.pathAt(offset).value_or("");
            failAt(loc_.position(offset), path,
                   "number out of range (not a finite number): " + sax.lastToken);
        }
        failAt(loc_.position(offset), "", "malformed JSON: " + message);
    }

    const Json* find(const Json& obj, std::string_view key) const {
        const auto it = obj.find(key);
        return it == obj.end() ? nullptr : &*it;
    }

    void checkKeys(const Json& obj, const std::string& path,
                   const std::vector<std::string_view>& allowed) const {
        for (const auto& [key, value] : obj.items()) {
            if (std::find(allowed.begin(), allowed.end(), key) != allowed.end())
                continue;
            const std::string_view best = closest(key, allowed);
            std::string message = "unknown key \"" + key + "\"";
            if (!best.empty())
                message += "; did you mean \"" + std::string(best) + "\"?";
            else
                message += " (valid here: " + joinList(allowed) + ")";
            failAtKey(member(path, key), message);
        }
    }

    const Json& expectObject(const Json& v, const std::string& path, std::string_view what) const {
        if (!v.is_object())
            fail(path, "expected " + std::string(what) + ", got " + typeName(v));
        return v;
    }
    const Json& expectArray(const Json& v, const std::string& path) const {
        if (!v.is_array())
            fail(path, std::string("expected an array, got ") + typeName(v));
        return v;
    }

    float number(const Json& v, const std::string& path) const {
        if (!v.is_number())
            fail(path, std::string("expected a number, got ") + typeName(v));
        const double d = v.get<double>();
        if (!std::isfinite(d) || std::abs(d) > FLT_MAX)
            fail(path, "not a finite number (too large for a float): " + got(v, path));
        return static_cast<float>(d);
    }
    float atLeast(const Json& v, const std::string& path, float lo) const {
        const float x = number(v, path);
        if (x < lo)
            fail(path, "must be >= " + formatNumber(lo) + ", got " + got(v, path));
        return x;
    }
    float positive(const Json& v, const std::string& path) const {
        const float x = number(v, path);
        if (!(x > 0.0f))
            fail(path, "must be > 0, got " + got(v, path));
        return x;
    }
    int integer(const Json& v, const std::string& path, int lo, int hi) const {
        if (!v.is_number())
            fail(path, std::string("expected an integer, got ") + typeName(v));
        double d = 0.0;
        if (v.is_number_unsigned())
            d = static_cast<double>(v.get<std::uint64_t>());
        else if (v.is_number_integer())
            d = static_cast<double>(v.get<std::int64_t>());
        else
            d = v.get<double>();
        if (d != std::floor(d))
            fail(path, "expected an integer, got " + got(v, path));
        if (d < lo || d > hi)
            fail(path, (lo == hi ? "must be " + std::to_string(lo)
                                 : "must be in " + std::to_string(lo) + ".." + std::to_string(hi)) +
                           ", got " + got(v, path));
        return static_cast<int>(d);
    }
    bool boolean(const Json& v, const std::string& path) const {
        if (!v.is_boolean())
            fail(path, std::string("expected true or false, got ") + typeName(v));
        return v.get<bool>();
    }
    std::string string(const Json& v, const std::string& path) const {
        if (!v.is_string())
            fail(path, std::string("expected a string, got ") + typeName(v));
        return v.get<std::string>();
    }
    std::vector<float> numbers(const Json& v, const std::string& path, std::size_t n) const {
        if (!v.is_array())
            fail(path,
                 "expected an array of " + std::to_string(n) + " numbers, got " + typeName(v));
        if (v.size() != n)
            fail(path,
                 "expected " + std::to_string(n) + " numbers, got " + std::to_string(v.size()));
        std::vector<float> out;
        for (std::size_t i = 0; i < n; ++i)
            out.push_back(number(v[i], element(path, i)));
        return out;
    }
    glm::vec3 vec3(const Json& v, const std::string& path) const {
        const std::vector<float> a = numbers(v, path, 3);
        return {a[0], a[1], a[2]};
    }
    glm::vec3 nonZero(const Json& v, const std::string& path) const {
        const glm::vec3 a = vec3(v, path);
        if (glm::length(a) == 0.0f)
            fail(path, "must not be the zero vector");
        return a;
    }
    glm::vec3 color(const Json& v, const std::string& path, float hi = FLT_MAX) const {
        const glm::vec3 c = vec3(v, path);
        for (int i = 0; i < 3; ++i) {
            const std::string p = element(path, static_cast<std::size_t>(i));
            if (c[i] < 0.0f)
                fail(p, "must be >= 0, got " + got(v[static_cast<std::size_t>(i)], p));
            if (c[i] > hi)
                fail(p, "must be <= " + formatNumber(hi) + ", got " +
                            got(v[static_cast<std::size_t>(i)], p));
        }
        return c;
    }

    /// A value of a vocabulary (llum/core/Names.h), by its name.
    template <class E> E enumeration(const Json& v, const std::string& path) const {
        const std::string s = string(v, path);
        if (const std::optional<E> e = llum::parse<E>(s))
            return *e;
        fail(path, "unknown value \"" + s + "\" (valid: " + joinedNames<E>() + ")");
    }

    std::string_view text_;
    std::string source_;
    JsonLocator loc_;
};

} // namespace llum::json_reader
