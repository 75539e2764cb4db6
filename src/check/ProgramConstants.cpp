// The lights a student's program fixes in its own text (a `const` or a global initialised with
// a constant and never assigned again), read exactly from the program: no calibration render
// where the value is in the source. And the program specialised where an extra light's colour
// is such a constant: llum's copy of the source with that colour replaced by zero, on the same
// lines, so that the light llum sets is judged alone.
#include "CheckInternal.h"

#include "llum/glsl/Reading.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace llum::check {

namespace {

std::string lower(std::string s) {
    for (char& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool has(const std::string& s, std::initializer_list<const char*> hints) {
    return std::any_of(hints.begin(), hints.end(),
                       [&](const char* h) { return s.find(h) != std::string::npos; });
}

// A light's colour: named as a colour and for a light (colFocusCam, colorLlum2, IfCam,
// intensitat): a material's tint (colObjecte) is not one.
bool colourName(const std::string& name) {
    const std::string n = lower(name);
    const bool ifName = n.rfind("if", 0) == 0;
    return (has(n, {"col", "intens"}) || ifName) && !has(n, {"amb"}) &&
           (ifName || has(n, {"foc", "light", "llum", "luz", "intens"}));
}
bool ambientName(const std::string& name) {
    const std::string n = lower(name);
    const bool ia =
        n == "ia" || (name.size() > 2 && name.rfind("Ia", 0) == 0 &&
                      (std::isupper(static_cast<unsigned char>(name[2])) || name[2] == '_'));
    return ia || (has(n, {"amb"}) && !has(n, {"mat", "ka"}));
}
bool positionName(const std::string& name) {
    const std::string n = lower(name);
    return has(n, {"pos", "foc", "light", "llum", "luz"}) &&
           !has(n, {"col", "amb", "intens", "dir", "obs", "eye"});
}

struct Read {
    glsl::StageReading stage;
    const char* prefix; ///< "vert" / "frag"
};

// Whether `word` is in `text` as a whole identifier.
bool hasWord(const std::string& text, const std::string& word) {
    auto identifier = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    };
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1))
        if ((at == 0 || !identifier(text[at - 1])) &&
            (at + word.size() >= text.size() || !identifier(text[at + word.size()])))
            return true;
    return false;
}

// Whether statement `st` reads variable `v` (a `const` is folded into its uses: by its name in
// the statement's text).
bool reads(const glsl::StageReading& r, const glsl::Statement& st, int v) {
    const glsl::Variable& x = r.variables[std::size_t(v)];
    return std::find(st.reads.begin(), st.reads.end(), v) != st.reads.end() ||
           (x.storage == glsl::Storage::Const && hasWord(st.text, x.name));
}

bool used(const glsl::StageReading& r, int v) {
    return std::any_of(r.statements.begin(), r.statements.end(),
                       [&](const glsl::Statement& st) { return reads(r, st, v); });
}

// The first statement that reads `v` beside the uniform `matrix` (or at all when none does).
const glsl::Statement* firstUse(const glsl::StageReading& r, int v, const std::string& matrix) {
    const int m = matrix.empty() ? -1 : r.variable(matrix, glsl::Storage::Uniform);
    const glsl::Statement* any = nullptr;
    for (const glsl::Statement& st : r.statements) {
        if (!reads(r, st, v))
            continue;
        if (m >= 0 && std::find(st.reads.begin(), st.reads.end(), m) != st.reads.end())
            return &st;
        if (!any)
            any = &st;
    }
    return any;
}

// Whether a statement that reads `v` also reads the uniform `matrix` (view * posFocus).
bool readWith(const glsl::StageReading& r, int v, const std::string& matrix) {
    const int m = r.variable(matrix, glsl::Storage::Uniform);
    if (m < 0)
        return false;
    return std::any_of(r.statements.begin(), r.statements.end(), [&](const glsl::Statement& st) {
        return reads(r, st, v) && std::find(st.reads.begin(), st.reads.end(), m) != st.reads.end();
    });
}

// The constant globals of a stage's reading (a const, a global never assigned) that reach a
// statement, of a float vector type with 3 or 4 components (an array of them too).
std::vector<int> constantVectors(const glsl::StageReading& r) {
    std::vector<int> out;
    for (std::size_t v = 0; v < r.variables.size(); ++v) {
        const glsl::Variable& x = r.variables[v];
        if ((x.storage != glsl::Storage::Global && x.storage != glsl::Storage::Const) ||
            x.constant.empty() || x.type.basic != glsl::Type::Basic::Float ||
            (x.type.rows != 3 && x.type.rows != 4) || x.type.columns != 1 || !used(r, int(v)))
            continue;
        out.push_back(int(v));
    }
    return out;
}

std::vector<glm::vec3> vectorsOf(const glsl::Variable& x) {
    std::vector<glm::vec3> out;
    const std::size_t n = std::size_t(x.type.rows);
    for (std::size_t i = 0; i + n <= x.constant.size(); i += n)
        out.push_back({float(x.constant[i]), float(x.constant[i + 1]), float(x.constant[i + 2])});
    return out;
}

std::string where(const Read& r, const glsl::Variable& x) {
    return std::string(r.prefix) + ":" + std::to_string(x.line);
}

// The byte range of `name`'s initialiser at brace depth 0 in `text` (after its `=`, up to the
// `,` or `;` that ends it), or {npos, npos}. Comments are skipped.
std::pair<std::size_t, std::size_t> initialiser(const std::string& text, const std::string& name) {
    int braces = 0;
    const std::size_t none = std::string::npos;
    for (std::size_t i = 0; i < text.size();) {
        if (text.compare(i, 2, "//") == 0) {
            i = text.find('\n', i);
            if (i == none)
                break;
            continue;
        }
        if (text.compare(i, 2, "/*") == 0) {
            i = text.find("*/", i + 2);
            if (i == none)
                break;
            i += 2;
            continue;
        }
        const char c = text[i];
        if (c == '{' || c == '}') {
            braces += c == '{' ? 1 : -1;
            ++i;
            continue;
        }
        if (!(std::isalpha(static_cast<unsigned char>(c)) || c == '_')) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < text.size() &&
               (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_'))
            ++j;
        if (braces == 0 && text.compare(i, j - i, name) == 0 && j - i == name.size()) {
            std::size_t k = j;
            while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k])))
                ++k;
            if (k < text.size() && text[k] == '=' && (k + 1 >= text.size() || text[k + 1] != '=')) {
                int parens = 0;
                for (std::size_t e = k + 1; e < text.size(); ++e) {
                    if (text[e] == '(')
                        ++parens;
                    else if (text[e] == ')')
                        --parens;
                    else if (parens == 0 && (text[e] == ',' || text[e] == ';'))
                        return {k + 1, e};
                }
                return {none, none};
            }
        }
        i = j;
    }
    return {none, none};
}

} // namespace

std::vector<std::string> specialiseConstantLights(ProgramSource& student, const Interface& roles) {
    std::vector<std::string> notes;
    const RoleBinding* colour = roles.find("If");
    if (!colour || !roles.find("posFocus") || student.vertex.size() != 1 ||
        student.fragment.size() != 1)
        return notes; // no light colour llum sets: nothing to tell an extra light from
    for (auto* piece : {&student.vertex.front(), &student.fragment.front()}) {
        const bool vertex = piece == &student.vertex.front();
        const Read r{glsl::readStage(vertex ? glsl::Stage::Vertex : glsl::Stage::Fragment,
                                     piece->second, piece->first),
                     vertex ? "vert" : "frag"};
        if (!r.stage.read)
            continue;
        for (int v : constantVectors(r.stage)) {
            const glsl::Variable& x = r.stage.variables[std::size_t(v)];
            if (x.type.arraySize != 0 || !colourName(x.name) || x.name == colour->variable.name ||
                std::all_of(x.constant.begin(), x.constant.end(), [](double d) { return d == 0; }))
                continue;
            const auto [begin, end] = initialiser(piece->second, x.name);
            if (begin == std::string::npos)
                continue;
            // The same lines: each newline of the initialiser stays.
            const std::string old = piece->second.substr(begin, end - begin);
            std::string zero = " vec" + std::to_string(x.type.rows) + "(0.0)";
            zero += std::string(std::size_t(std::count(old.begin(), old.end(), '\n')), '\n');
            piece->second.replace(begin, end - begin, zero);
            std::string value;
            for (double d : x.constant) {
                char b[32];
                std::snprintf(b, sizeof b, "%g", d);
                value += (value.empty() ? "" : ", ") + std::string(b);
            }
            notes.push_back(x.name + " = (" + value + ") at " + where(r, x) +
                            ": a second light's colour fixed in the shader, beside " +
                            colour->variable.name +
                            ": llum's copy of the program has it 0 (that light off) and the "
                            "first light is judged; the constant light itself is not checked");
        }
    }
    return notes;
}

ProgramLights programLights(const ProgramSource& student, const Interface& roles) {
    ProgramLights out;
    if (student.vertex.size() != 1 || student.fragment.size() != 1)
        return out;
    const RoleBinding* view = roles.find("view");
    const Read reads[] = {{glsl::readStage(glsl::Stage::Vertex, student.vertex.front().second,
                                           student.vertex.front().first),
                           "vert"},
                          {glsl::readStage(glsl::Stage::Fragment, student.fragment.front().second,
                                           student.fragment.front().first),
                           "frag"}};
    std::vector<glm::vec3> colours;
    std::vector<std::string> colourText;
    for (const Read& r : reads) {
        if (!r.stage.read)
            continue;
        for (int v : constantVectors(r.stage)) {
            const glsl::Variable& x = r.stage.variables[std::size_t(v)];
            const std::vector<glm::vec3> values = vectorsOf(x);
            if (ambientName(x.name) && x.type.arraySize == 0 && x.type.rows == 3) {
                if (!out.ambient) {
                    out.ambient = values.front();
                    out.ambientText = x.name + " (" + where(r, x) + ")";
                }
            } else if (colourName(x.name) && x.type.rows == 3) {
                colours.insert(colours.end(), values.begin(), values.end());
                colourText.push_back(x.name + " (" + where(r, x) + ")");
            } else if (positionName(x.name)) {
                const bool world = view && readWith(r.stage, v, view->variable.name);
                const glsl::Statement* use =
                    firstUse(r.stage, v, view ? view->variable.name : std::string());
                for (const glm::vec3& p : values)
                    out.positions.push_back(
                        {p, world, r.stage.stage == glsl::Stage::Vertex ? "vertex" : "fragment",
                         use ? use->line : x.line, use ? use->text : x.name});
                out.positionText.push_back(x.name + " (" + where(r, x) + ", " +
                                           (world ? "multiplied by view: in SCA" : "in SCO") + ")");
            }
        }
    }
    // One colour for every light, or one each.
    if (!colours.empty() && (colours.size() == 1 || colours.size() == out.positions.size())) {
        out.colours = colours;
        for (const std::string& t : colourText)
            out.colourText += (out.colourText.empty() ? "" : ", ") + t;
    }
    if (out.positions.size() > 4)
        out.positions.clear(); // more than llum's probes draw: read back instead
    return out;
}

} // namespace llum::check
