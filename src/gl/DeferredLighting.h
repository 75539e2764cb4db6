#pragma once

#include "llum/gl/GlObjects.h"

namespace llum::gl {

class RenderTarget;

/// The objects one deferred frame can light: each has its material in a slot of the
/// lighting pass's uniform arrays (deferred.frag's MATERIAL_SLOTS).
inline constexpr int MATERIAL_SLOTS = 16;

/// A pixel rectangle of the target: [x0, x1) x [y0, y1), row 0 at the bottom (GL's).
struct PixelBox {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Deferred per-fragment lighting in the render target's own framebuffer. The first pass
/// (llum.frag under GBUFFER) writes, with the depth test as the forward draw has it, the unit
/// SCO normal and material slot and the SCO point of the nearest fragment into two RGBA32F
/// attachments; the second (deferred.frag) reads them in place through
/// GL_EXT_shader_framebuffer_fetch and lights each covered pixel once into attachment 0. The
/// same N, P and material reach the same color_vertex as in the forward phong shader, so the
/// pixels are the same; the formula runs once per covered pixel instead of once per
/// rasterised fragment of every triangle (docs/architecture.md).
class DeferredLighting {
  public:
    /// True if the driver has GL_EXT_shader_framebuffer_fetch (llvmpipe does).
    static bool supported();

    /// Attaches the G-buffer to `target` (made again when the target changed), clears it
    /// (slot 0: no object) and draws into it alone; the first pass's draws follow.
    void beginGeometry(const RenderTarget& target);
    /// Draws the second pass over `box` with the program in use (deferred.vert +
    /// deferred.frag, its uniforms set), then draws into attachment 0 alone again. Leaves the
    /// depth test as it was.
    void light(const PixelBox& box);

  private:
    Renderbuffer normal_, position_;
    GLuint framebuffer_ = 0;
    int width_ = 0, height_ = 0;
    VertexArray empty_; ///< the lighting pass has no attributes; core GL wants a VAO bound
};

} // namespace llum::gl
