#include "WebGl.h"

#include "llum/core/Error.h"
#include "llum/gl/GlRenderer.h"

#include <emscripten/html5.h>

namespace llum::web {

int makeWebGl2Context(const std::string& selector) {
    EmscriptenWebGLContextAttributes a;
    emscripten_webgl_init_context_attributes(&a);
    a.majorVersion = 2; // WebGL2 is OpenGL ES 3.0: GlRenderer's GLSL ES 3.00 programs
    a.minorVersion = 0;
    // Nothing is drawn to the canvas itself: GlRenderer draws into its own framebuffer.
    a.alpha = false;
    a.depth = false;
    a.stencil = false;
    a.antialias = false;
    a.failIfMajorPerformanceCaveat = false; // a software WebGL (SwiftShader) will do
    const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context =
        emscripten_webgl_create_context(selector.c_str(), &a);
    if (context <= 0)
        throw GlError("the browser gives no WebGL2 context");
    if (emscripten_webgl_make_context_current(context) != EMSCRIPTEN_RESULT_SUCCESS) {
        emscripten_webgl_destroy_context(context);
        throw GlError("the page's WebGL2 context cannot be made current");
    }
    return int(context);
}

WebGlRenderer::WebGlRenderer(const std::string& selector) {
    context_ = makeWebGl2Context(selector);
    const auto context = EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(context_);
    try {
        renderer_ = std::make_unique<GlRenderer>(UseCurrentContext{});
    } catch (...) {
        emscripten_webgl_destroy_context(context);
        throw;
    }
}

WebGlRenderer::~WebGlRenderer() {
    renderer_.reset(); // its GL objects go while the context is current
    emscripten_webgl_destroy_context(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(context_));
}

Image WebGlRenderer::render(const Scene& scene, bool upload) {
    emscripten_webgl_make_context_current(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(context_));
    if (upload)
        renderer_->upload(scene);
    renderer_->draw(scene);
    return renderer_->readback();
}

std::string WebGlRenderer::deviceName() const {
    return renderer_->deviceName();
}

} // namespace llum::web
