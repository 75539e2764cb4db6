#pragma once

// llum_gl's one way to OpenGL, public under its RAII objects and Program: libepoxy natively
// (OpenGL 3.3 core), and under emscripten the OpenGL ES 3.0 header that WebGL2 implements. The
// version and extension checks go through gl::version() and gl::hasExtension(), which are
// libepoxy's natively; the few entry points and enums that the shared code names but WebGL2
// lacks are stood in for below, where they are never reached on the web.

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>

#include <cstdio>
#include <cstring>
#else
#include <epoxy/gl.h>
#endif

namespace llum::gl {

#ifdef __EMSCRIPTEN__

/// The first line of every shader stage: GLSL ES 3.00 with full precision, so that the one
/// lighting.glsl computes in the same floats as natively.
inline constexpr const char* SHADER_PRELUDE =
    "#version 300 es\nprecision highp float;\nprecision highp int;\n";
/// The version GlRenderer needs: OpenGL ES 3.0 (WebGL2), as gl::version() counts it.
inline constexpr int REQUIRED_VERSION = 30;
inline constexpr const char* REQUIRED_NAME = "WebGL2 (OpenGL ES 3.0)";

/// The context's OpenGL ES version as 10 * major + minor (emscripten's GL_VERSION reads
/// "OpenGL ES 3.0 (WebGL 2.0 ...)"); 0 when it says no such thing.
inline int version() {
    const auto* text = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const char* es = text ? std::strstr(text, "OpenGL ES ") : nullptr;
    int major = 0, minor = 0;
    if (es == nullptr || std::sscanf(es, "OpenGL ES %d.%d", &major, &minor) != 2)
        return 0;
    return 10 * major + minor;
}

/// True if the context lists the extension (emscripten names WebGL's with a "GL_" prefix).
inline bool hasExtension(const char* name) {
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
        if (e != nullptr && std::strcmp(e, name) == 0)
            return true;
    }
    return false;
}

#else

inline constexpr const char* SHADER_PRELUDE = "#version 330 core\n";
inline constexpr int REQUIRED_VERSION = 33;
inline constexpr const char* REQUIRED_NAME = "OpenGL 3.3";

/// The context's OpenGL version as 10 * major + minor (libepoxy's).
inline int version() {
    return epoxy_gl_version();
}

/// True if the context has the extension (libepoxy's).
inline bool hasExtension(const char* name) {
    return epoxy_has_gl_extension(name);
}

#endif

} // namespace llum::gl

#ifdef __EMSCRIPTEN__
// OpenGL ES spells it with a float.
inline void glClearDepth(double depth) {
    glClearDepthf(GLfloat(depth));
}
// GL_ARB_pipeline_statistics_query, which no WebGL context has: GlRenderer's
// hasInvocationQueries() is false there, so these are never used.
inline constexpr GLenum GL_VERTEX_SHADER_INVOCATIONS_ARB = 0x82F0;
inline constexpr GLenum GL_FRAGMENT_SHADER_INVOCATIONS_ARB = 0x82F4;
inline void glGetQueryObjectui64v(GLuint, GLenum, GLuint64* value) {
    *value = 0;
}
// WebGL2 always takes the last vertex for flat outputs (the lecture's convention, which the
// student's program is drawn with: src/check/StudentRenderer.cpp) and has no way to ask for
// another.
inline constexpr GLenum GL_LAST_VERTEX_CONVENTION = 0x8E4E;
inline void glProvokingVertex(GLenum) {}
// WebGL2's getBufferSubData, which emscripten implements (library_webgl2.js) but OpenGL ES
// 3.0's header does not declare.
extern "C" void glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data);
#endif
