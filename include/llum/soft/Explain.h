#pragma once

#include "llum/core/Lighting.h"
#include "llum/core/Material.h"
#include "llum/core/RenderOptions.h"
#include "llum/core/Scene.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace llum {

/// One light's share at a point, and why a term is zero when it is.
struct LightExplanation {
    LightTerms terms;
    std::string diffuseZero;  ///< empty, or why diffuse_i = 0
    std::string specularZero; ///< empty, or why specular_i = 0
};

/// SPEC §2 at one point, term by term.
struct LightingExplanation {
    glm::vec3 position{0.0f}; ///< P in SCO
    glm::vec3 normal{0.0f};   ///< unit N in SCO
    glm::vec3 view{0.0f};     ///< v = normalize(-P)
    Material material;
    glm::vec3 ambient{0.0f}; ///< Ia ka, once
    std::vector<LightExplanation> lights;
    glm::vec3 total{0.0f}; ///< ambient + sum of diffuse_i + specular_i
};

LightingExplanation explainLighting(const glm::vec3& P, const glm::vec3& N, const Material& m,
                                    const Scene& scene, const std::vector<EyeLight>& lights);

/// What the CPU pipeline computes for one pixel (`llum explain`).
struct PixelExplanation {
    int x = 0, y = 0; ///< the pixel; row 0 is the top
    Shading shading = Shading::Phong;
    bool hit = false; ///< false: the background shows
    /// Every fragment that reached the pixel, in drawing order (the depth test's candidates).
    struct Fragment {
        std::uint32_t object, triangle;
        float depth;
        bool front;
    };
    std::vector<Fragment> fragments;

    // The triangle that won the depth test.
    std::uint32_t object = 0, triangle = 0;
    std::array<std::uint32_t, 3> vertices{}; ///< mesh indices
    std::array<glm::vec3, 3> sca{};          ///< positions in SCA (world)
    std::array<glm::vec3, 3> sco{};          ///< positions in SCO
    std::array<glm::vec3, 3> window{};       ///< window x, y (row 0 at the top) and depth
    /// Per vertex: outside the view volume, so the clipper cut it away (window is then
    /// (0, 0, 0) when the vertex is behind the eye, w <= 0: it has no window position).
    std::array<bool, 3> vertexClipped{};
    bool clipped = false; ///< the triangle was clipped (weights then refer
                          ///< to the original vertices all the same)
    bool frontFacing = true;
    glm::vec3 screenWeights{0.0f};      ///< barycentrics in window space (affine)
    glm::vec3 perspectiveWeights{0.0f}; ///< perspective-corrected: what the varyings use
    float depth = 1.0f;

    // gouraud / flat / none: the colours the vertex stage wrote (the side that shows).
    std::array<glm::vec3, 3> vertexColors{};
    std::array<LightingExplanation, 3> vertexLighting{}; ///< flat, gouraud
    int provoking = 2;                                   ///< flat: the vertex whose colour fills
    /// flat: lit with the triangle's face normal (the vertex lighting above is then each
    /// corner lit with it), not the vertices' own normals.
    bool faceNormal = false;

    // phong: the interpolated varyings and the lighting at the fragment.
    glm::vec3 interpolatedNormal{0.0f}; ///< before renormalising
    LightingExplanation fragment;

    glm::vec3 color{0.0f};          ///< before clamping
    glm::u8vec4 rgba8{0};           ///< as written to the image
    std::optional<glm::u8vec4> gpu; ///< what the GPU renderer wrote there, when known
};

/// Runs the CPU pipeline for pixel (x, y) (row 0 at the top). Throws UsageError if the pixel
/// is outside the image.
PixelExplanation explainPixel(const Scene& scene, int x, int y, const RenderOptions& options = {});

/// Plain text, one value per line, for a student to read.
std::string explanationText(const PixelExplanation& e, const Scene& scene);

/// The same as one JSON object.
std::string explanationJson(const PixelExplanation& e, const Scene& scene);

} // namespace llum
