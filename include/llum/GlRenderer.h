#pragma once

#include "llum/Image.h"
#include "llum/Scene.h"

#include <memory>

namespace llum {

/// What the fragment program computes: the scene's shading mode, or a pass-through shader on
/// the same buffers (benchmarks: the cost of everything but lighting).
enum class DrawMode { Scene, Trivial };

/// The OpenGL 3.3 core renderer on a headless EGL context (surfaceless Mesa, or a GPU).
/// Construction throws GlError when no context can be had; rendering throws GlError on
/// shader or framebuffer failures.
class GlRenderer {
  public:
    GlRenderer();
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

    /// GL_RENDERER and GL_VERSION of the context.
    std::string deviceName() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace llum
