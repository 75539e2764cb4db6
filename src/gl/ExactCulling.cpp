// Which back faces a draw can leave out without changing a pixel (ExactCulling.h).
#include "llum/gl/ExactCulling.h"

#include "llum/core/Normals.h"

#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace llum::gl {

Neighbours triangleNeighbours(const Mesh& m) {
    std::uint32_t count = 0;
    const std::vector<std::uint32_t> weld = weldIds(m, count);
    const std::size_t n = m.indices.size() / 3;
    Neighbours out(n, {~0u, ~0u, ~0u});
    std::vector<std::pair<std::uint64_t, std::uint32_t>> edges;
    edges.reserve(3 * n);
    for (std::size_t t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k) {
            std::uint64_t a = weld[m.indices[3 * t + k]], b = weld[m.indices[3 * t + (k + 1) % 3]];
            if (a > b)
                std::swap(a, b);
            edges.push_back({(a << 32) | b, std::uint32_t(3 * t + k)});
        }
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i + 1 < edges.size(); ++i)
        if (edges[i].first == edges[i + 1].first &&
            (i + 2 >= edges.size() || edges[i + 2].first != edges[i].first) &&
            (i == 0 || edges[i - 1].first != edges[i].first)) {
            const std::uint32_t x = edges[i].second, y = edges[i + 1].second;
            out[x / 3][x % 3] = y / 3;
            out[y / 3][y % 3] = x / 3;
        }
    return out;
}

std::optional<AffineBounds> affineBounds(const glm::dmat4& m) {
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
        return std::nullopt;
    const glm::dmat3 linear(m);
    const double det = glm::determinant(linear);
    // The square root of the largest eigenvalue of LᵀL, bounded by its largest absolute row
    // sum (Gershgorin; exact for a rotation times a scale along the axes, as TGs usually are).
    const glm::dmat3 gram = glm::transpose(linear) * linear;
    double stretch2 = 0.0;
    for (int r = 0; r < 3; ++r)
        stretch2 =
            std::max(stretch2, std::abs(gram[0][r]) + std::abs(gram[1][r]) + std::abs(gram[2][r]));
    const double stretch = std::sqrt(stretch2);
    if (!std::isfinite(det) || !std::isfinite(stretch) ||
        std::abs(det) <= 1e-12 * stretch * stretch * stretch)
        return std::nullopt;
    return AffineBounds{det, stretch};
}

// The view is a rotation and a translation (lookAt): it keeps lengths, to float rounding.
std::pair<glm::dvec3, double> eyeSphere(const SurfaceFacts& surface, const glm::dmat4& m,
                                        double stretch, const glm::mat4& view) {
    const glm::dvec4 centre = glm::dmat4(view) * (m * glm::dvec4(glm::dvec3(surface.center), 1.0));
    return {glm::dvec3(centre), double(surface.radius) * stretch * (1.0 + 1e-4) + 1e-6};
}

// The facts of the mesh say that from anywhere outside it no ray meets a back face before a
// front one (SurfaceFacts); this frame's test says the rays start outside: the whole bounding
// sphere lies beyond the near plane (so the eye, and every ray's start where the near plane
// would clip, is outside it). Every vertex then has w > 0, so the rasteriser's facing is the
// geometric one. Conservative in double precision, with margins above float rounding;
// anything unusual (a projective or singular TG) draws both sides, as SPEC §2 says.
bool backFacesHidden(const SurfaceFacts& surface, const glm::mat4& tg, const glm::mat4& view,
                     const Camera& camera, bool& mirrored) {
    if (!surface.backFacesHiddenFromOutside())
        return false;
    const glm::dmat4 m(tg);
    const std::optional<AffineBounds> a = affineBounds(m);
    if (!a)
        return false;
    const auto [centre, radius] = eyeSphere(surface, m, a->stretch, view);
    const double nearest = -centre.z - radius; // distance of the sphere's front from the eye
    if (!(nearest > double(camera.near) * (1.0 + 1e-4) + 1e-4 * radius))
        return false;
    mirrored = a->det < 0.0; // a mirroring TG turns the outward faces' winding clockwise
    return true;
}

void windowPositions(const std::vector<glm::vec3>& positions, const glm::mat4& toClip, int width,
                     int height, std::vector<glm::vec2>& out) {
    // Float is ample: its rounding is below 1e-3 pixel where the margin is 1/64 of the
    // perimeter.
    out.resize(positions.size());
    const glm::vec2 half(0.5f * float(width), 0.5f * float(height));
    for (std::size_t v = 0; v < out.size(); ++v) {
        const glm::vec4 c = toClip * glm::vec4(positions[v], 1.0f);
        out[v] = (glm::vec2(c) / c.w + 1.0f) * half;
    }
}

// A triangle's facing is "surely" back when its window-space area is below minus a margin
// above what snapping the corners to the rasteriser's sub-pixel grid (1/256 pixel) and float
// rounding can change. The same triangles in the same order as the full draw, less some: a
// depth tie goes the same way.
const std::vector<std::uint32_t>& TriangleChoice::choose(const std::vector<glm::vec2>& win,
                                                         const std::vector<std::uint32_t>& indices,
                                                         const Neighbours& neighbours,
                                                         bool mirrored) {
    const std::size_t n = indices.size() / 3;
    std::vector<char>& notBack = flags_[0];
    std::vector<char>& near = flags_[1];
    notBack.resize(n);
    near.resize(n);
    const float sign = mirrored ? -1.0f : 1.0f;
    const std::uint32_t* idx = indices.data();
    for (std::size_t t = 0; t < n; ++t) {
        const glm::vec2 a = win[idx[3 * t]], b = win[idx[3 * t + 1]], c = win[idx[3 * t + 2]];
        const glm::vec2 ab = b - a, ac = c - a, bc = c - b;
        const float area2 = sign * (ab.x * ac.y - ac.x * ab.y);
        // The perimeter's L1 length: at least its length, so the margin only grows.
        const float perimeter = std::abs(ab.x) + std::abs(ab.y) + std::abs(ac.x) + std::abs(ac.y) +
                                std::abs(bc.x) + std::abs(bc.y);
        notBack[t] = !(area2 < -(4.0f / 256.0f * perimeter + 1e-6f));
    }
    for (int ring = 0; ring < 2; ++ring) {
        for (std::size_t t = 0; t < n; ++t) {
            bool x = notBack[t];
            for (std::uint32_t nb : neighbours[t])
                x = x || nb == ~0u || notBack[nb];
            near[t] = x;
        }
        notBack.swap(near);
    }
    kept_.clear();
    for (std::size_t t = 0; t < n; ++t)
        if (notBack[t])
            kept_.insert(kept_.end(), idx + 3 * t, idx + 3 * t + 3);
    return kept_;
}

} // namespace llum::gl
