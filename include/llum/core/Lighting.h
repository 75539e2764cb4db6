#pragma once

#include "llum/core/Material.h"
#include "llum/core/Scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <span>
#include <vector>

namespace llum {

/// A light in SCO as the shaders receive it: position.w = 1 for a point light, 0 for a
/// directional one (xyz then points towards the light, unit length).
struct EyeLight {
    glm::vec4 position;
    glm::vec3 color;
    glm::vec3 attenuation;
};

/// The scene's lights in SCO: world-space ones transformed by `view`, eye-space ones as given.
std::vector<EyeLight> eyeLights(const Scene& scene, const glm::mat4& view);

/// What one light contributes at a point, with the intermediate values (for `explain`).
struct LightTerms {
    glm::vec3 L{0.0f};
    glm::vec3 R{0.0f}; ///< reflect(-L, N); for Blinn this holds H
    float NdotL = 0.0f;
    float RdotV = 0.0f; ///< N.H for Blinn
    float attenuation = 1.0f;
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
};

/// SPEC §2 at point P (SCO) with unit normal N (SCO).
LightTerms lightTerms(const glm::vec3& P, const glm::vec3& N, const Material& m,
                      const EyeLight& light, SpecularModel model);

/// I = Ia ka + sum diffuse_i + sum specular_i, unclamped.
glm::vec3 shade(const glm::vec3& P, const glm::vec3& N, const Material& m, const glm::vec3& Ia,
                std::span<const EyeLight> lights, SpecularModel model);

} // namespace llum
