// Which stage a file's text is: a pair given the wrong way round (`llum check frag vert`,
// `--shaders frag vert`) is told in one line before the driver sees it, in check, view and
// render alike, instead of the driver's noise about the wrong stage's built-ins.
#include "llum/check/StudentProgram.h"

#include "llum/core/Error.h"

#include <cctype>
#include <cstring>

namespace llum::check {

namespace {

bool identifierChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// The text with its comments blanked (a commented-out `gl_Position = ...` says nothing), line
// breaks kept; a linear scan.
std::string withoutComments(const std::string& text) {
    std::string out = text;
    for (std::size_t i = 0; i + 1 < out.size();) {
        if (out[i] == '/' && out[i + 1] == '/') {
            while (i < out.size() && out[i] != '\n')
                out[i++] = ' ';
        } else if (out[i] == '/' && out[i + 1] == '*') {
            out[i] = out[i + 1] = ' ';
            i += 2;
            while (i < out.size() && !(out[i] == '*' && i + 1 < out.size() && out[i + 1] == '/')) {
                if (out[i] != '\n')
                    out[i] = ' ';
                ++i;
            }
            for (int k = 0; k < 2 && i < out.size(); ++k)
                out[i++] = ' ';
        } else {
            ++i;
        }
    }
    return out;
}

// Where the whole word `word` is at or after `from`, or npos.
std::size_t findWord(const std::string& text, const std::string& word, std::size_t from = 0) {
    for (std::size_t at = text.find(word, from); at != std::string::npos;
         at = text.find(word, at + 1)) {
        const bool before = at > 0 && identifierChar(text[at - 1]);
        const std::size_t end = at + word.size();
        if (!before && !(end < text.size() && identifierChar(text[end])))
            return at;
    }
    return std::string::npos;
}

void skipBlanks(const std::string& text, std::size_t& i) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])))
        ++i;
}

// `name =` or `name.xy =` (not ==) somewhere in the text: a linear scan, no regex (libstdc++'s
// recurses once per character a `\s*` matches, and a student's text can hold a megabyte).
bool assigns(const std::string& text, const std::string& name) {
    for (std::size_t at = findWord(text, name); at != std::string::npos;
         at = findWord(text, name, at + 1)) {
        std::size_t i = at + name.size();
        skipBlanks(text, i);
        if (i < text.size() && text[i] == '.') {
            const std::size_t from = ++i;
            while (i < text.size() && text[i] != 0 && std::strchr("xyzwrgba", text[i]) != nullptr)
                ++i;
            if (i == from)
                continue;
            skipBlanks(text, i);
        }
        if (i + 1 < text.size() && text[i] == '=' && text[i + 1] != '=')
            return true;
    }
    return false;
}

std::string identifierAt(const std::string& text, std::size_t i) {
    std::size_t end = i;
    while (end < text.size() && identifierChar(text[end]))
        ++end;
    return text.substr(i, end - i);
}

// A fragment-only built-in the text uses (gl_FragColor, discard, ...), or empty: a sure sign.
std::string fragmentBuiltIn(const std::string& text) {
    for (const char* builtIn : {"gl_FragColor", "gl_FragData", "gl_FragCoord", "gl_FrontFacing",
                                "gl_FragDepth", "discard"})
        if (findWord(text, builtIn) != std::string::npos)
            return builtIn;
    return "";
}

// What a fragment shader would write in the text: a fragment-only built-in, else an assigned
// `out vec4 NAME` (a sign only: a vertex shader's varying can be one too). Empty when none.
std::string fragmentOutput(const std::string& text) {
    if (std::string b = fragmentBuiltIn(text); !b.empty())
        return b;
    for (std::size_t at = findWord(text, "out"); at != std::string::npos;
         at = findWord(text, "out", at + 1)) {
        std::size_t i = at + 3;
        skipBlanks(text, i);
        if (identifierAt(text, i) != "vec4")
            continue;
        i += 4;
        skipBlanks(text, i);
        const std::string name = identifierAt(text, i);
        if (!name.empty() && assigns(text, name))
            return name;
    }
    return "";
}

} // namespace

bool writesPosition(const std::string& text) {
    return assigns(withoutComments(text), "gl_Position");
}

std::string swappedPairMessage(const ShaderPair& pair) {
    const std::string vertex = withoutComments(pair.vertexText),
                      fragment = withoutComments(pair.fragmentText);
    const bool vertexPosition = assigns(vertex, "gl_Position"),
               fragmentPosition = assigns(fragment, "gl_Position");
    // Without gl_Position in the fragment file, only a fragment-only built-in tells: a vertex
    // shader that forgot gl_Position has `out vec4` varyings too.
    const std::string vertexOutput = vertexPosition     ? ""
                                     : fragmentPosition ? fragmentOutput(vertex)
                                                        : fragmentBuiltIn(vertex);
    const std::string order =
        ": give the vertex shader first (" + pair.fragmentName + " " + pair.vertexName + ")";
    if (fragmentPosition && !vertexPosition)
        return "the files are swapped: " + pair.fragmentName +
               " writes gl_Position (a vertex shader) and " + pair.vertexName +
               (vertexOutput.empty() ? std::string(" never does")
                                     : " writes " + vertexOutput + " (a fragment shader)") +
               order;
    if (fragmentPosition)
        return pair.fragmentName +
               ": writes gl_Position: a vertex shader given as the fragment shader (both files "
               "are vertex shaders)";
    if (!vertexPosition && !vertexOutput.empty() && fragmentOutput(fragment).empty())
        return "the files are swapped: " + pair.vertexName + " writes " + vertexOutput +
               " and never gl_Position (a fragment shader), " + pair.fragmentName +
               " writes no fragment output" + order;
    if (!vertexPosition && !vertexOutput.empty())
        return pair.vertexName + ": writes " + vertexOutput +
               " and never gl_Position: a fragment shader given as the vertex shader (both "
               "files are fragment shaders)";
    return "";
}

void refuseSwappedPair(const std::filesystem::path& vertexFile,
                       const std::filesystem::path& fragmentFile, bool followSymlinks) {
    const ShaderPair pair{vertexFile.string(), readShaderFile(vertexFile, followSymlinks),
                          fragmentFile.string(), readShaderFile(fragmentFile, followSymlinks)};
    if (std::string swapped = swappedPairMessage(pair); !swapped.empty())
        throw IoError(swapped);
}

} // namespace llum::check
