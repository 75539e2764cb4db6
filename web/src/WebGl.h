#pragma once

// llum's GlRenderer (src/gl) on a WebGL2 context of the page: the page's GPU renderer.

#include "llum/core/Image.h"
#include "llum/core/Scene.h"

#include <memory>
#include <string>

namespace llum {
class GlRenderer;
}

namespace llum::web {

/// A WebGL2 context of the canvas `selector` ("#gl-canvas"), made current: drawn into
/// framebuffers of its own only (no alpha, depth or antialiasing on the canvas), a software
/// WebGL (SwiftShader) accepted. Returns its EMSCRIPTEN_WEBGL_CONTEXT_HANDLE; throws GlError
/// when the browser gives none or it cannot be made current.
int makeWebGl2Context(const std::string& selector);

class WebGlRenderer {
  public:
    /// Makes a WebGL2 context on the canvas `selector` ("#gl-canvas") current and a
    /// GlRenderer on it. Throws GlError when the browser gives no WebGL2 context.
    explicit WebGlRenderer(const std::string& selector);
    ~WebGlRenderer();
    WebGlRenderer(const WebGlRenderer&) = delete;
    WebGlRenderer& operator=(const WebGlRenderer&) = delete;

    /// Draws the scene into GlRenderer's own framebuffer and reads it back (the canvas's
    /// drawing buffer is never drawn to); uploads the meshes first when `upload` is true.
    Image render(const Scene& scene, bool upload);
    /// GL_RENDERER and GL_VERSION of the context.
    std::string deviceName() const;

  private:
    int context_ = 0; ///< EMSCRIPTEN_WEBGL_CONTEXT_HANDLE
    std::unique_ptr<GlRenderer> renderer_;
};

} // namespace llum::web
