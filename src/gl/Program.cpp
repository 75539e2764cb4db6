#include "llum/gl/Program.h"

#include "llum/core/Error.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <regex>
#include <sstream>

namespace llum::gl {

namespace {

const char* stageName(GLenum type) {
#ifdef __EMSCRIPTEN__
    return type == GL_VERTEX_SHADER     ? "vertex"
           : type == GL_FRAGMENT_SHADER ? "fragment"
                                        : "shader"; // WebGL2 has no geometry shaders
#else
    return type == GL_VERTEX_SHADER     ? "vertex"
           : type == GL_FRAGMENT_SHADER ? "fragment"
           : type == GL_GEOMETRY_SHADER ? "geometry"
                                        : "shader";
#endif
}

std::string infoLog(GLuint id, bool program) {
    GLint len = 0;
    program ? glGetProgramiv(id, GL_INFO_LOG_LENGTH, &len)
            : glGetShaderiv(id, GL_INFO_LOG_LENGTH, &len);
    std::string log(std::size_t(std::max(len, 1)), '\0');
    program ? glGetProgramInfoLog(id, len, nullptr, log.data())
            : glGetShaderInfoLog(id, len, nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    while (!log.empty() && (log.back() == '\n' || log.back() == ' '))
        log.pop_back();
    return log;
}

// The pieces are joined as they are: the driver's log counts lines from the start of the
// whole text. Where it names a line ("0:14(3)" from Mesa, "0(14)" from NVIDIA), it is
// rewritten as "piece:line" so the message points into the right file.
struct PieceLines {
    std::string name;
    int first; // 1-based line of the joined text where the piece starts
};

std::string mapLog(const std::string& log, const std::vector<PieceLines>& pieces) {
    static const std::regex lineRef(R"(\b0[:(](\d+)\)?(\((\d+)\))?)");
    std::string out;
    auto begin = log.cbegin();
    for (std::smatch m; std::regex_search(begin, log.cend(), m, lineRef);
         begin = m.suffix().first) {
        out.append(begin, m[0].first);
        const int line = std::stoi(m[1].str());
        const PieceLines* p = &pieces.front();
        for (const PieceLines& q : pieces)
            if (q.first <= line)
                p = &q;
        out += p->name + ":" + std::to_string(line - p->first + 1);
        if (m[3].matched)
            out += ":" + m[3].str();
    }
    out.append(begin, log.cend());
    return out;
}

std::string numberedSource(const StageSource& stage) {
    std::ostringstream out;
    for (const SourcePiece& piece : stage.pieces) {
        out << "--- " << piece.name << "\n";
        std::istringstream in(piece.text);
        std::string line;
        for (int n = 1; std::getline(in, line); ++n)
            out << (n < 10     ? "   "
                    : n < 100  ? "  "
                    : n < 1000 ? " "
                               : "")
                << n << "  " << line << "\n";
    }
    return out.str();
}

// A link log names variables ("fragment shader input `fcolour' has no matching output"),
// never lines. For each name it quotes, the lines of the stages' sources that declare it:
// "student.frag:3: in vec3 fcolour;".
constexpr std::size_t MAX_DECLARATION_LINE = 2000, MAX_QUOTED_NAMES = 32;

std::string declarationsNamedIn(const std::string& log, const std::vector<StageSource>& stages) {
    static const std::regex quoted(R"([`'"]([A-Za-z_][A-Za-z0-9_]*)['"])");
    std::vector<std::string> names;
    for (auto it = std::sregex_iterator(log.begin(), log.end(), quoted);
         it != std::sregex_iterator(); ++it)
        if (std::find(names.begin(), names.end(), (*it)[1].str()) == names.end() &&
            names.size() < MAX_QUOTED_NAMES)
            names.push_back((*it)[1].str());
    std::string out;
    for (const std::string& name : names) {
        const std::regex declaration(
            R"(^\s*(layout\s*\([^)]*\)\s*)?((flat|smooth|noperspective)\s+)?)"
            R"((in|out|uniform|attribute|varying)\b[^;]*\b)" +
            name + R"(\s*(\[[^\]]*\])?\s*[;,=])"); // the declared name, not a type
        for (const StageSource& stage : stages)
            for (const SourcePiece& piece : stage.pieces) {
                std::istringstream in(piece.text);
                std::string line;
                // libstdc++'s regex recurses once a character `[^;]*` matches: a line far
                // longer than a declaration (a student's 900 KB line) overflowed the stack.
                for (int n = 1; std::getline(in, line); ++n)
                    if (line.size() <= MAX_DECLARATION_LINE && std::regex_search(line, declaration))
                        out += "\n  " + piece.name + ":" + std::to_string(n) + ": " +
                               line.substr(line.find_first_not_of(" \t"));
            }
    }
    return out.empty() ? out : "\nwhere the names it gives are declared:" + out;
}

// Compiles one stage; on failure returns no shader and sets `error` to the driver's log with
// its lines mapped to the pieces' names, and `source` to the numbered source.
std::optional<Shader> compile(const StageSource& stage, std::string& error, std::string& source) {
    Shader shader(glCreateShader(stage.type));
    std::string text;
    std::vector<PieceLines> lines;
    int line = 1;
    for (const SourcePiece& piece : stage.pieces) {
        lines.push_back({piece.name, line});
        text += piece.text;
        if (text.empty() || text.back() != '\n')
            text += '\n';
        line = int(std::count(text.begin(), text.end(), '\n')) + 1;
    }
    const GLchar* ptr = text.c_str();
    glShaderSource(shader.id(), 1, &ptr, nullptr);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        error = std::string("the ") + stageName(stage.type) + " shader (" +
                stage.pieces.back().name + ") does not compile:\n" +
                mapLog(infoLog(shader.id(), false), lines);
        source = numberedSource(stage);
        return std::nullopt;
    }
    return shader;
}

} // namespace

Program::Program(const std::vector<StageSource>& stages,
                 const std::vector<std::pair<std::string, GLuint>>& attributeLocations,
                 const std::vector<std::string>& feedback)
    : program_(ProgramObject::create()) {
    // Every stage is compiled before any error is thrown: a student whose two shaders both
    // fail sees both logs at once. The logs come first, then the numbered sources.
    std::vector<Shader> shaders;
    std::string errors, sources;
    for (const StageSource& s : stages) {
        std::string error, source;
        if (std::optional<Shader> shader = compile(s, error, source)) {
            shaders.push_back(std::move(*shader));
            glAttachShader(program_.id(), shaders.back().id());
        } else {
            errors += (errors.empty() ? "" : "\n") + error;
            sources += source;
        }
    }
    if (!errors.empty())
        throw GlError(errors + "\n" + sources);
    for (const auto& [name, location] : attributeLocations)
        glBindAttribLocation(program_.id(), location, name.c_str());
#ifndef __EMSCRIPTEN__ // GLSL ES 3.00: a fragment shader's only output is at location 0
    glBindFragDataLocation(program_.id(), 0, "FragColor");
#endif
    if (!feedback.empty()) {
        std::vector<const char*> names;
        for (const std::string& f : feedback)
            names.push_back(f.c_str());
        glTransformFeedbackVaryings(program_.id(), GLsizei(names.size()), names.data(),
                                    GL_INTERLEAVED_ATTRIBS);
    }
    glLinkProgram(program_.id());
    for (const Shader& s : shaders)
        glDetachShader(program_.id(), s.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program_.id(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::string names;
        for (const StageSource& s : stages)
            names += (names.empty() ? "" : " + ") + s.pieces.back().name;
        const std::string log = infoLog(program_.id(), true);
        throw GlError("the program " + names + " does not link:\n" + log +
                      declarationsNamedIn(log, stages));
    }

    GLint count = 0, maxLen = 0;
    glGetProgramiv(program_.id(), GL_ACTIVE_UNIFORMS, &count);
    glGetProgramiv(program_.id(), GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLen);
    std::string name(std::size_t(std::max(maxLen, 1)), '\0');
    for (GLint i = 0; i < count; ++i) {
        GLsizei len = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program_.id(), GLuint(i), maxLen, &len, &size, &type, name.data());
        const std::string n(name.data(), std::size_t(len));
        uniforms_[n] = glGetUniformLocation(program_.id(), n.c_str());
    }
    glGetProgramiv(program_.id(), GL_ACTIVE_ATTRIBUTES, &count);
    glGetProgramiv(program_.id(), GL_ACTIVE_ATTRIBUTE_MAX_LENGTH, &maxLen);
    name.assign(std::size_t(std::max(maxLen, 1)), '\0');
    for (GLint i = 0; i < count; ++i) {
        GLsizei len = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveAttrib(program_.id(), GLuint(i), maxLen, &len, &size, &type, name.data());
        const std::string n(name.data(), std::size_t(len));
        attributes_[n] = glGetAttribLocation(program_.id(), n.c_str());
    }
}

GLint Program::uniform(std::string_view name) const {
    auto it = uniforms_.find(std::string(name));
    return it == uniforms_.end() ? -1 : it->second;
}

GLint Program::attribute(std::string_view name) const {
    auto it = attributes_.find(std::string(name));
    return it == attributes_.end() ? -1 : it->second;
}

} // namespace llum::gl
