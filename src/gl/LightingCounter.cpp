#include "LightingCounter.h"

namespace llum::gl {

namespace {

// The layout qualifier that puts the fragment shader after the depth test
// (GL_ARB_shader_image_load_store, core in 4.2).
bool hasEarlyFragmentTests() {
    return gl::version() >= 42 || gl::hasExtension("GL_ARB_shader_image_load_store");
}

} // namespace

bool LightingCounter::supported() {
#ifdef __EMSCRIPTEN__
    return false; // WebGL2 has no atomic counters
#else
    if (gl::version() < 42 && !gl::hasExtension("GL_ARB_shader_atomic_counters"))
        return false;
    GLint vertex = 0, fragment = 0;
    glGetIntegerv(GL_MAX_VERTEX_ATOMIC_COUNTERS, &vertex);
    glGetIntegerv(GL_MAX_FRAGMENT_ATOMIC_COUNTERS, &fragment);
    return vertex > 0 && fragment > 0;
#endif
}

std::string LightingCounter::prelude(bool fragmentStage) {
    std::string s = "#extension GL_ARB_shader_atomic_counters : require\n";
    if (fragmentStage && hasEarlyFragmentTests())
        s += "#extension GL_ARB_shader_image_load_store : require\n#define EARLY_TESTS\n";
    return s + "#define COUNT_LIGHTING\n";
}

// WebGL2 has none of this: supported() is false there, and GlRenderer never counts.
#ifdef __EMSCRIPTEN__
void LightingCounter::reset() {}

std::uint64_t LightingCounter::read() {
    return 0;
}
#else
void LightingCounter::reset() {
    if (!buffer_)
        buffer_ = Buffer::create();
    const GLuint zero = 0;
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, buffer_.id());
    glBufferData(GL_ATOMIC_COUNTER_BUFFER, sizeof zero, &zero, GL_DYNAMIC_READ);
    glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, buffer_.id());
}

std::uint64_t LightingCounter::read() {
    // The shaders' increments reach the buffer's reads only after a barrier.
    if (gl::version() >= 42 || gl::hasExtension("GL_ARB_shader_image_load_store"))
        glMemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    glFinish();
    GLuint count = 0;
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, buffer_.id());
    glGetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof count, &count);
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
    return count;
}

#endif

} // namespace llum::gl
