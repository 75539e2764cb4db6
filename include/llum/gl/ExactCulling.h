#pragma once

// Which back faces a draw can leave out without changing a pixel (GlRenderer::setExactCulling,
// and the viewer's "yours" side): the facts of the mesh and of the view say that no back
// face can be the nearest except near the outline, and the triangles kept are chosen from
// their corners' window positions. Internal to llum_gl and llum_check.
#include "llum/core/Camera.h"
#include "llum/core/Mesh.h"
#include "llum/core/SurfaceFacts.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace llum::gl {

/// Per triangle, the triangles across its three edges (welded positions; none: ~0u).
using Neighbours = std::vector<std::array<std::uint32_t, 3>>;
Neighbours triangleNeighbours(const Mesh& m);

/// An affine TG's determinant and a bound on how far it stretches any direction; none for a
/// projective, singular or non-finite one.
struct AffineBounds {
    double det, stretch;
};
std::optional<AffineBounds> affineBounds(const glm::dmat4& m);

/// The object's bounding sphere in SCO (centre, radius with margins above float rounding).
std::pair<glm::dvec3, double> eyeSphere(const SurfaceFacts& surface, const glm::dmat4& m,
                                        double stretch, const glm::mat4& view);

/// Whether the back faces of a mesh with these facts, drawn under `tg` from `camera`, can be
/// left out without changing a pixel: the facts say that from anywhere outside it no ray
/// meets a back face before a front one, and the whole bounding sphere lies beyond the near
/// plane (so every ray starts outside it and every vertex has w > 0). `mirrored`: the TG
/// turns the outward faces' winding clockwise on the screen.
bool backFacesHidden(const SurfaceFacts& surface, const glm::mat4& tg, const glm::mat4& view,
                     const Camera& camera, bool& mirrored);

/// The window positions, in pixels, of a mesh's positions under `toClip` (every w > 0).
void windowPositions(const std::vector<glm::vec3>& positions, const glm::mat4& toClip, int width,
                     int height, std::vector<glm::vec2>& out);

/// The triangles of a culled draw, in the mesh's order: all but the back faces far from any
/// face that is not surely a back face on the screen (within two edges of one), so that the
/// triangles left out are never the nearest at a pixel. Its buffers are kept between views
/// (no allocation while the camera moves).
class TriangleChoice {
  public:
    /// `window`: each vertex's window position (pixels) as the rasteriser gets it.
    const std::vector<std::uint32_t>& choose(const std::vector<glm::vec2>& window,
                                             const std::vector<std::uint32_t>& indices,
                                             const Neighbours& neighbours, bool mirrored);

  private:
    std::array<std::vector<char>, 2> flags_;
    std::vector<std::uint32_t> kept_;
};

} // namespace llum::gl
