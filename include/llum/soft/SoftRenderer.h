#pragma once

#include "llum/core/Image.h"
#include "llum/core/RenderOptions.h"
#include "llum/core/Scene.h"

namespace llum {

/// The CPU reference renderer: the GPU pipeline of GlRenderer, stage by stage, with no
/// OpenGL. Vertex stage (SPEC §2 in C++ for flat and gouraud), clipping (near and far
/// planes, and a guard band), perspective division and viewport, rasterisation with
/// OpenGL's pixel centres and top-left fill rule on 8-bit sub-pixel fixed point (as
/// llvmpipe), perspective-correct interpolation, GL_LESS depth test, then the fragment
/// stage (phong lights here). One sample per pixel: `scene.image.samples` is ignored.
/// Throws Error if an object's mesh has no normals or materials.
class SoftRenderer {
  public:
    /// Flat shading with face normals (litWithFaceNormals) draws facetedForDrawing(scene).
    Image render(const Scene& scene, const RenderOptions& options = {}) const;

  private:
    Image renderDrawn(const Scene& scene, const RenderOptions& options) const;
};

} // namespace llum
