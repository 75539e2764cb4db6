#include "llum/glsl/Lexer.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace llum::glsl {

namespace {

bool identStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool identChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

} // namespace

Tokens::Tokens(std::string_view text) : text_(text) {
    lineStarts_.push_back(0);
    std::size_t i = 0;
    int line = 1;
    std::size_t lineStart = 0;
    bool lineHasToken = false; // a '#' starts a directive only at a line's start
    int depth = 0;
    const std::size_t n = text.size();
    auto newline = [&](std::size_t at) {
        ++line;
        lineStart = at + 1;
        lineStarts_.push_back(lineStart);
        lineHasToken = false;
    };
    while (i < n) {
        const char c = text[i];
        if (c == '\n') {
            newline(i);
            ++i;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++i;
            continue;
        }
        if (c == '\\' && i + 1 < n && (text[i + 1] == '\n' || text[i + 1] == '\r')) {
            ++i; // a line continuation outside a directive: nothing
            continue;
        }
        if (c == '/' && i + 1 < n && text[i + 1] == '/') {
            while (i < n && text[i] != '\n')
                ++i;
            continue;
        }
        if (c == '/' && i + 1 < n && text[i + 1] == '*') {
            i += 2;
            while (i < n && !(text[i] == '*' && i + 1 < n && text[i + 1] == '/')) {
                if (text[i] == '\n')
                    newline(i);
                ++i;
            }
            i = std::min(n, i + 2);
            continue;
        }
        const std::size_t begin = i;
        const int column = int(i - lineStart) + 1;
        const int startLine = line;
        Token::Kind kind = Token::Kind::Punct;
        if (c == '#' && !lineHasToken) {
            kind = Token::Kind::Directive;
            while (i < n && text[i] != '\n') {
                if (text[i] == '\\' && i + 1 < n && text[i + 1] == '\n') {
                    newline(i + 1);
                    i += 2;
                    continue;
                }
                if (text[i] == '/' && i + 1 < n && text[i + 1] == '/')
                    break; // a comment ends the directive's text
                ++i;
            }
            tokens_.push_back({kind, begin, i, startLine, column});
            lineHasToken = true;
            continue;
        }
        if (identStart(c)) {
            kind = Token::Kind::Identifier;
            while (i < n && identChar(text[i]))
                ++i;
        } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                   (c == '.' && i + 1 < n &&
                    std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
            kind = Token::Kind::Number;
            while (i < n && (identChar(text[i]) || text[i] == '.' ||
                             ((text[i] == '+' || text[i] == '-') &&
                              (text[i - 1] == 'e' || text[i - 1] == 'E'))))
                ++i;
        } else {
            static const char* twos[] = {"++", "--", "+=", "-=", "*=", "/=", "%=", "==", "!=", "<=",
                                         ">=", "&&", "||", "^^", "<<", ">>", "&=", "|=", "^="};
            ++i;
            for (const char* t : twos)
                if (c == t[0] && i < n && text[i] == t[1]) {
                    ++i;
                    break;
                }
            if (c == '(' || c == '[' || c == '{')
                maxNesting_ = std::max(maxNesting_, ++depth);
            else if (c == ')' || c == ']' || c == '}')
                depth = std::max(0, depth - 1);
        }
        tokens_.push_back({kind, begin, i, startLine, column});
        lineHasToken = true;
    }
}

std::size_t Tokens::offset(int line, int column) const {
    if (line < 1)
        return 0;
    if (std::size_t(line) > lineStarts_.size())
        return text_.size();
    return std::min(text_.size(),
                    lineStarts_[std::size_t(line - 1)] + std::size_t(std::max(column, 1) - 1));
}

std::size_t Tokens::at(int line, int column) const {
    const std::size_t off = offset(line, column);
    const auto it = std::lower_bound(tokens_.begin(), tokens_.end(), off,
                                     [](const Token& t, std::size_t o) { return t.end <= o; });
    return std::size_t(it - tokens_.begin());
}

std::size_t macroExpansionBound(const Tokens& tokens, std::size_t cap) {
    // name -> the identifiers of its body and its own length in tokens.
    struct Macro {
        std::vector<std::string> names;
        std::size_t length = 0;
    };
    std::map<std::string, Macro> macros;
    for (const Token& t : tokens.all()) {
        if (t.kind != Token::Kind::Directive)
            continue;
        const std::string_view d = tokens.text(t);
        std::size_t i = 1;
        auto skipSpace = [&] {
            while (i < d.size() &&
                   (d[i] == ' ' || d[i] == '\t' || d[i] == '\\' || d[i] == '\n' || d[i] == '\r'))
                ++i;
        };
        skipSpace();
        if (d.substr(i, 6) != "define")
            continue;
        i += 6;
        skipSpace();
        const std::size_t nameBegin = i;
        while (i < d.size() && identChar(d[i]))
            ++i;
        Macro m;
        const std::string name(d.substr(nameBegin, i - nameBegin));
        while (i < d.size()) {
            if (identStart(d[i])) {
                const std::size_t b = i;
                while (i < d.size() && identChar(d[i]))
                    ++i;
                m.names.emplace_back(d.substr(b, i - b));
                ++m.length;
            } else {
                if (d[i] != ' ' && d[i] != '\t')
                    ++m.length;
                ++i;
            }
        }
        macros[name] = std::move(m);
    }
    if (macros.empty())
        return 0;
    // size(m) = length(m) + the sizes of the macros it names (an upper bound: a name's own
    // token counted twice), by a depth-first walk with an explicit stack; a macro never
    // expands inside itself, so a cycle adds nothing. Saturates at cap.
    std::map<std::string, std::size_t> size;
    std::map<std::string, bool> open; // on the walk's stack
    std::size_t worst = 0;
    for (const auto& root : macros) {
        if (size.count(root.first))
            continue;
        struct Frame {
            const std::string* name;
            const Macro* macro;
            std::size_t next = 0, sum = 0;
        };
        std::vector<Frame> stack{{&root.first, &root.second, 0, root.second.length}};
        open[root.first] = true;
        while (!stack.empty()) {
            Frame& f = stack.back();
            if (f.next < f.macro->names.size()) {
                const std::string& ref = f.macro->names[f.next++];
                const auto m = macros.find(ref);
                if (m == macros.end() || open[ref])
                    continue;
                if (const auto s = size.find(ref); s != size.end()) {
                    f.sum = std::min(cap, f.sum + s->second);
                    continue;
                }
                open[ref] = true;
                stack.push_back({&m->first, &m->second, 0, m->second.length});
                continue;
            }
            const std::size_t done = f.sum;
            size[*f.name] = done;
            open[*f.name] = false;
            worst = std::max(worst, done);
            stack.pop_back();
            if (!stack.empty())
                stack.back().sum = std::min(cap, stack.back().sum + done);
        }
    }
    return worst;
}

std::string withoutLineDirectives(std::string_view text) {
    std::string out(text);
    const Tokens tokens(text);
    for (const Token& t : tokens.all()) {
        if (t.kind != Token::Kind::Directive)
            continue;
        std::string_view d = tokens.text(t);
        std::size_t i = 1;
        while (i < d.size() && (d[i] == ' ' || d[i] == '\t'))
            ++i;
        if (d.substr(i, 4) == "line" && (i + 4 == d.size() || !identChar(d[i + 4])))
            for (std::size_t k = t.begin; k < t.end; ++k)
                if (out[k] != '\n')
                    out[k] = ' ';
    }
    return out;
}

} // namespace llum::glsl
