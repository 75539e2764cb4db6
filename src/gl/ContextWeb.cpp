// The web build's HeadlessContext (web/CMakeLists.txt builds this file instead of
// Context.cpp): a page has no EGL. The page makes a WebGL2 context on a canvas itself
// (web/src/WebGl.cpp) and hands it to GlRenderer(UseCurrentContext{}).

#include "llum/gl/Context.h"

#include "llum/core/Error.h"

namespace llum::gl {

struct HeadlessContext::Impl {};

HeadlessContext::HeadlessContext() {
    throw GlError("a page has no headless OpenGL context: make a WebGL2 context current and "
                  "use GlRenderer(UseCurrentContext{})");
}

HeadlessContext::~HeadlessContext() = default;

void HeadlessContext::makeCurrent() {}

std::string HeadlessContext::description() const {
    return "WebGL2";
}

} // namespace llum::gl
