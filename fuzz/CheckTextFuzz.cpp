// The readers of a student's text that run in llum check's own process (issue 27): the bytes
// as a fragment shader, read as a file (readShaderPair: size, NUL, UTF-8 or Latin-1, the
// gl_Position scan), read by use (mapByUse: copies, parameters, products), as a driver's log
// (compileErrorSummary), and as text that lands in the reports (printable, csvField, htmlText,
// urlPath, safeName). Either one llum::Error naming the file, or the reading ends; and what
// lands is neutralised: no control byte, valid UTF-8, no CSV cell a spreadsheet evaluates.
#include "FuzzUtil.h"

#include "check/CheckInternal.h"
#include "llum/check/Check.h"
#include "llum/check/StudentProgram.h"

#include <epoxy/gl.h>

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <set>

namespace {

const char* VERT =
    "#version 330 core\nin vec3 vertex;\nin vec3 matdiff;\nin vec3 matamb;\n"
    "uniform mat4 proj;\nuniform mat4 view;\nuniform mat4 TG;\nout vec3 kd;\n"
    "out vec3 ka;\nout vec4 p;\nvoid main()\n{\n    kd = matdiff;\n    ka = matamb;\n"
    "    p = view * TG * vec4(vertex, 1.0);\n    gl_Position = proj * p;\n}\n";

bool validUtf8Bytes(const std::string& s) {
    return llum::check::validUtf8(s) == s;
}

void mustBeNeutral(const std::string& text) {
    using namespace llum::check;
    const std::string p = printable(text, true);
    for (const char c : p)
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') ||
            c == 0x7f)
            std::abort();
    if (!validUtf8Bytes(p) || p.find("\xc2\x9b") != std::string::npos)
        std::abort();
    const std::string csv = csvField(text);
    if (!csv.empty() && std::strchr("=+-@\t\r", csv[0]) != nullptr)
        std::abort();
    if (csv.find_first_of(",\"\r\n") != std::string::npos &&
        (csv.size() < 2 || csv.front() != '"' || csv.back() != '"'))
        std::abort();
    if (csv.size() > 1 && csv.front() == '"' && std::strchr("=+-@\t\r", csv[1]) != nullptr)
        std::abort();
    const std::string html = htmlText(text);
    if (html.find_first_of("<>\"'") != std::string::npos)
        std::abort();
    const std::string url = urlPath(text);
    for (const char c : url)
        if (!std::isalnum(static_cast<unsigned char>(c)) && !std::strchr("-._~/%", c))
            std::abort();
    std::set<std::string> taken;
    const std::string a = safeName(text, taken), b = safeName(text, taken);
    if (a == b || a.empty() || a[0] == '.' || a[0] == '-' || a.size() > 80)
        std::abort();
    for (const char c : a + b)
        if (!std::isalnum(static_cast<unsigned char>(c)) && !std::strchr("-_.", c))
            std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    mustBeNeutral(text);
    const auto frag = llum::fuzz::writeInput(data, size, "student.frag");
    const auto vert = llum::fuzz::writeInput(reinterpret_cast<const std::uint8_t*>(VERT),
                                             std::strlen(VERT), "student.vert");
    llum::check::ShaderPair pair;
    try {
        pair = llum::check::readShaderPair(vert, frag);
    } catch (const llum::Error& e) {
        if (!std::strstr(e.what(), "student.")) // every message names the file
            std::abort();
        pair = {vert.string(), VERT, frag.string(), llum::check::validUtf8(text)};
    }
    // The roles llum binds by name, and three vec3 uniforms whose roles only their use says.
    llum::check::Interface roles;
    roles.bound.push_back({"vertex", {"vertex", GL_FLOAT_VEC3, 1}});
    roles.bound.push_back({"matdiff", {"matdiff", GL_FLOAT_VEC3, 1}});
    roles.bound.push_back({"matamb", {"matamb", GL_FLOAT_VEC3, 1}});
    roles.bound.push_back({"view", {"view", GL_FLOAT_MAT4, 1}});
    roles.missing = {"posFocus", "If", "Ia"};
    for (const char* u : {"punt", "intensitat", "entorn"})
        roles.leftover.push_back({u, GL_FLOAT_VEC3, 1});
    llum::check::mapByUse(roles, pair.vertexText, pair.fragmentText);
    // The text as a driver's log naming the pair's lines.
    (void)llum::check::compileErrorSummary(pair.fragmentText, pair);
    (void)llum::check::compileErrorSummary("student.frag:1:1: " + pair.fragmentText, pair);
    return 0;
}
