#pragma once

#include "llum/gl/GlObjects.h"

#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace llum::gl {

/// One piece of a stage's source text, named for error messages (a file name, "prelude").
struct SourcePiece {
    std::string name;
    std::string text;
};

struct StageSource {
    GLenum type; ///< GL_VERTEX_SHADER or GL_FRAGMENT_SHADER
    std::vector<SourcePiece> pieces;
};

/// A linked GLSL program that owns its GL object. Active uniforms and attributes are read
/// once after linking, so no location is looked up while drawing.
class Program {
  public:
    /// Compiles each stage from its pieces (joined in order; the driver's line numbers in the
    /// log are rewritten as "piece:line:column"), binds the attribute
    /// locations given, links. Throws GlError whose text names the stage, the piece, the
    /// driver's log and the numbered source. `feedback`: the vertex outputs transform
    /// feedback captures (interleaved, in this order), for instance "gl_Position".
    Program(const std::vector<StageSource>& stages,
            const std::vector<std::pair<std::string, GLuint>>& attributeLocations,
            const std::vector<std::string>& feedback = {});

    Program(Program&&) noexcept = default;
    Program& operator=(Program&&) noexcept = default;

    GLuint id() const { return program_.id(); }
    /// The location of an active uniform, -1 when the program has none of that name.
    /// Arrays are found by their base name with "[0]" ("posFocus[0]").
    GLint uniform(std::string_view name) const;
    /// The location of an active attribute, -1 when there is none.
    GLint attribute(std::string_view name) const;

    const std::unordered_map<std::string, GLint>& uniforms() const { return uniforms_; }

  private:
    ProgramObject program_;
    std::unordered_map<std::string, GLint> uniforms_;
    std::unordered_map<std::string, GLint> attributes_;
};

} // namespace llum::gl
