#include "llum/core/Lighting.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>

namespace llum {

std::vector<EyeLight> eyeLights(const Scene& scene, const glm::mat4& view) {
    std::vector<EyeLight> out;
    out.reserve(scene.lights.size());
    for (const Light& l : scene.lights) {
        EyeLight e;
        e.color = l.color;
        e.attenuation = l.attenuation;
        const bool world = l.space == Space::World;
        if (l.directional) {
            glm::vec3 d = world ? glm::mat3(view) * l.direction : l.direction;
            e.position = glm::vec4(glm::normalize(d), 0.0f);
        } else {
            e.position = world ? view * glm::vec4(l.position, 1.0f) : glm::vec4(l.position, 1.0f);
        }
        out.push_back(e);
    }
    return out;
}

// Computes what shaders/lighting.glsl's color_vertex() computes for one light, term by term
// (the same L, v, R, gates and attenuation; a directional light is never attenuated, as the
// GL renderer uploads (1, 0, 0) for it), and keeps each term for explain. Keep the two in step.
LightTerms lightTerms(const glm::vec3& P, const glm::vec3& N, const Material& m,
                      const EyeLight& light, SpecularModel model) {
    LightTerms t;
    glm::vec3 toLight =
        light.position.w == 0.0f ? glm::vec3(light.position) : glm::vec3(light.position) - P;
    t.L = glm::normalize(toLight);
    if (light.position.w != 0.0f) {
        const float d = glm::length(toLight);
        const glm::vec3& a = light.attenuation;
        t.attenuation = 1.0f / (a.x + a.y * d + a.z * d * d);
    }
    const glm::vec3 v = glm::normalize(-P);
    t.NdotL = glm::dot(N, t.L);
    if (model == SpecularModel::Blinn) {
        t.R = glm::normalize(t.L + v);
        t.RdotV = glm::dot(N, t.R);
    } else {
        t.R = 2.0f * t.NdotL * N - t.L; // reflect(-L, N)
        t.RdotV = glm::dot(t.R, v);
    }
    t.diffuse = t.attenuation * light.color * m.diffuse * std::max(0.0f, t.NdotL);
    if (t.NdotL > 0.0f && m.shininess > 0.0f)
        t.specular = t.attenuation * light.color * m.specular *
                     std::pow(std::max(0.0f, t.RdotV), m.shininess);
    return t;
}

glm::vec3 shade(const glm::vec3& P, const glm::vec3& N, const Material& m, const glm::vec3& Ia,
                std::span<const EyeLight> lights, SpecularModel model) {
    glm::vec3 c = Ia * m.ambient; // once, not once per light
    for (const EyeLight& l : lights) {
        const LightTerms t = lightTerms(P, N, m, l, model);
        c += t.diffuse + t.specular;
    }
    return c;
}

} // namespace llum
