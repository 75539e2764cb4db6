// The trace's instrumented copies: the student's text with, after each traced statement,
// `if (C[site] < 16) { put(value, site, part) ... } C[site]++;`, the student's main renamed
// and called from a main of llum's that sets the counters, takes the inputs and writes the
// fragment's facts. The student's own arithmetic is left as written.
#include "llum/glsl/Lexer.h"

#include "llum/glsl/Instrument.h"

#include <algorithm>
#include <map>
#include <set>

namespace llum::glsl {

int TraceSite::firstChunk(std::size_t value) const {
    int n = 0;
    for (std::size_t i = 0; i < value && i < chunks.size(); ++i)
        n += chunks[i];
    return n;
}

int TraceSite::totalChunks() const {
    return firstChunk(chunks.size());
}

namespace {

// A prefix that no identifier of the texts contains.
std::string freshPrefix(const Tokens& tokens, std::string_view other = {}) {
    std::set<std::string> used;
    for (const Token& t : tokens.all())
        if (t.kind == Token::Kind::Identifier || t.kind == Token::Kind::Directive)
            used.insert(std::string(tokens.text(t)));
    const Tokens more(other);
    for (const Token& t : more.all())
        if (t.kind == Token::Kind::Identifier || t.kind == Token::Kind::Directive)
            used.insert(std::string(more.text(t)));
    for (int n = 0;; ++n) {
        const std::string p = n == 0 ? "llumTr_" : "llumTr" + std::to_string(n) + "_";
        bool clash = false;
        for (const std::string& u : used)
            if (u.find(p) != std::string::npos) {
                clash = true;
                break;
            }
        if (!clash)
            return p;
    }
}

// `expr` (a scalar or vector of `rows` components of `basic`) as a vec4.
std::string asVec4(const std::string& expr, int rows, Type::Basic basic) {
    std::string f = expr;
    if (basic != Type::Basic::Float)
        f = rows == 1 ? "float(" + expr + ")" : "vec" + std::to_string(rows) + "(" + expr + ")";
    switch (rows) {
    case 4:
        return f;
    case 3:
        return "vec4(" + f + ", 0.0)";
    case 2:
        return "vec4(" + f + ", 0.0, 0.0)";
    default:
        return "vec4(" + f + ", 0.0, 0.0, 0.0)";
    }
}

// The put() calls of one value `name` of type `t`, parts from `part` on.
std::string puts(const std::string& put, const std::string& name, const Type& t, int site,
                 int& part) {
    std::string out;
    const int elements = std::max(1, t.arraySize);
    for (int e = 0; e < elements; ++e) {
        const std::string base = t.arraySize ? name + "[" + std::to_string(e) + "]" : name;
        for (int c = 0; c < t.columns; ++c) {
            const std::string v = t.columns > 1 ? base + "[" + std::to_string(c) + "]" : base;
            out += put + "(" + asVec4(v, t.rows, t.basic) + ", " + std::to_string(site) + ", " +
                   std::to_string(part++) + "); ";
        }
    }
    return out;
}

// The stage's main, where an instrumented copy renames it; null with `why` said otherwise.
const Function* mainOf(const StageReading& r, std::string& why) {
    if (!r.read) {
        why = r.notes.empty() ? "the stage could not be read" : r.notes.front();
        return nullptr;
    }
    const Function* main = r.function("main");
    if (!main || main->nameBegin == 0 || main->bodyBegin == 0) {
        why = "no main() found";
        return nullptr;
    }
    return main;
}

struct Edit {
    std::size_t begin, end; ///< replaced range (begin == end: an insertion)
    std::string text;
    int order; ///< ties at one place: smaller first
};

Instrumented instrument(const StageReading& r, std::string_view text, int slots,
                        const std::vector<std::string>& activeUniforms, bool fragment,
                        std::string_view vertexText = {}) {
    Instrumented out;
    out.slots = slots;
    const Function* main = mainOf(r, out.why);
    if (!main)
        return out;
    const std::string clean = withoutLineDirectives(text);
    const Tokens tokens(clean);
    const std::string p = freshPrefix(tokens, vertexText);
    out.first = p + "first";
    out.triangle = fragment ? p + "triangle" : "";
    out.mode = p + "mode";
    out.object = p + "object";
    out.watch = p + "watch";
    const std::string put = p + "put", counter = p + "C", k = p + "K";

    std::vector<Edit> edits;
    std::map<int, int> siteOfStatement;
    // Sites after statements.
    for (const Statement& st : r.statements) {
        if (!st.traceable || st.begin >= st.end)
            continue;
        TraceSite site;
        site.statement = st.id;
        if (st.kind == StatementKind::Return) {
            site.variables.push_back(-1);
            site.chunks.push_back(st.returned.chunks());
        } else {
            for (int w : st.writes) {
                const Variable& v = r.variables[std::size_t(w)];
                if (!v.type.traceable())
                    continue;
                site.variables.push_back(w);
                site.chunks.push_back(v.type.chunks());
            }
        }
        if (site.variables.empty())
            continue;
        const int id = int(out.sites.size());
        int part = 0;
        std::string body;
        if (st.kind == StatementKind::Return) {
            body = puts(put, p + "r", st.returned, id, part);
        } else {
            for (int w : site.variables)
                body += puts(put, r.variables[std::size_t(w)].name,
                             r.variables[std::size_t(w)].type, id, part);
        }
        const std::string trace = " if (" + counter + "[" + std::to_string(id) + "] < " +
                                  std::to_string(MAX_SITE_EXECUTIONS) + ") { " + body + "} " +
                                  counter + "[" + std::to_string(id) + "]++;";
        const std::string original(clean.substr(st.begin, st.end - st.begin));
        if (st.kind == StatementKind::Return) {
            // return e;  ->  { T r = e; trace; return r; }
            const std::size_t after = original.find("return") + 6;
            std::string expr = original.substr(after);
            expr = expr.substr(0, expr.rfind(';'));
            edits.push_back({st.begin, st.end,
                             "{ " + st.returned.name + " " + p + "r = " + expr + ";" + trace +
                                 " return " + p + "r; }",
                             0});
        } else if (st.braceable) {
            edits.push_back({st.begin, st.begin, "{ ", 0});
            edits.push_back({st.end, st.end, trace + " }", 1});
        } else {
            edits.push_back({st.end, st.end, trace, 1});
        }
        siteOfStatement[st.id] = id;
        out.sites.push_back(std::move(site));
    }
    // Sites at main's start: what the stage receives.
    std::set<int> readSomewhere;
    for (const Statement& st : r.statements)
        readSomewhere.insert(st.reads.begin(), st.reads.end());
    std::string inputs;
    for (std::size_t v = 0; v < r.variables.size(); ++v) {
        const Variable& var = r.variables[v];
        if (!var.type.traceable() || !readSomewhere.count(int(v)))
            continue;
        const bool uniform = var.storage == Storage::Uniform &&
                             std::find(activeUniforms.begin(), activeUniforms.end(), var.name) !=
                                 activeUniforms.end();
        if (!(var.storage == Storage::In || var.storage == Storage::Global || uniform))
            continue;
        TraceSite site;
        site.kind = TraceSite::Kind::Input;
        site.variables.push_back(int(v));
        site.chunks.push_back(var.type.chunks());
        const int id = int(out.sites.size());
        int part = 0;
        inputs += "    " + puts(put, var.name, var.type, id, part) + counter + "[" +
                  std::to_string(id) + "]++;\n";
        out.sites.push_back(std::move(site));
    }
    const int n = std::max(1, int(out.sites.size()));

    // The declarations, after #version and #extension.
    std::string decl = "\n";
    for (int s = 0; s <= slots; ++s) {
        const std::string o = p + "o" + std::to_string(s);
        if (fragment)
            decl += "layout(location = " + std::to_string(s + 1) + ") out vec4 " + o + ";\n";
        else
            decl += "out vec4 " + o + ";\n";
        out.outputs.push_back(o);
    }
    decl += "uniform int " + out.first + ";\nuniform int " + out.mode + ";\n";
    if (fragment)
        decl += "uniform int " + out.object + ";\nflat in int " + out.triangle + ";\n";
    decl += "uniform int " + out.watch + "[" + std::to_string(n) + "];\n";
    decl += "int " + k + ";\nint " + counter + "[" + std::to_string(n) + "];\n";
    decl += "void " + put + "(vec4 v, int site, int part) {\n    if (" + out.mode +
            " == 2) {\n        if (part == " + out.watch + "[site])\n            " + p +
            "o0 = v;\n        return;\n    }\n    int j = " + k + " - " + out.first + ";\n    " +
            k + "++;\n    vec4 o = " + out.mode +
            " == 0 ? v : vec4(float(site), float(part), float(" + counter + "[site]), 1.0);\n";
    for (int s = 0; s < slots; ++s)
        decl += std::string("    ") + (s ? "else " : "") + "if (j == " + std::to_string(s) + ") " +
                p + "o" + std::to_string(s) + " = o;\n";
    decl += "}\n";
    std::size_t at = r.declarationsAt;
    edits.push_back({at, at, decl, -1});
    // main renamed; llum's main after the text.
    edits.push_back({main->nameBegin, main->nameBegin + 4, p + "main", 0});
    std::string wrapper = "\nvoid main() {\n    " + k + " = 0;\n    for (int i = 0; i < " +
                          std::to_string(n) + "; ++i)\n        " + counter + "[i] = 0;\n";
    for (int s = 0; s <= slots; ++s)
        wrapper += "    " + p + "o" + std::to_string(s) + " = vec4(0.0);\n";
    wrapper += inputs + "    " + p + "main();\n";
    if (fragment)
        wrapper += "    " + p + "o" + std::to_string(slots) + " = vec4(float(" + out.triangle +
                   "), float(" + out.object + "), float(" + k + "), 1.0);\n";
    else
        wrapper += "    " + p + "o" + std::to_string(slots) + " = vec4(float(" + k +
                   "), 0.0, 0.0, 1.0);\n";
    wrapper += "}\n";
    edits.push_back({clean.size(), clean.size(), wrapper, 2});

    std::stable_sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) {
        return a.begin != b.begin ? a.begin < b.begin : a.order < b.order;
    });
    std::string result;
    std::size_t cursor = 0;
    for (const Edit& e : edits) {
        if (e.begin < cursor) {
            out.why = "overlapping statements at byte " + std::to_string(e.begin);
            return out;
        }
        result.append(clean, cursor, e.begin - cursor);
        result += e.text;
        cursor = e.end;
    }
    result.append(clean, cursor, std::string::npos);
    out.text = std::move(result);
    out.ok = true;
    return out;
}

} // namespace

Instrumented instrumentFragment(const StageReading& reading, std::string_view text, int slots,
                                const std::vector<std::string>& activeUniforms,
                                std::string_view vertexText) {
    return instrument(reading, text, slots, activeUniforms, true, vertexText);
}

Instrumented withTriangleIndex(const StageReading& r, std::string_view text,
                               const std::string& name) {
    Instrumented out;
    const Function* main = mainOf(r, out.why);
    if (!main)
        return out;
    const std::string clean = withoutLineDirectives(text);
    const std::string renamed = name + "_main";
    std::string result = clean.substr(0, r.declarationsAt);
    result += "\nflat out int " + name + ";\n";
    result.append(clean, r.declarationsAt, main->nameBegin - r.declarationsAt);
    result += renamed;
    result.append(clean, main->nameBegin + 4, std::string::npos);
    // Run after the student's main, early returns included; each triangle's corners are
    // vertices of their own (the draw is not indexed), so gl_VertexID / 3 is the triangle.
    result += "\nvoid main() {\n    " + renamed + "();\n    " + name + " = gl_VertexID / 3;\n}\n";
    out.text = std::move(result);
    out.triangle = name;
    out.ok = true;
    return out;
}

Instrumented instrumentVertex(const StageReading& reading, std::string_view text, int slots,
                              const std::vector<std::string>& activeUniforms) {
    return instrument(reading, text, slots, activeUniforms, false);
}

} // namespace llum::glsl
