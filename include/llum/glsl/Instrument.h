#pragma once

// The instrumented copy of a stage that the trace runs on the driver (no OpenGL here: text
// only). After each statement that assigns a scalar, vector or matrix, the value is written
// into extra outputs: a fragment stage's float colour outputs (locations 1 and up; the
// student's own colour stays at 0), a vertex stage's outputs captured by transform feedback.
// An execution counter picks which values a pass writes, so more passes take more values.
#include "llum/glsl/Reading.h"

#include <string>
#include <string_view>
#include <vector>

namespace llum::glsl {

/// One place where values are taken: after a statement, or at the start of main for what
/// the stage receives (a varying, a uniform, a global's initial value).
struct TraceSite {
    enum class Kind { Statement, Input };
    Kind kind = Kind::Statement;
    int statement = -1;         ///< Statement: its index in the reading
    std::vector<int> variables; ///< the values taken, in order (indices into variables);
                                ///< -1: the value a Return statement returns
    std::vector<int> chunks;    ///< vec4s each takes (Type::chunks)
    int firstChunk(std::size_t value) const;
    int totalChunks() const;
};

struct Instrumented {
    bool ok = false;
    std::string why;  ///< when not ok
    std::string text; ///< the stage's text, instrumented
    std::vector<TraceSite> sites;
    int slots = 0; ///< values one pass takes
    /// The names of the instrumentation's uniforms and outputs (a prefix the student's
    /// text does not use).
    std::string first, mode, object; ///< int uniforms: the first event a pass takes; 0 values
                                     ///< / 1 ids / 2 watch; the object drawn (fragment stage)
    /// mode 2: an int array uniform, a part per site; each site's put() of that part writes
    /// the first value output (-1: none), so the output holds the last such value at the
    /// stage's end (`--watch`).
    std::string watch;
    /// fragment: the flat int varying that holds the triangle's index (gl_PrimitiveID's
    /// substitute, which WebGL2 lacks), written by withTriangleIndex's vertex stage.
    std::string triangle;
    std::vector<std::string> outputs; ///< vertex: the varyings to capture, in order
};

/// The most executions of one site that are traced (a loop's first iterations).
inline constexpr int MAX_SITE_EXECUTIONS = 16;

/// The fragment stage instrumented: `slots` value outputs at locations 1..slots, then one at
/// slots + 1 with (triangle, object, events, 1). `activeUniforms`: the uniforms the student's
/// program uses (others are not read, so they stay inactive). The triangle's index comes in
/// the flat varying named in Instrumented::triangle: link it with withTriangleIndex(vertex
/// stage, ..., that name) and draw each triangle's corners as vertices of their own. The
/// names llum adds are fresh in `vertexText` too.
Instrumented instrumentFragment(const StageReading& reading, std::string_view text, int slots,
                                const std::vector<std::string>& activeUniforms,
                                std::string_view vertexText = {});
/// The vertex stage as the student wrote it, with a flat int output `name` set to
/// gl_VertexID / 3 after the student's main: a triangle's index when the draw is not indexed
/// (only what WebGL2 also has; gl_PrimitiveID is not in GLSL ES 3.00).
Instrumented withTriangleIndex(const StageReading& reading, std::string_view text,
                               const std::string& name);
/// The vertex stage instrumented: `slots` value outputs, then one with (events, 0, 0, 1),
/// each a vec4 output named in Instrumented::outputs for transform feedback.
Instrumented instrumentVertex(const StageReading& reading, std::string_view text, int slots,
                              const std::vector<std::string>& activeUniforms);

} // namespace llum::glsl
