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
};

} // namespace llum
