#pragma once

// An image computed on the CPU (the split's heat map, the student's view read back from its own
// process) shown in a framebuffer: through a texture rewritten in place while the size holds,
// and a flipping blit (the image's row 0 is its top, a framebuffer's is its bottom); and the
// window read back the other way.
#include "llum/core/Image.h"
#include "llum/gl/GlObjects.h"

namespace llum::gl {

class ImageBlit {
  public:
    /// Copies `image` into framebuffer `framebuffer` (0: the window's) pixel for pixel, its
    /// top-left corner at (x, y + image.height) in the framebuffer's coordinates (y up): at (x,
    /// y) counted from the framebuffer's bottom. Needs the context it was first used on; leaves
    /// framebuffer 0 bound.
    void show(const Image& image, unsigned framebuffer, int x, int y);

  private:
    struct TextureTraits {
        static GLuint create() {
            GLuint id = 0;
            glGenTextures(1, &id);
            return id;
        }
        static void destroy(GLuint id) { glDeleteTextures(1, &id); }
    };
    Object<TextureTraits> texture_;
    Framebuffer framebuffer_;
    int width_ = 0, height_ = 0;
};

/// What a window shows (framebuffer 0's back buffer, `width` x `height`) as an image: row 0 at
/// the top, every pixel opaque (a window's screenshot).
Image readWindow(int width, int height);

} // namespace llum::gl
