// The light's roles found by how the source uses a uniform whose name says nothing
// (docs/check.md, "Names"): `punt` subtracted from the vertex's position is the light's
// position, `intensitat` multiplying kd the light's colour, `entorn` multiplying ka the
// ambient light. A reading of the source text, not a GLSL compiler: it follows plain
// copies (`fmatdiff = matdiff`, `vec4 p = view * vec4(punt, 1.0)`), the varyings that carry
// them between the stages (one name in both) and a function's parameters (`Difus(N, L, I)`).
#include "llum/check/Check.h"

#include "CheckInternal.h"

#include "llum/gl/GlApi.h" // the GL enums (OpenGL ES 3.0's on the page)

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace llum::check {

namespace {

struct Token {
    std::string text;
    bool identifier = false;
};

std::string withoutComments(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.compare(i, 2, "//") == 0) {
            while (i < s.size() && s[i] != '\n')
                ++i;
            out += '\n';
        } else if (s.compare(i, 2, "/*") == 0) {
            const std::size_t end = s.find("*/", i + 2);
            i = end == std::string::npos ? s.size() : end + 1;
            out += ' ';
        } else {
            out += s[i];
        }
    }
    return out;
}

bool identStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool identChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Identifiers, numbers (one token each) and single punctuation characters; `.xyz` swizzles
// and `#` lines are dropped (a swizzle keeps the variable it selects from).
std::vector<Token> tokens(const std::string& source) {
    const std::string s = withoutComments(source);
    std::vector<Token> out;
    for (std::size_t i = 0; i < s.size();) {
        const char c = s[i];
        if (c == '#') {
            while (i < s.size() && s[i] != '\n')
                ++i;
        } else if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else if (identStart(c)) {
            std::size_t j = i;
            while (j < s.size() && identChar(s[j]))
                ++j;
            out.push_back({s.substr(i, j - i), true});
            i = j;
        } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                   (c == '.' && i + 1 < s.size() &&
                    std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
            std::size_t j = i;
            while (j < s.size() && (identChar(s[j]) || s[j] == '.'))
                ++j;
            out.push_back({s.substr(i, j - i), false});
            i = j;
        } else if (c == '.' && i + 1 < s.size() && identStart(s[i + 1])) {
            std::size_t j = i + 1;
            while (j < s.size() && identChar(s[j]))
                ++j;
            i = j; // a swizzle or a member: the variable before it stands for it
        } else {
            out.push_back({std::string(1, c), false});
            ++i;
        }
    }
    return out;
}

using Statement = std::vector<Token>;

std::vector<Statement> statements(const std::vector<Token>& all) {
    std::vector<Statement> out(1);
    for (const Token& t : all) {
        if (t.text == ";" || t.text == "{" || t.text == "}") {
            if (!out.back().empty())
                out.emplace_back();
            continue;
        }
        out.back().push_back(t);
    }
    return out;
}

const std::set<std::string>& typeWords() {
    static const std::set<std::string> w = {"float",   "int",  "uint",  "bool",    "vec2",
                                            "vec3",    "vec4", "mat3",  "mat4",    "const",
                                            "in",      "out",  "inout", "uniform", "highp",
                                            "mediump", "lowp", "flat",  "smooth",  "noperspective"};
    return w;
}

// Names that stand for one another: a copy's target and source, a parameter and the
// arguments passed to it. Union-find over names.
class Aliases {
  public:
    // Iterative, with the path compressed after: a chain of copies as long as the text
    // (`b0=b1;b1=b2;...`, 84,000 links) once overflowed the stack recursing.
    std::string root(const std::string& n) {
        std::string r = n;
        for (auto it = parent_.find(r); it != parent_.end() && it->second != r;
             it = parent_.find(r))
            r = it->second;
        for (std::string k = n; k != r;) {
            auto it = parent_.find(k);
            k = it->second;
            it->second = r;
        }
        return r;
    }
    void join(const std::string& a, const std::string& b) {
        const std::string ra = root(a), rb = root(b);
        if (ra != rb)
            parent_[ra] = rb;
    }
    bool same(const std::string& a, const std::string& b) { return root(a) == root(b); }

  private:
    std::map<std::string, std::string> parent_;
};

// `[qualifiers type] X = RHS` where RHS is a copy of one name: that name alone, or in type
// constructors and products with matrices (`view * vec4(punt, 1.0)`, `vec3(x)`): X and it.
void joinCopies(const std::vector<Statement>& all, const std::set<std::string>& matrices,
                Aliases& a) {
    for (const Statement& st : all) {
        const auto eq =
            std::find_if(st.begin(), st.end(), [](const Token& t) { return t.text == "="; });
        if (eq == st.end() || eq == st.begin() || !(eq - 1)->identifier)
            continue;
        if (eq + 1 != st.end() && (eq + 1)->text == "=")
            continue; // ==
        const std::string target = (eq - 1)->text;
        std::string source;
        bool copy = true;
        for (auto t = eq + 1; t != st.end() && copy; ++t) {
            if (t->identifier) {
                if (typeWords().count(t->text) || matrices.count(t->text))
                    continue;
                copy = source.empty() || source == t->text;
                source = t->text;
            } else if (t->text != "(" && t->text != ")" && t->text != "*" && t->text != "," &&
                       !std::isdigit(static_cast<unsigned char>(t->text[0])) && t->text != ".") {
                copy = false;
            }
        }
        if (copy && !source.empty())
            a.join(target, source);
    }
}

// Bounds on what one declaration's parameters and one call's arguments may span, in tokens.
constexpr std::size_t MAX_PARAMETER_TOKENS = 256;
constexpr std::size_t MAX_CALL_TOKENS = 4096;

// A function's parameters and the plain names passed to them at each call.
void joinParameters(const std::vector<Token>& all, Aliases& a) {
    std::map<std::string, std::vector<std::string>> parameters;
    for (std::size_t i = 0; i + 2 < all.size(); ++i) {
        // TYPE NAME ( ... ) {
        if (!typeWords().count(all[i].text) && all[i].text != "void")
            continue;
        if (!all[i + 1].identifier || all[i + 2].text != "(")
            continue;
        std::vector<std::string> names;
        std::size_t j = i + 3;
        std::string last;
        // A parameter list is short: a declaration-like run with no `)` near is not one (and
        // scanning to the end from each would be quadratic in the text).
        const std::size_t end = std::min(all.size(), j + MAX_PARAMETER_TOKENS);
        for (; j < end && all[j].text != ")"; ++j) {
            if (all[j].text == ",") {
                names.push_back(last);
                last.clear();
            } else if (all[j].identifier && !typeWords().count(all[j].text)) {
                last = all[j].text;
            }
        }
        if (j == end && j < all.size())
            continue;
        if (!last.empty())
            names.push_back(last);
        if (j + 1 < all.size() && all[j + 1].text == "{")
            parameters[all[i + 1].text] = names;
    }
    for (std::size_t i = 0; i + 1 < all.size(); ++i) {
        const auto f = parameters.find(all[i].text);
        if (f == parameters.end() || all[i + 1].text != "(" ||
            (i > 0 && (typeWords().count(all[i - 1].text) || all[i - 1].text == "void")))
            continue;
        // The arguments, split at the call's own commas.
        std::vector<std::vector<const Token*>> args(1);
        int depth = 0;
        const std::size_t end = std::min(all.size(), i + 2 + MAX_CALL_TOKENS);
        for (std::size_t j = i + 2; j < end; ++j) {
            const std::string& t = all[j].text;
            if (t == "(") {
                ++depth;
            } else if (t == ")") {
                if (depth-- == 0)
                    break;
            } else if (t == "," && depth == 0) {
                args.emplace_back();
                continue;
            }
            args.back().push_back(&all[j]);
        }
        for (std::size_t k = 0; k < args.size() && k < f->second.size(); ++k)
            if (args[k].size() == 1 && args[k][0]->identifier)
                a.join(f->second[k], args[k][0]->text);
    }
}

// The operands of a statement's products and differences, each group (the statement, the
// inside of each pair of parentheses) on its own: the names at the group's own level.
struct Group {
    std::vector<std::vector<std::string>> products; // split at + - , = ? : < >
    // A top-level binary minus: the names of the operand on each side.
    std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> differences;
};

// Returns the names at the group's own level; a type constructor's or a plain parenthesis'
// names also count in the term around it (`vec3(view * vec4(p, 1.0)) - v`: p is subtracted
// from), a call's do not (`dot(N, L) * kd`: neither N nor L is multiplied by kd).
// Deeper parentheses than this are read as one group (what a compiler accepts is far less
// deep; the limit keeps the recursion's stack small whatever the text).
constexpr int MAX_DEPTH = 64;

std::vector<std::string> groups(const Statement& st, std::size_t& i, std::vector<Group>& out,
                                int depth = 0) {
    Group g;
    std::vector<std::vector<std::string>> terms(1);
    std::vector<char> separators; // what came before each term
    separators.push_back(' ');
    std::vector<std::string> names;
    while (i < st.size()) {
        const std::string& t = st[i].text;
        if (t == "(" && depth < MAX_DEPTH) {
            const bool call = i > 0 && st[i - 1].identifier && !typeWords().count(st[i - 1].text);
            ++i;
            std::vector<std::string> inner = groups(st, i, out, depth + 1);
            if (!call) {
                terms.back().insert(terms.back().end(), inner.begin(), inner.end());
                names.insert(names.end(), inner.begin(), inner.end());
            }
            continue;
        }
        if (t == ")") {
            ++i;
            break;
        }
        if (t == "+" || t == "-" || t == "," || t == "=" || t == "?" || t == ":" || t == "<" ||
            t == ">" || t == "&" || t == "|" || t == "!") {
            terms.emplace_back();
            separators.push_back(t[0]);
        } else if (st[i].identifier && !typeWords().count(t) &&
                   !(i + 1 < st.size() && st[i + 1].text == "(")) {
            terms.back().push_back(t);
            names.push_back(t);
        }
        ++i;
    }
    for (std::size_t k = 0; k < terms.size(); ++k) {
        g.products.push_back(terms[k]);
        if (separators[k] == '-' && k > 0 && !terms[k - 1].empty() && !terms[k].empty())
            g.differences.push_back({terms[k - 1], terms[k]});
    }
    out.push_back(std::move(g));
    return names;
}

std::vector<Group> allGroups(const std::vector<Statement>& all) {
    std::vector<Group> out;
    for (const Statement& st : all) {
        std::size_t i = 0;
        while (i < st.size())
            groups(st, i, out);
    }
    return out;
}

constexpr std::size_t MAX_TOKENS = 1000000, MAX_CANDIDATES = 64;

} // namespace

void mapByUse(Interface& interface, const std::string& vertexSource,
              const std::string& fragmentSource) {
    auto isMissing = [&](const char* role) {
        return std::find(interface.missing.begin(), interface.missing.end(), role) !=
               interface.missing.end();
    };
    if (!isMissing("posFocus") && !isMissing("If") && !isMissing("Ia"))
        return;
    const std::vector<Token> vs = tokens(vertexSource), fs = tokens(fragmentSource);
    // What a shader of the course holds is a few thousand tokens; the reading below costs
    // tokens x candidate uniforms, so a text far bigger (two files of 1 MiB hold about this
    // many), or far more candidates, is not read
    // (the roles stay missing, as for a shader whose use says nothing).
    if (vs.size() + fs.size() > MAX_TOKENS || interface.leftover.size() > MAX_CANDIDATES)
        return;
    std::vector<Token> both = vs;
    both.insert(both.end(), fs.begin(), fs.end());
    const std::vector<Statement> st = statements(both);

    std::set<std::string> matrices;
    for (const RoleBinding& b : interface.bound)
        if (b.variable.type == GL_FLOAT_MAT4 || b.variable.type == GL_FLOAT_MAT3)
            matrices.insert(b.variable.name);
    Aliases alias;
    joinCopies(st, matrices, alias);
    joinParameters(vs, alias);
    joinParameters(fs, alias);
    // Each name of the groups as its root, once (the loops below compare roots: candidates x
    // names, not candidates x names x a root's walk).
    std::vector<Group> gs = allGroups(st);
    for (Group& g : gs) {
        for (auto& p : g.products)
            for (std::string& n : p)
                n = alias.root(n);
        for (auto& [left, right] : g.differences) {
            for (std::string& n : left)
                n = alias.root(n);
            for (std::string& n : right)
                n = alias.root(n);
        }
    }

    auto boundName = [&](const char* role) -> std::string {
        const RoleBinding* b = interface.find(role);
        return b ? b->variable.name : std::string();
    };
    const std::string kd = boundName("matdiff"), ks = boundName("matspec"),
                      ka = boundName("matamb"), vertex = boundName("vertex");
    // `names`: roots already.
    auto in = [&](const std::vector<std::string>& names, const std::string& of) {
        if (of.empty())
            return false;
        const std::string r = alias.root(of);
        return std::find(names.begin(), names.end(), r) != names.end();
    };
    // A name that holds the vertex's position in some space: the attribute, or a name
    // assigned from an expression of it (VSCO = view * TG * vec4(vertex, 1.0)).
    std::set<std::string> positions;
    if (!vertex.empty())
        positions.insert(alias.root(vertex));
    for (const Statement& s : st) {
        const auto eq =
            std::find_if(s.begin(), s.end(), [](const Token& t) { return t.text == "="; });
        if (eq == s.end() || eq == s.begin() || !(eq - 1)->identifier ||
            std::any_of(eq + 1, s.end(), [](const Token& x) { return x.text == "-"; }))
            continue;
        for (auto t = eq + 1; t != s.end(); ++t)
            if (t->identifier && positions.count(alias.root(t->text))) {
                positions.insert(alias.root((eq - 1)->text));
                break;
            }
    }
    auto holdsPosition = [&](const std::vector<std::string>& names) { // roots already
        return std::any_of(names.begin(), names.end(),
                           [&](const std::string& n) { return positions.count(n) > 0; });
    };

    struct Use {
        bool colour = false, ambient = false, position = false;
    };
    std::vector<std::pair<ActiveVariable, Use>> found;
    for (const ActiveVariable& u : interface.leftover) {
        if (u.size != 1 || u.name.find('[') != std::string::npos ||
            (u.type != GL_FLOAT_VEC3 && u.type != GL_FLOAT_VEC4))
            continue;
        Use use;
        for (const Group& g : gs) {
            for (const auto& p : g.products) {
                if (!in(p, u.name))
                    continue;
                use.colour |= u.type == GL_FLOAT_VEC3 && (in(p, kd) || in(p, ks));
                use.ambient |= u.type == GL_FLOAT_VEC3 && in(p, ka);
            }
            for (const auto& [left, right] : g.differences)
                use.position |= !observerLike(u) && ((in(left, u.name) && holdsPosition(right)) ||
                                                     (in(right, u.name) && holdsPosition(left)));
        }
        found.push_back({u, use});
    }
    auto bind = [&](const char* role, bool Use::*which) {
        if (!isMissing(role))
            return;
        const ActiveVariable* hit = nullptr;
        for (const auto& [u, use] : found) {
            const int roles = int(use.colour) + int(use.ambient) + int(use.position);
            if (!(use.*which) || roles != 1)
                continue; // used as two things: not a role llum can tell
            if (hit)
                return; // two uniforms used the same way: neither
            hit = &u;
        }
        if (!hit)
            return;
        RoleBinding b{role, *hit, false, "", {}, true};
        interface.bound.push_back(b);
        std::erase(interface.missing, std::string(role));
        const std::string name = hit->name;
        std::erase_if(interface.unmapped, [&](const std::string& s) {
            return s.rfind("uniform " + name + " (", 0) == 0;
        });
        std::erase_if(interface.leftover, [&](const ActiveVariable& v) { return v.name == name; });
    };
    bind("posFocus", &Use::position);
    bind("If", &Use::colour);
    bind("Ia", &Use::ambient);
}

} // namespace llum::check
