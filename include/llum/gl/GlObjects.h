#pragma once

#include "llum/gl/GlApi.h"

#include <utility>

namespace llum::gl {

/// A move-only owner of one OpenGL object name: copy deleted, noexcept move, the object
/// deleted in the destructor. `Traits` says how to create and delete one of its kind.
template <class Traits> class Object {
  public:
    /// Creates a new object of the kind (needs a current context).
    static Object create() { return Object(Traits::create()); }

    Object() noexcept = default;
    explicit Object(GLuint id) noexcept : id_(id) {}
    ~Object() { reset(); }

    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    Object(Object&& other) noexcept : id_(other.release()) {}
    Object& operator=(Object&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = other.release();
        }
        return *this;
    }

    GLuint id() const noexcept { return id_; }
    explicit operator bool() const noexcept { return id_ != 0; }

    /// Gives up ownership: the caller deletes the object.
    GLuint release() noexcept { return std::exchange(id_, 0); }

    void reset() noexcept {
        if (id_ != 0)
            Traits::destroy(id_);
        id_ = 0;
    }

  private:
    GLuint id_ = 0;
};

struct BufferTraits {
    static GLuint create() {
        GLuint id = 0;
        glGenBuffers(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
    static GLuint create() {
        GLuint id = 0;
        glGenVertexArrays(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct FramebufferTraits {
    static GLuint create() {
        GLuint id = 0;
        glGenFramebuffers(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct RenderbufferTraits {
    static GLuint create() {
        GLuint id = 0;
        glGenRenderbuffers(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
struct ShaderTraits {
    static void destroy(GLuint id) { glDeleteShader(id); }
};
struct ProgramTraits {
    static GLuint create() { return glCreateProgram(); }
    static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct QueryTraits {
    static GLuint create() {
        GLuint id = 0;
        glGenQueries(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};

using Buffer = Object<BufferTraits>;
using VertexArray = Object<VertexArrayTraits>;
using Framebuffer = Object<FramebufferTraits>;
using Renderbuffer = Object<RenderbufferTraits>;
using Shader = Object<ShaderTraits>; ///< created with glCreateShader(stage), see Program.cpp
using ProgramObject = Object<ProgramTraits>;
using Query = Object<QueryTraits>;

} // namespace llum::gl
