#pragma once

#include "llum/gl/GlObjects.h"
#include "llum/gl/Program.h"

#include "llum/gl/GlViewLayer.h"

#include <glm/mat4x4.hpp>

#include <map>
#include <optional>
#include <span>
#include <string>

namespace llum::gl {

/// What the overlays need of one uploaded object.
struct OverlayMesh {
    GLuint vao;
    GLsizei indexCount;
    GLsizei vertexCount;
    glm::mat4 tg;
    float normalLength; ///< world units: normalOverlayLength, the object's own
};

/// Draws the viewer's overlays (wireframe, vertex and face normals as lines, light markers)
/// over an image already drawn, with its depth buffer. Programs are built on first use and
/// their uniform locations cached; markers need no buffer of their own (gl_VertexID).
class OverlayRenderer {
  public:
    void draw(const Scene& scene, std::span<const OverlayMesh> meshes, const OverlayOptions& o,
              float aspect);

  private:
    struct Drawn {
        Program program;
        GLint proj, view, TG, normalMatrix, color, normalLength, orientation, markerPos,
            markerColor, markerSize;
        explicit Drawn(Program p);
    };
    Drawn& program(const std::string& variant);

    std::map<std::string, Drawn> programs_;
    VertexArray empty_; ///< core profile draws need a VAO bound, even without attributes
};

} // namespace llum::gl
