#include "llum/gl/RenderTarget.h"

#include "llum/core/Error.h"

#include <cstring>
#include <string>

namespace llum::gl {

namespace {

// glGetError reports an error of any earlier call on the context, one flag at a time: those are
// read (and dropped) before the calls the target checks, so that what it checks is its
// own. A lost WebGL context may report one for ever: a bound.
void dropEarlierErrors() {
    for (int i = 0; i < 32 && glGetError() != GL_NO_ERROR; ++i) {
    }
}

void attach(const Framebuffer& fbo, const Renderbuffer& color, const Renderbuffer* depth, int w,
            int h, int samples) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glBindRenderbuffer(GL_RENDERBUFFER, color.id());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.id());
    if (depth != nullptr) {
        glBindRenderbuffer(GL_RENDERBUFFER, depth->id());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                  depth->id());
    }
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE || glGetError() != GL_NO_ERROR)
        throw GlError("the driver cannot make a " + std::to_string(w) + "x" + std::to_string(h) +
                      " framebuffer with " + std::to_string(samples ? samples : 1) +
                      " sample(s) (status 0x" +
                      [status] {
                          char b[16];
                          std::snprintf(b, sizeof b, "%04x", unsigned(status));
                          return std::string(b);
                      }() +
                      ")");
}

} // namespace

RenderTarget::RenderTarget(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples), fbo_(Framebuffer::create()),
      color_(Renderbuffer::create()), depth_(Renderbuffer::create()) {
    dropEarlierErrors();
    GLint maxSize = 0, maxSamples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (width > maxSize || height > maxSize)
        throw GlError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                      " exceeds the driver's limit of " + std::to_string(maxSize));
    if (samples > maxSamples)
        throw GlError(std::to_string(samples) + " samples exceed the driver's limit of " +
                      std::to_string(maxSamples));
    const int s = samples > 1 ? samples : 0;
    attach(fbo_, color_, &depth_, width, height, s);
    if (s > 0) {
        resolveFbo_ = Framebuffer::create();
        resolveColor_ = Renderbuffer::create();
        attach(resolveFbo_, resolveColor_, nullptr, width, height, 0);
    }
}

void RenderTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, width_, height_);
}

GLuint RenderTarget::resolved() const {
    if (!resolveFbo_)
        return fbo_.id();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_.id());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    return resolveFbo_.id();
}

void RenderTarget::blitTo(GLuint target, int x, int y) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    glBlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, target);
}

Image RenderTarget::readback() const {
    const GLuint source = resolved();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    Image image(width_, height_);
    const std::size_t row = std::size_t(width_) * 4;
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    // OpenGL's row 0 is the bottom; the image's (and the PNG's) is the top.
    std::vector<std::uint8_t> tmp(row);
    for (int y = 0; y < height_ / 2; ++y) {
        std::uint8_t* a = image.pixels.data() + std::size_t(y) * row;
        std::uint8_t* b = image.pixels.data() + std::size_t(height_ - 1 - y) * row;
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    return image;
}

} // namespace llum::gl
