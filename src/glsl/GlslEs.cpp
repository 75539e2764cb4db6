// GLSL 3.30 to GLSL ES 3.00 (llum/glsl/GlslEs.h): a token pass over the text, comments and
// directives kept as written, so that every line stays where it was but one.
#include "llum/glsl/GlslEs.h"

#include <cctype>
#include <map>
#include <regex>
#include <set>

namespace llum::glsl {

namespace {

struct Token {
    enum class Kind { Space, Comment, Directive, Identifier, Number, Symbol };
    Kind kind;
    std::string text;
    int line; ///< where it starts (1-based)
};

std::vector<Token> tokenize(std::string_view s) {
    std::vector<Token> out;
    int line = 1;
    bool lineStart = true; // only spaces since the last newline
    std::size_t i = 0;
    auto push = [&](Token::Kind k, std::size_t from) {
        out.push_back({k, std::string(s.substr(from, i - from)), line});
        for (std::size_t j = from; j < i; ++j)
            line += s[j] == '\n';
    };
    while (i < s.size()) {
        const std::size_t from = i;
        const char c = s[i];
        if (c == '\n' || c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            while (i < s.size() && (s[i] == '\n' || s[i] == ' ' || s[i] == '\t' || s[i] == '\r' ||
                                    s[i] == '\f' || s[i] == '\v')) {
                if (s[i] == '\n')
                    lineStart = true;
                ++i;
            }
            push(Token::Kind::Space, from);
            continue;
        }
        if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
            while (i < s.size() && s[i] != '\n')
                ++i;
            push(Token::Kind::Comment, from);
            continue;
        }
        if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
            const std::size_t end = s.find("*/", i + 2);
            i = end == std::string_view::npos ? s.size() : end + 2;
            push(Token::Kind::Comment, from);
            continue;
        }
        if (c == '#' && lineStart) { // to the line's end, continuation lines too
            while (i < s.size() && s[i] != '\n') {
                if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '\n')
                    ++i;
                ++i;
            }
            push(Token::Kind::Directive, from);
            continue;
        }
        lineStart = false;
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_'))
                ++i;
            push(Token::Kind::Identifier, from);
            continue;
        }
        if (std::isdigit(static_cast<unsigned char>(c)) ||
            (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
            while (i < s.size()) {
                const char d = s[i];
                if (std::isalnum(static_cast<unsigned char>(d)) || d == '.' || d == '_')
                    ++i;
                else if ((d == '+' || d == '-') && (s[i - 1] == 'e' || s[i - 1] == 'E') &&
                         !(s[from] == '0' && from + 1 < s.size() &&
                           (s[from + 1] == 'x' || s[from + 1] == 'X')))
                    ++i;
                else
                    break;
            }
            push(Token::Kind::Number, from);
            continue;
        }
        static const char* TWO[] = {"==", "!=", "<=", ">=", "&&", "||", "^^", "++", "--", "+=",
                                    "-=", "*=", "/=", "%=", "<<", ">>", "&=", "|=", "^="};
        std::size_t n = 1;
        for (const char* t : TWO)
            if (s.substr(i, 2) == t)
                n = 2;
        if (n == 2 && i + 2 < s.size() && s[i + 2] == '=' &&
            (s.substr(i, 2) == "<<" || s.substr(i, 2) == ">>"))
            n = 3;
        i += n;
        push(Token::Kind::Symbol, from);
    }
    return out;
}

bool isIntType(const std::string& t) {
    static const std::set<std::string> INT = {"int",   "uint",  "ivec2", "ivec3",
                                              "ivec4", "uvec2", "uvec3", "uvec4"};
    return INT.count(t) > 0;
}

bool isType(const std::string& t) {
    static const std::set<std::string> TYPES = {
        "void",   "bool",   "int",    "uint",   "float",  "vec2",   "vec3",   "vec4",
        "ivec2",  "ivec3",  "ivec4",  "uvec2",  "uvec3",  "uvec4",  "bvec2",  "bvec3",
        "bvec4",  "mat2",   "mat3",   "mat4",   "mat2x2", "mat2x3", "mat2x4", "mat3x2",
        "mat3x3", "mat3x4", "mat4x2", "mat4x3", "mat4x4"};
    return TYPES.count(t) > 0;
}

bool isDecimalInt(const std::string& t) {
    if (t.empty() || (t.size() > 1 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X')))
        return false;
    for (char c : t)
        if (!std::isdigit(static_cast<unsigned char>(c)))
            return false;
    return true;
}

bool isOperator(const std::string& t) {
    static const std::set<std::string> OPS = {
        "==", "!=", "<",  ">",  "<=", ">=", "+", "-", "*",  "/",  "=",  "+=",  "-=", "*=",
        "/=", "%",  "%=", "<<", ">>", "&",  "|", "^", "&=", "|=", "^=", "<<=", ">>="};
    return OPS.count(t) > 0;
}

bool isIntegerOnlyOperator(const std::string& t) {
    return t == "%" || t == "%=" || t == "<<" || t == ">>" || t == "&" || t == "|" || t == "^" ||
           t == "&=" || t == "|=" || t == "^=" || t == "<<=" || t == ">>=";
}

// Constructs GLSL ES 3.00 does not have, and why.
const std::map<std::string, std::string>& untranslatable() {
    static const std::map<std::string, std::string> M = {
        {"noperspective", "GLSL ES 3.00 interpolates every varying with perspective"},
        {"double", "GLSL ES 3.00 has no double precision"},
        {"dvec2", "GLSL ES 3.00 has no double precision"},
        {"dvec3", "GLSL ES 3.00 has no double precision"},
        {"dvec4", "GLSL ES 3.00 has no double precision"},
        {"dmat3", "GLSL ES 3.00 has no double precision"},
        {"dmat4", "GLSL ES 3.00 has no double precision"},
        {"gl_PrimitiveID", "GLSL ES 3.00 has no primitive id"},
        {"gl_ClipDistance", "GLSL ES 3.00 has no user clip planes"},
        {"subroutine", "GLSL ES 3.00 has no subroutines"},
        {"sampler1D", "GLSL ES 3.00 has no 1D textures"},
        {"samplerBuffer", "GLSL ES 3.00 has no buffer textures"},
        {"gl_FragColor", "GLSL 3.30 core has no gl_FragColor either: declare `out vec4`"},
    };
    return M;
}

} // namespace

EsTranslation toGlslEs(std::string_view source, EsStage stage) {
    EsTranslation out;
    std::vector<Token> t = tokenize(source);
    // Significant tokens (not space, not comment), as indices into t.
    std::vector<std::size_t> sig;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i].kind != Token::Kind::Space && t[i].kind != Token::Kind::Comment)
            sig.push_back(i);
    auto at = [&](std::ptrdiff_t k) -> const std::string& {
        static const std::string NONE;
        return k >= 0 && std::size_t(k) < sig.size() ? t[sig[std::size_t(k)]].text : NONE;
    };
    auto fail = [&](std::string why, int line) {
        out.ok = false;
        out.why = std::move(why);
        out.line = line;
        return out;
    };

    // The version line.
    int versionLine = 0;
    std::size_t versionToken = t.size();
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i].kind == Token::Kind::Space || t[i].kind == Token::Kind::Comment)
            continue;
        if (t[i].kind == Token::Kind::Directive && t[i].text.rfind("#version", 0) == 0) {
            versionToken = i;
            versionLine = t[i].line;
        }
        break;
    }
    if (versionToken == t.size())
        return fail("no #version line first: the page takes the course's GLSL, #version 330 core "
                    "(or 400 to 460)",
                    1);
    {
        static const std::regex VERSION(R"(#version\s+(\d+)\s*(\w*)\s*)");
        std::smatch m;
        std::string v = t[versionToken].text;
        if (const auto c = v.find("//"); c != std::string::npos)
            v = v.substr(0, c);
        if (!std::regex_match(v, m, VERSION))
            return fail("the #version line is not read: " + v, versionLine);
        const int number = std::stoi(m[1]);
        if (number == 300 && m[2] == "es") {
            // Already GLSL ES 3.00: as it is.
        } else if (number < 330 || number > 460 || (m[2] != "" && m[2] != "core")) {
            return fail("#version " + std::string(m[1]) + " " + std::string(m[2]) +
                            ": the page takes #version 330 core to 460 core",
                        versionLine);
        }
        // GLSL ES 3.00 takes nothing before the version line, not even a comment (ANGLE:
        // "#version directive must occur on the first line"): a comment above it moves below.
        t[versionToken].text = versionLine == 1
                                   ? "#version 300 es\nprecision highp float;\nprecision highp int;"
                                   : "precision highp float;\nprecision highp int;";
    }

    // Integer-typed variables and the stage's functions' parameter types.
    std::set<std::string> ints;
    std::map<std::string, std::vector<bool>> intParameters; // function -> parameter k is int
    for (std::size_t k = 0; k < sig.size(); ++k) {
        const std::string& w = at(std::ptrdiff_t(k));
        if (const auto u = untranslatable().find(w); u != untranslatable().end())
            return fail(w + ": " + u->second, t[sig[k]].line);
        if (t[sig[k]].kind == Token::Kind::Directive && w.rfind("#extension", 0) == 0) {
            t[sig[k]].text = ""; // desktop extensions mean nothing to WebGL2
            continue;
        }
        if ((w == "in" || w == "out") && t[sig[k]].kind == Token::Kind::Identifier &&
            t[sig[k + 1 < sig.size() ? k + 1 : k]].kind == Token::Kind::Identifier &&
            at(std::ptrdiff_t(k) + 2) == "{")
            return fail(w + " " + at(std::ptrdiff_t(k) + 1) +
                            " { ... }: GLSL ES 3.00 has no interface blocks between the stages",
                        t[sig[k]].line);
        if (isIntType(w)) {
            // int a, b = 2, c[3]; int f(...); (int n, ...)
            int depth = 0;
            bool name = true;
            for (std::size_t j = k + 1; j < sig.size(); ++j) {
                const std::string& x = at(std::ptrdiff_t(j));
                if (x == "(" || x == "[")
                    ++depth;
                else if (x == ")" || x == "]") {
                    if (--depth < 0)
                        break;
                } else if (depth == 0 && (x == ";" || x == "{"))
                    break;
                else if (depth == 0 && x == ",")
                    name = true;
                else if (depth == 0 && x == "=")
                    name = false;
                else if (name && depth == 0 && t[sig[j]].kind == Token::Kind::Identifier) {
                    ints.insert(x);
                    name = false;
                    if (at(std::ptrdiff_t(j) + 1) == "(") // a function returning an int
                        break;
                }
            }
        }
        // A function's definition or prototype: TYPE NAME ( params )
        if (isType(w) && t[sig[k]].kind == Token::Kind::Identifier && k + 2 < sig.size() &&
            t[sig[k + 1]].kind == Token::Kind::Identifier && at(std::ptrdiff_t(k) + 2) == "(") {
            std::vector<bool> params;
            bool isInt = false, any = false;
            for (std::size_t j = k + 3; j < sig.size() && at(std::ptrdiff_t(j)) != ")"; ++j) {
                const std::string& x = at(std::ptrdiff_t(j));
                if (x == ",") {
                    params.push_back(isInt);
                    isInt = any = false;
                } else {
                    any = true;
                    isInt = isInt || isIntType(x);
                }
            }
            if (any)
                params.push_back(isInt);
            intParameters[at(std::ptrdiff_t(k) + 1)] = params;
        }
    }

    // Each integer literal: an integer where the context wants one, otherwise a float.
    struct Open {
        std::string bracket; // "(" or "["
        std::string before;  // the significant token before it
        int argument = 0;    // the argument it is at (a call's commas)
    };
    std::vector<Open> open;
    std::vector<std::size_t> dropLayout; // tokens of layout(location) on varyings
    std::set<std::ptrdiff_t> decidedInt; // literals kept as integers
    int braces = 0;
    bool pendingInt = false, returnsInt = false;
    for (std::size_t k = 0; k < sig.size(); ++k) {
        const std::string& w = at(std::ptrdiff_t(k));
        const auto kk = std::ptrdiff_t(k);
        // The function being read returns an integer: `return 0;` in it stays one.
        if (braces == 0 && isType(w) && k + 2 < sig.size() &&
            t[sig[k + 1]].kind == Token::Kind::Identifier && at(kk + 2) == "(")
            pendingInt = isIntType(w);
        if (w == "{" && braces++ == 0)
            returnsInt = pendingInt;
        if (w == "}" && braces > 0 && --braces == 0)
            returnsInt = pendingInt = false;
        if (w == "(" || w == "[") {
            open.push_back({w, at(kk - 1), 0});
            continue;
        }
        if (w == ")" || w == "]") {
            if (!open.empty())
                open.pop_back();
            continue;
        }
        if (w == "," && !open.empty()) {
            ++open.back().argument;
            continue;
        }
        // layout(location = N) on a varying: dropped.
        if (w == "layout" && at(kk + 1) == "(") {
            std::size_t close = k + 1;
            bool location = false;
            while (close < sig.size() && at(std::ptrdiff_t(close)) != ")") {
                location = location || at(std::ptrdiff_t(close)) == "location";
                ++close;
            }
            std::size_t q = close + 1;
            while (q < sig.size() &&
                   (at(std::ptrdiff_t(q)) == "flat" || at(std::ptrdiff_t(q)) == "smooth" ||
                    at(std::ptrdiff_t(q)) == "centroid"))
                ++q;
            const std::string& storage = at(std::ptrdiff_t(q));
            const bool varying = (stage == EsStage::Vertex && storage == "out") ||
                                 (stage == EsStage::Fragment && storage == "in");
            if (location && varying && close < sig.size())
                for (std::size_t j = sig[k]; j <= sig[close]; ++j)
                    dropLayout.push_back(j); // the spaces between its tokens too
            continue;
        }
        if (t[sig[k]].kind != Token::Kind::Number || !isDecimalInt(w))
            continue;
        bool integer = false;
        if (!open.empty() && open.back().bracket == "[")
            integer = true; // an index or an array's size
        if (!open.empty() && open.back().bracket == "(") {
            const Open& o = open.back();
            if (o.before == "layout" || isIntType(o.before))
                integer = true;
            if (const auto f = intParameters.find(o.before);
                f != intParameters.end() && std::size_t(o.argument) < f->second.size() &&
                f->second[std::size_t(o.argument)])
                integer = true;
        }
        // A neighbour that is an integer: `mode == 0`, `0 < i`, `i + 1`, `-1 * k`.
        std::ptrdiff_t left = kk - 1;
        if (at(left) == "-" || at(left) == "+") { // a sign, when what is before it is no operand
            const std::string& b = at(left - 1);
            if (isOperator(b) || b == "(" || b == "," || b == "?" || b == ":" || b == "return")
                left = left - 1;
        }
        const std::string& op = at(left);
        if (isOperator(op) &&
            (ints.count(at(left - 1)) || isIntegerOnlyOperator(op) || decidedInt.count(left - 1) ||
             (at(left - 1) == "]" && ints.count(at(left - 4)))))
            integer = true;
        if (isOperator(at(kk + 1)) && (ints.count(at(kk + 2)) || isIntegerOnlyOperator(at(kk + 1))))
            integer = true;
        if (at(kk - 1) == "case")
            integer = true;
        // An assignment to an integer variable: `i = (i * 7 + 1) % 1000;`.
        for (std::ptrdiff_t b = kk - 1; b >= 0; --b) {
            const std::string& x = at(b);
            if (x == ";" || x == "{" || x == "}" || x == ",")
                break;
            if ((x == "=" || x == "+=" || x == "-=" || x == "*=" || x == "/=") &&
                ints.count(at(b - 1)) &&
                (b < 2 || at(b - 2) == ";" || at(b - 2) == "{" || at(b - 2) == "}" ||
                 at(b - 2) == ")")) {
                integer = true;
                break;
            }
        }
        // A declaration of an integer type: the statement starts with one.
        for (std::ptrdiff_t b = kk - 1; b >= 0; --b) {
            const std::string& x = at(b);
            if (x == ";" || x == "{" || x == "}" || (x == "(" && at(b - 1) == "for"))
                break;
            if (x == "return") {
                integer = integer || (returnsInt && open.empty());
                break;
            }
            if (x == "=" || x == "==")
                continue;
            if (isIntType(x) && (b == 0 || at(b - 1) == ";" || at(b - 1) == "{" ||
                                 at(b - 1) == "}" || at(b - 1) == "(" || at(b - 1) == "const" ||
                                 at(b - 1) == "uniform" || at(b - 1) == "flat")) {
                // Only the declaration's own initialiser, not a call's argument inside it.
                integer = integer || open.empty() || open.back().before == "for";
                break;
            }
        }
        if (!integer) {
            t[sig[k]].text = w + ".0";
            ++out.literalsConverted;
        } else {
            decidedInt.insert(kk);
        }
    }
    for (std::size_t j : dropLayout)
        if (t[j].text.find('\n') == std::string::npos) // lines stay where they were
            t[j].text = "";

    if (versionLine > 1)
        out.text = "#version 300 es\n";
    for (const Token& x : t)
        out.text += x.text;
    // Lines: two added after the version line (and the version line first, when the student's
    // had lines above it: those are one line down).
    int lines = 1;
    for (char c : out.text)
        lines += c == '\n';
    out.lineOf.assign(std::size_t(lines) + 1, 0);
    for (int l = 1; l <= lines; ++l)
        out.lineOf[std::size_t(l)] = versionLine > 1 && l == 1 ? versionLine
                                     : versionLine > 1 && l <= versionLine
                                         ? l - 1
                                         : (l <= versionLine ? l : std::max(versionLine, l - 2));
    out.ok = true;
    return out;
}

std::string mapCompileLog(std::string_view log, const EsTranslation& t, const std::string& name) {
    static const std::regex AT(R"(\b0:(\d+))");
    const std::string s(log);
    std::string out;
    std::sregex_iterator it(s.begin(), s.end(), AT), end;
    std::size_t cursor = 0;
    for (; it != end; ++it) {
        const std::smatch& m = *it;
        out.append(s, cursor, std::size_t(m.position(0)) - cursor);
        const int l = std::stoi(m[1]);
        const int mapped = l > 0 && std::size_t(l) < t.lineOf.size() ? t.lineOf[std::size_t(l)] : l;
        out += name + ":" + std::to_string(mapped);
        cursor = std::size_t(m.position(0) + m.length(0));
    }
    out.append(s, cursor, std::string::npos);
    return out;
}

} // namespace llum::glsl
