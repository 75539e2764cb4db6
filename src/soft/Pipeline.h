#pragma once

// The stages of the CPU reference renderer, in the order the GPU runs them (tinyrenderer's
// IShader split: vertex() then fragment()). Internal to the library; the tests include it
// to check each stage by hand.

#include "llum/core/Lighting.h"
#include "llum/core/RenderOptions.h"
#include "llum/core/Scene.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace llum::soft {

/// llvmpipe snaps window positions to 1/256 pixel before its edge functions.
inline constexpr int SUBPIXEL_BITS = 8;
inline constexpr std::int64_t FIXED_ONE = std::int64_t(1) << SUBPIXEL_BITS;

// ---- vertex stage (llum.vert) ----------------------------------------------------------

/// What llum.vert writes for one vertex.
struct VertexOut {
    glm::vec4 clip;   ///< gl_Position = proj * view * TG * vertex
    glm::vec3 sco;    ///< vertexSCO.xyz (VSCO)
    glm::vec3 normal; ///< NormalMatrix * normal, not normalised (NSCO)
    glm::vec3 front;  ///< fcolor: the lit colour (flat, gouraud) or kd (none)
    glm::vec3 back;   ///< fcolorBack: lit with -N when two-sided, else = front
};

/// The uniforms and every object's vertex outputs.
struct Frame {
    glm::mat4 view{1.0f}, proj{1.0f};
    std::vector<EyeLight> lights; ///< at most MAX_LIGHTS, attenuation (1,0,0) when directional
    std::vector<glm::mat3> normalMatrices;
    std::vector<std::vector<VertexOut>> vertices; ///< per object
};

/// The material a vertex carries (matamb, matdiff, matspec, matshin).
Material vertexMaterial(const Mesh& mesh, std::uint32_t v);

/// Runs the vertex stage of every object (in parallel over `threads` when > 1).
Frame vertexStage(const Scene& scene, int threads);

// ---- primitive assembly, clipping ------------------------------------------------------

/// A vertex of a clipped polygon: its clip position and its barycentric coordinates in the
/// original triangle (each varying is then the same combination of the original three).
struct ClipVertex {
    glm::vec4 clip;
    glm::vec3 bary;
};

/// Up to 3 + 6 vertices: a triangle clipped against six planes.
struct ClipPolygon {
    std::array<ClipVertex, 9> v;
    int count = 0;
};

/// Clips against the near and far planes (-w <= z <= w) always, and against x, y = ±g w
/// (a guard band far outside the viewport, as the GPU's) only when a vertex is outside it.
/// `guard` is g. Returns the polygon (count 0: nothing left).
ClipPolygon clipTriangle(const std::array<glm::vec4, 3>& clip, float guard);

/// The guard band g for an image size: window coordinates stay within 2^20 pixels.
float guardBand(int width, int height);

// ---- triangle setup and rasterisation ---------------------------------------------------

/// A triangle in window space (OpenGL's: y = 0 is the bottom row), ready to rasterise.
struct SetupTriangle {
    std::array<std::int64_t, 3> fx, fy; ///< snapped positions minus the pixel-centre offset,
                                        ///< in 1/256 pixel: pixel (x, y)'s centre is (256x, 256y)
    std::array<std::int64_t, 3> dx,
        dy; ///< edge i (opposite vertex i): E_i = dx (X - fx) + dy (Y - fy)
    std::array<std::int64_t, 3> ex, ey; ///< the point each edge function is taken from
    std::array<std::int64_t, 3> bias; ///< 0 on a top-left edge, 1 otherwise (E - bias >= 0 inside)
    std::int64_t area = 0;            ///< twice the area, in 1/256^2 pixel, > 0
    std::array<float, 3> z;           ///< window depth (0..1)
    std::array<float, 3> invW;        ///< 1 / clip w
    std::array<glm::vec3, 3> bary;    ///< original-triangle barycentrics of each vertex
    std::array<glm::vec2, 3> window;  ///< window positions before snapping
    /// Interpolation planes from the unsnapped positions, as the GPU's (llvmpipe sets up its
    /// attribute planes from the float positions; only coverage uses the snapped ones):
    /// lambda_i(x, y) = la[i] x + lb[i] y + lc[i], and the window depth z(x, y) likewise.
    std::array<double, 3> la, lb, lc;
    double za = 0, zb = 0, zc = 0;
    int minX = 0, minY = 0, maxX = -1, maxY = -1; ///< pixels to visit, inclusive
    std::uint32_t object = 0, triangle = 0;
    bool front = true; ///< counter-clockwise in window space, as gl_FrontFacing
};

/// Perspective division, viewport, snapping and edge setup of one clipped triangle.
/// False when it covers no pixel centre's bounding box or has zero area after snapping.
bool setupTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, int width,
                   int height, SetupTriangle& out);

/// The three edge functions at pixel (x, y)'s centre; the pixel is covered when each is
/// >= 0 (the top-left rule is in the bias).
inline std::array<std::int64_t, 3> edgesAt(const SetupTriangle& t, int x, int y) {
    const std::int64_t X = std::int64_t(x) * FIXED_ONE, Y = std::int64_t(y) * FIXED_ONE;
    std::array<std::int64_t, 3> e;
    for (int i = 0; i < 3; ++i)
        e[i] = t.dx[i] * (X - t.ex[i]) + t.dy[i] * (Y - t.ey[i]);
    return e;
}

inline bool covers(const SetupTriangle& t, const std::array<std::int64_t, 3>& e) {
    return e[0] >= t.bias[0] && e[1] >= t.bias[1] && e[2] >= t.bias[2];
}

/// The weights of one fragment.
struct Weights {
    glm::vec3 screen;         ///< barycentrics in window space (the sub-triangle's vertices)
    glm::vec3 perspective;    ///< perspective-corrected (or = screen when affine)
    glm::vec3 original;       ///< `perspective` expressed on the original triangle's vertices
    glm::vec3 originalAffine; ///< `screen` expressed on the original triangle's vertices
    float depth;              ///< window z, interpolated in window space
};

/// The weights at pixel (x, y)'s centre.
Weights weightsAt(const SetupTriangle& t, int x, int y, Interpolation interpolation);

/// The depth buffer's largest value (24 bits, what glClearDepth(1) writes).
inline constexpr std::uint32_t DEPTH_MAX = (1u << 24) - 1;

/// Window depth at pixel (x, y)'s centre (a plane in window space, clamped to the depth
/// range), quantised to 24 bits as the GPU's depth buffer stores it.
inline std::uint32_t depthAt(const SetupTriangle& t, int x, int y) {
    const double z = t.za * (x + 0.5) + t.zb * (y + 0.5) + t.zc;
    return std::uint32_t(std::lrint(std::clamp(z, 0.0, 1.0) * double(DEPTH_MAX)));
}

/// Calls fn(x, y, edges) for every covered pixel centre of `t` in rows [y0, y1) (GL rows).
template <class F> void rasterise(const SetupTriangle& t, int y0, int y1, F&& fn) {
    const int ya = std::max(t.minY, y0), yb = std::min(t.maxY, y1 - 1);
    for (int y = ya; y <= yb; ++y) {
        std::array<std::int64_t, 3> e = edgesAt(t, t.minX, y);
        for (int x = t.minX; x <= t.maxX; ++x) {
            if (covers(t, e))
                fn(x, y, e);
            for (int i = 0; i < 3; ++i)
                e[i] += t.dx[i] * FIXED_ONE;
        }
    }
}

/// The triangles of one object, clipped and set up, in submission order.
void assemble(const Scene& scene, const Frame& frame, std::size_t object, std::size_t first,
              std::size_t last, std::vector<SetupTriangle>& out);

// ---- fragment stage (llum.frag) --------------------------------------------------------

/// The varyings of the phong fragment shader at a fragment.
struct PhongInputs {
    glm::vec3 normal;   ///< interpolated NSCO, not normalised
    glm::vec3 position; ///< interpolated VSCO
    Material material;  ///< interpolated matamb, matdiff, matspec, matshin
};

PhongInputs phongInputs(const Scene& scene, const Frame& frame, const SetupTriangle& t,
                        const glm::vec3& w);

/// The original triangle's vertex whose flat colour fills it (the provoking one), 0..2.
int provokingCorner(const Scene& scene);

/// The colour the fragment shader writes, unclamped.
glm::vec3 fragmentColor(const Scene& scene, const Frame& frame, const SetupTriangle& t,
                        const glm::vec3& w);

/// round(255 * clamp(c, 0, 1)), as the framebuffer converts.
std::uint8_t toUnorm8(float c);

} // namespace llum::soft
