#pragma once

#include "llum/core/Image.h"
#include "llum/core/Scene.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace llum {

namespace gl {
class RenderTarget;
struct OverlayMesh;
} // namespace gl

/// What the fragment program computes: the scene's shading mode, or a pass-through shader on
/// the same buffers (benchmarks: the cost of everything but lighting).
enum class DrawMode { Scene, Trivial };

/// Shader invocations counted by the driver between beginInvocationCount and
/// endInvocationCount (GL_ARB_pipeline_statistics_query).
struct ShaderInvocations {
    bool available = false;     ///< false: the driver has no such queries (counts are 0)
    std::uint64_t vertex = 0;   ///< GL_VERTEX_SHADER_INVOCATIONS_ARB
    std::uint64_t fragment = 0; ///< GL_FRAGMENT_SHADER_INVOCATIONS_ARB
};

/// Tag: run on the OpenGL 3.3 context the caller made current (a GLFW window's).
struct UseCurrentContext {};

/// The OpenGL 3.3 core renderer on a headless EGL context (surfaceless Mesa, or a GPU), or
/// on the caller's context. Construction throws GlError when no context can be had;
/// rendering throws GlError on shader or framebuffer failures.
class GlRenderer {
  public:
    GlRenderer();
    /// Uses the context current on the calling thread (it must stay current and outlive the
    /// renderer); draws go to the renderer's own framebuffer, as headless.
    explicit GlRenderer(UseCurrentContext);
    ~GlRenderer();
    GlRenderer(const GlRenderer&) = delete;
    GlRenderer& operator=(const GlRenderer&) = delete;

    /// Uploads the scene's meshes (one VAO per object) and renders it once.
    Image render(const Scene& scene);

    // Lower level, for benchmarks: upload once, draw many times, read back.
    void upload(const Scene& scene);
    void draw(const Scene& scene, DrawMode mode = DrawMode::Scene);
    void finish();
    Image readback();

    /// The pixels the uploaded scene's objects cover: the scene drawn on a black and on a
    /// white background, the pixels whose colour stays (llum::coveredPixels, ImageCompare.h).
    std::uint64_t coveredPixels(const Scene& scene);

    /// An object whose material is the same at every vertex is drawn with a program that reads
    /// the material from uniforms (fewer varyings; the same values, the same pixels). false:
    /// every object through its per-vertex material attributes, as the lecture draws them
    /// (for tests and benchmarks that compare the two). On by default.
    void setUniformMaterials(bool enabled);
    /// True if object `index` of the last upload is drawn that way (its material is uniform
    /// and the switch is on).
    bool drawsWithUniformMaterial(std::size_t index) const;

    /// Phong lit once per covered pixel: where the driver has GL_EXT_shader_framebuffer_fetch
    /// (llvmpipe does), a phong frame of single-sample objects with uniform materials (at most
    /// 16) can be drawn in two passes, the first writing each pixel's nearest unit SCO normal,
    /// point and material, the second lighting each covered pixel once with the same
    /// lighting.glsl: the same pixels as the forward draw, with the formula evaluated once
    /// per covered pixel instead of once per fragment drawn (docs/architecture.md). On by
    /// default where it wins on llvmpipe's figures (docs/benchmarks.md): 4 lights or more and
    /// a triangle drawn for every 10 pixels or more; `always`: wherever it can (tests). false:
    /// always the forward draw, the lecture's pipeline (`llum experiment cost`, `llum bench
    /// --sweep` and `llum bench`'s forward_phong).
    void setDeferredLighting(bool enabled, bool always = false);
    /// True if the driver can (GL_EXT_shader_framebuffer_fetch).
    bool hasDeferredLighting() const;
    /// True if the last draw lit deferred.
    bool drewDeferred() const;

    /// Leaves out the back faces no ray can reach first: an object whose mesh is closed and
    /// oriented outwards (llum/core/SurfaceFacts.h), with its bounding sphere wholly beyond the near
    /// plane, is drawn without its back faces but for those within two edges of a face that
    /// is not surely a back face on the screen (the outline, where snapping to the sub-pixel
    /// grid can let a back face win), in the mesh's order: the pixels of SPEC §2's both sides
    /// (docs/architecture.md). Chosen again when the view or the image size changes (about 25
    /// ns a triangle on the CPU). On by default; false: every object both sides as drawn. The
    /// scene's `cullBackFaces` extension culls every object either way.
    void setExactCulling(bool enabled);
    /// True if object `index` was drawn with its back faces culled in the last draw.
    bool culledBackFaces(std::size_t index) const;

    /// True if the driver counts shader invocations (GL_ARB_pipeline_statistics_query).
    bool hasInvocationQueries() const;
    /// Starts counting vertex and fragment shader invocations (around draw()); without the
    /// extension it does nothing. Not nested.
    void beginInvocationCount();
    /// Stops counting and waits for the counts (`available` false without the extension).
    ShaderInvocations endInvocationCount();

    /// True if the driver can count lighting evaluations (GL_ARB_shader_atomic_counters in
    /// the vertex and fragment stages; llvmpipe has it).
    bool hasLightingCounter() const;
    /// Draws the uploaded scene once with the counting variant of its programs, which adds 1
    /// to an atomic counter wherever the lighting formula runs: per vertex and side in flat
    /// and gouraud (twice a vertex when two-sided), per fragment in phong, after the depth
    /// test as in the timed program (a fragment hidden when drawn is not lit); none in
    /// `none`. Returns the count (nullopt without hasLightingCounter()). The counter costs
    /// time: never time this draw.
    std::optional<std::uint64_t> countLightingEvaluations(const Scene& scene);

    // For the viewer.
    /// Re-uploads object `index` of the scene alone (after buildObject or a material change);
    /// buffers of the same size are overwritten in place, not reallocated.
    void uploadObject(const Scene& scene, std::size_t index);
    /// GL_RENDERER and GL_VERSION of the context.
    std::string deviceName() const;

  private:
    friend class GlViewLayer; // draws over the last image and blits it (llum/gl/GlViewLayer.h)
    /// The target of the last draw (null before any).
    gl::RenderTarget* lastTarget() const;
    /// The uploaded objects of `scene`, as the overlays draw them.
    std::vector<gl::OverlayMesh> overlayMeshes(const Scene& scene) const;

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace llum
