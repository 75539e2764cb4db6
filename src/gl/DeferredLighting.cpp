#include "DeferredLighting.h"

#include "llum/gl/GlApi.h"

#include "llum/gl/RenderTarget.h"

#include "llum/core/Error.h"

namespace llum::gl {

namespace {

void storage(Renderbuffer& rb, GLenum attachment, int w, int h) {
    rb = Renderbuffer::create();
    glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb.id());
}

} // namespace

bool DeferredLighting::supported() {
    return gl::hasExtension("GL_EXT_shader_framebuffer_fetch");
}

void DeferredLighting::beginGeometry(const RenderTarget& target) {
    if (target.framebuffer() != framebuffer_ || target.width() != width_ ||
        target.height() != height_) {
        framebuffer_ = target.framebuffer();
        width_ = target.width();
        height_ = target.height();
        storage(normal_, GL_COLOR_ATTACHMENT1, width_, height_);
        storage(position_, GL_COLOR_ATTACHMENT2, width_, height_);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            framebuffer_ = 0;
            throw GlError("the driver cannot attach the deferred lighting's RGBA32F buffers");
        }
    }
    const GLenum buffers[] = {GL_NONE, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glDrawBuffers(3, buffers);
    const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 1, zero);
    glClearBufferfv(GL_COLOR, 2, zero);
}

void DeferredLighting::light(const PixelBox& box) {
    if (!empty_)
        empty_ = VertexArray::create();
    const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glDrawBuffers(3, buffers);
    const GLboolean depthTest = glIsEnabled(GL_DEPTH_TEST);
    const GLboolean cull = glIsEnabled(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST); // no depth is written either
    glDisable(GL_CULL_FACE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
    glBindVertexArray(empty_.id());
    if (box.x1 > box.x0 && box.y1 > box.y0)
        glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDisable(GL_SCISSOR_TEST);
    if (depthTest)
        glEnable(GL_DEPTH_TEST);
    if (cull)
        glEnable(GL_CULL_FACE);
    const GLenum color = GL_COLOR_ATTACHMENT0;
    glDrawBuffers(1, &color);
}

} // namespace llum::gl
