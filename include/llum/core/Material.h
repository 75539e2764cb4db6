#pragma once

#include <glm/vec3.hpp>

namespace llum {

/// The lecture's empirical constants: ka (matamb), kd (matdiff), ks (matspec), n (matshin).
struct Material {
    glm::vec3 ambient{0.2f, 0.2f, 0.2f};
    glm::vec3 diffuse{0.8f, 0.8f, 0.8f};
    glm::vec3 specular{0.5f, 0.5f, 0.5f};
    float shininess = 32.0f;

    /// The documented default (docs/scene-format.md): ka 0.2, kd 0.8, ks 0.5 grey, n 32.
    static Material defaults() { return Material{}; }

    /// ka for a vertex colour `kd` (SPEC §3): kd in the default material's ka : kd ratio.
    static glm::vec3 ambientFor(const glm::vec3& kd) {
        const Material m;
        return kd * (m.ambient / m.diffuse);
    }
};

} // namespace llum
