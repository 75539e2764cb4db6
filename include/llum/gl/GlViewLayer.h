#pragma once

// What only the viewer needs of the GPU renderer: overlays drawn over its last image, and
// that image copied into a window's framebuffer. A class of its own, so that headless
// rendering neither carries nor builds it.
#include "llum/gl/GlRenderer.h"

#include <glm/vec3.hpp>

#include <memory>

namespace llum {

/// What the viewer draws over the lit image (lines and points; depth-tested except markers).
struct OverlayOptions {
    bool wireframe = false;
    bool vertexNormals = false;
    bool faceNormals = false;
    bool lightMarkers = false;
    /// Each object's normals are drawn at its own length (normalOverlayLength) times this.
    float normalScale = 1.0f;
    float markerSize = 11.0f; ///< pixels
    glm::vec3 wireframeColor{0.05f, 0.05f, 0.05f};
    glm::vec3 vertexNormalColor{0.2f, 0.9f, 0.3f};
    glm::vec3 faceNormalColor{0.3f, 0.6f, 1.0f};
};

/// Works on the GlRenderer it is given (which must outlive it), on that renderer's context.
class GlViewLayer {
  public:
    explicit GlViewLayer(GlRenderer& renderer);
    ~GlViewLayer();
    GlViewLayer(const GlViewLayer&) = delete;
    GlViewLayer& operator=(const GlViewLayer&) = delete;

    /// Draws the overlays over the renderer's last draw(scene), with its depth buffer.
    void drawOverlays(const Scene& scene, const OverlayOptions& overlays);
    /// Copies the renderer's last image into framebuffer `framebuffer` (0: the window's) with
    /// its lower-left corner at (x, y), pixel for pixel.
    void blitTo(unsigned framebuffer, int x, int y);

  private:
    struct Impl;
    GlRenderer& renderer_;
    std::unique_ptr<Impl> impl_;
};

} // namespace llum
