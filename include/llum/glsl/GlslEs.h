#pragma once

// The course's GLSL (`#version 330 core`, 410, 450) as GLSL ES 3.00, the language of WebGL2,
// so that a student's pair can be compiled by a browser: text in, text out, no GLSL front end
// (the page has none). What changes:
//
// - the version line becomes `#version 300 es`, followed by `precision highp float;` and
//   `precision highp int;` (desktop GL computes in highp);
// - an integer literal where GLSL 3.30 converts it to a float (`dot(N, L) > 0`, `vec3(0)`,
//   `pow(x, 2)`) is written as a float literal (`0.0`): GLSL ES converts nothing implicitly;
//   one stays an integer in an index (`a[0]`), in a declaration of an integer type, next to
//   an integer variable (`mode == 0`, `i < 3`), in `case 1:` and in `layout(...)`;
// - `layout(location = N)` on a varying (the vertex stage's outputs, the fragment stage's
//   inputs) is dropped: GLSL ES 3.00 has locations for attributes and colour outputs only.
//
// What cannot be translated is named with its line (a geometry of GLSL ES 3.00's limits:
// `noperspective`, `double`, `gl_PrimitiveID`, interface blocks between the stages, ...).
// Every line of the translation maps back to the student's line (compile logs too).
#include <string>
#include <string_view>
#include <vector>

namespace llum::glsl {

struct EsTranslation {
    bool ok = false;
    std::string text;          ///< the GLSL ES 3.00 text (when ok)
    std::string why;           ///< when not ok: what cannot be translated, and why
    int line = 0;              ///< when not ok: the student's line of it (0: none)
    std::vector<int> lineOf;   ///< translated line (1-based, [0] unused) -> student's line
    int literalsConverted = 0; ///< integer literals written as floats
};

enum class EsStage { Vertex, Fragment };

/// The student's stage as GLSL ES 3.00.
EsTranslation toGlslEs(std::string_view source, EsStage stage);

/// A driver's compile or link log of the translation with each of its line numbers
/// (`0:12` as ANGLE and Mesa write them, `0:12(5)` too) replaced by `name:LINE`, the student's
/// line.
std::string mapCompileLog(std::string_view log, const EsTranslation& t, const std::string& name);

} // namespace llum::glsl
