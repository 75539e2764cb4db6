#pragma once

// llum check's binder, public for the front ends that draw a student's program themselves (the
// page's student pair): the program compiled on the current context, its active variables
// read back, and scenes drawn through the roles of an Interface (llum/check/Check.h).

#include "llum/check/Check.h"
#include "llum/core/Image.h"
#include "llum/core/Scene.h"

#include <glm/ext/vector_int4.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace llum::check {

/// Int uniforms (and int arrays) the trace sets after the roles: name -> values.
using IntUniforms = std::vector<std::pair<std::string, std::vector<int>>>;

/// One program's two stages: pieces of source, each named for error messages.
struct ProgramSource {
    std::vector<std::pair<std::string, std::string>> vertex, fragment; ///< (name, text)
};

/// The student's (or a variant's) program on the current context, its active variables
/// read back, and probes drawn through the roles of an Interface.
class StudentRenderer {
  public:
    /// Exact: the back faces that cannot be seen are left out where that changes no pixel
    /// (the viewer's "yours" side, every frame): a render with a geometryVersion checks, once
    /// per view, that the program's gl_Position is the camera's projection of each vertex
    /// (captured by transform feedback) and then draws what GlRenderer's exact culling would.
    enum class Culling { Off, Exact };
    /// Compiles and links; throws GlError with the lines mapped to the pieces' names.
    /// `feedback`: the vertex outputs to capture by transform feedback (the trace's).
    explicit StudentRenderer(const ProgramSource& source, Culling culling = Culling::Off,
                             const std::vector<std::string>& feedback = {});
    ~StudentRenderer();
    StudentRenderer(const StudentRenderer&) = delete;
    StudentRenderer& operator=(const StudentRenderer&) = delete;

    const std::vector<ActiveVariable>& attributes() const;
    const std::vector<ActiveVariable>& uniforms() const;

    /// Draws the scene: attributes by the student's names, uniforms by role; posFocus as a
    /// vec3 or vec4 (w = 1), in world or eye space; a light array and count when there is one.
    /// `geometryVersion` (not 0): the meshes are those of the last render with that number,
    /// so their buffers are drawn again without an upload.
    Image render(const Scene& scene, const Interface& roles, LightSpace space,
                 std::uint64_t geometryVersion = 0);
    /// The triangles the last render drew.
    std::size_t drawnTriangles() const;

    /// From now on drawPixel and drawFloat draw each triangle's corners as vertices of their
    /// own, not indexed: gl_VertexID / 3 is then the triangle's index (the trace's substitute
    /// for gl_PrimitiveID, which WebGL2 lacks). The same positions give the same pixels.
    void drawTrianglesApart();
    /// The trace's draw: the scene at its size into `outputs` RGBA32F colours, pixel (x, y)
    /// alone (row 0 at the top; a scissor, so the rasterisation is the render's), every
    /// triangle drawn; returns each output's value there. `ints` are set after the roles;
    /// `objectUniform` gets each object's index.
    std::vector<glm::vec4> drawPixel(const Scene& scene, const Interface& roles, LightSpace space,
                                     int x, int y, int outputs, const IntUniforms& ints,
                                     const std::string& objectUniform);
    /// The same over the whole image: output `k`'s value at every pixel, row 0 at the top,
    /// for each k in `read`.
    std::vector<std::vector<glm::vec4>> drawFloat(const Scene& scene, const Interface& roles,
                                                  LightSpace space, int outputs,
                                                  const IntUniforms& ints,
                                                  const std::string& objectUniform,
                                                  const std::vector<int>& read);
    /// The program (linked with `feedback`) run on three vertices of one object as points,
    /// the rasteriser off: the captured outputs, `perVertex` vec4s each, vertex by vertex.
    std::vector<glm::vec4> feedbackVertices(const Scene& scene, const Interface& roles,
                                            LightSpace space, std::size_t object,
                                            const std::array<std::uint32_t, 3>& vertices,
                                            int perVertex, const IntUniforms& ints);

  private:
    /// What bind() set that the draws need.
    struct Frame {
        glm::mat4 view{1.0f}, proj{1.0f};
        std::vector<glm::vec4> pos;
        std::vector<glm::vec3> color;
        int lights = 0;
    };
    Frame bind(const Scene& scene, const Interface& roles, LightSpace space);
    void upload(const Scene& scene, const Interface& roles, std::uint64_t geometryVersion);
    /// Draws every object into the float target (made for `outputs` at the scene's size),
    /// within the scissor rectangle when `scissor`.
    void drawFloatTarget(const Scene& scene, const Interface& roles, LightSpace space, int outputs,
                         const IntUniforms& ints, const std::string& objectUniform,
                         const glm::ivec4* scissor);

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace llum::check
