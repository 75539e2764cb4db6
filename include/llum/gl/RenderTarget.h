#pragma once

#include "llum/gl/GlObjects.h"

#include "llum/core/Image.h"

namespace llum::gl {

/// An offscreen RGBA8 colour + 24-bit depth target of a fixed size, multisampled when
/// samples > 1 (resolved into a single-sample target on read back).
class RenderTarget {
  public:
    /// Throws GlError if the driver cannot make the framebuffer (size or sample count).
    RenderTarget(int width, int height, int samples);

    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_; }
    /// The framebuffer drawn into (the multisampled one when samples > 1).
    GLuint framebuffer() const { return fbo_.id(); }

    /// Binds the target for drawing and sets the viewport to its size.
    void bind() const;
    /// Resolves (when multisampled) and reads the colour back, row 0 at the top.
    Image readback() const;
    /// Resolves (when multisampled) and copies the colour into framebuffer `target` with its
    /// lower-left corner at (x, y); the target is left bound for drawing.
    void blitTo(GLuint target, int x, int y) const;

  private:
    GLuint resolved() const;

    int width_, height_, samples_;
    Framebuffer fbo_;
    Renderbuffer color_, depth_;
    Framebuffer resolveFbo_;
    Renderbuffer resolveColor_;
};

} // namespace llum::gl
