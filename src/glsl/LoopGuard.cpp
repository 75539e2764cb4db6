#include "llum/glsl/LoopGuard.h"

#include <cctype>

namespace llum::glsl {

namespace {

bool identifierChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Past a comment at i ("//" or "/*"), or i itself when there is none.
std::size_t skipComment(const std::string& s, std::size_t i) {
    if (s.compare(i, 2, "//") == 0) {
        const std::size_t e = s.find('\n', i);
        return e == std::string::npos ? s.size() : e;
    }
    if (s.compare(i, 2, "/*") == 0) {
        const std::size_t e = s.find("*/", i + 2);
        return e == std::string::npos ? s.size() : e + 2;
    }
    return i;
}

// Past a preprocessor line starting at i (its continuation lines too).
std::size_t skipDirective(const std::string& s, std::size_t i) {
    while (i < s.size() && s[i] != '\n') {
        if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '\n')
            ++i;
        ++i;
    }
    return i;
}

// The matching ')' of the '(' at `open`, and the top-level ';'s between them; npos when it
// has none.
std::size_t closing(const std::string& s, std::size_t open, std::size_t semicolons[2]) {
    int depth = 0, found = 0;
    for (std::size_t i = open; i < s.size();) {
        if (const std::size_t c = skipComment(s, i); c != i) {
            i = c;
            continue;
        }
        if (s[i] == '(')
            ++depth;
        else if (s[i] == ')' && --depth == 0)
            return i;
        else if (s[i] == ';' && depth == 1 && found < 2)
            semicolons[found++] = i;
        ++i;
    }
    return std::string::npos;
}

} // namespace

GuardedStage guardLoops(const std::string& es, int limit) {
    static const std::string PRECISION = "precision highp int;";
    GuardedStage out;
    const std::size_t decl = es.find(PRECISION);
    if (decl == std::string::npos) {
        out.text = es;
        return out;
    }
    const std::string test = "llumLoop() && ";
    std::string text;
    text.reserve(es.size() + 256);
    bool lineStart = true;
    std::size_t i = 0;
    while (i < es.size()) {
        if (const std::size_t c = skipComment(es, i); c != i) {
            text.append(es, i, c - i);
            i = c;
            continue;
        }
        const char ch = es[i];
        if (lineStart && ch == '#') {
            const std::size_t e = skipDirective(es, i);
            text.append(es, i, e - i);
            i = e;
            continue;
        }
        if (ch == '\n')
            lineStart = true;
        else if (!std::isspace(static_cast<unsigned char>(ch)))
            lineStart = false;
        if (!identifierChar(ch) || (i > 0 && identifierChar(es[i - 1]))) {
            text += ch;
            ++i;
            continue;
        }
        std::size_t e = i;
        while (e < es.size() && identifierChar(es[e]))
            ++e;
        const std::string word = es.substr(i, e - i);
        text += word;
        i = e;
        if (word != "for" && word != "while")
            continue;
        std::size_t open = i;
        while (open < es.size() && std::isspace(static_cast<unsigned char>(es[open])))
            ++open;
        std::size_t semicolons[2] = {std::string::npos, std::string::npos};
        const std::size_t close =
            open < es.size() && es[open] == '(' ? closing(es, open, semicolons) : std::string::npos;
        if (close == std::string::npos)
            continue; // not a loop's header: left as it is (the driver says why)
        if (word == "while") {
            text.append(es, i, open + 1 - i);
            text += test + "(";
            text.append(es, open + 1, close - open - 1);
            text += "))";
        } else {
            if (semicolons[1] == std::string::npos)
                continue;
            text.append(es, i, semicolons[0] + 1 - i);
            const std::string condition =
                es.substr(semicolons[0] + 1, semicolons[1] - semicolons[0] - 1);
            const bool empty = condition.find_first_not_of(" \t\r\n") == std::string::npos;
            text += empty ? " llumLoop()" + condition : " " + test + "(" + condition + ")";
            text.append(es, semicolons[1], close + 1 - semicolons[1]);
        }
        i = close + 1;
        ++out.loops;
    }
    if (out.loops == 0) {
        out.text = es;
        return out;
    }
    // The counter and its test, on the precision line (no line moves).
    const std::size_t at = text.find(PRECISION) + PRECISION.size();
    text.insert(at, " int llumTurns = 0; bool llumLoop() { return ++llumTurns <= " +
                        std::to_string(limit) + "; }");
    out.text = std::move(text);
    return out;
}

} // namespace llum::glsl
