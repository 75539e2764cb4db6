#pragma once

#include "llum/core/Mesh.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <span>

namespace llum {

enum class Projection { Perspective, Orthographic };

/// The observer: view (SCA -> SCO) and projection matrices as glm::lookAt / glm::perspective /
/// glm::ortho build them in the lecture's code.
struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 3.0f};
    glm::vec3 target{0.0f, 0.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    Projection projection = Projection::Perspective;
    float fovy = 60.0f;  ///< degrees, vertical (perspective)
    float height = 2.0f; ///< view volume height (orthographic)
    float near = 0.1f;
    float far = 100.0f;

    glm::mat4 view() const;
    /// `aspect` is width / height of the image.
    glm::mat4 proj(float aspect) const;
};

/// inverse(transpose(mat3(view * TG))): takes object-space normals to SCO.
glm::mat3 normalMatrix(const glm::mat4& view, const glm::mat4& tg);

/// normalMatrix scaled by a power of two so that its largest entry is in [0.5, 1): what the
/// renderers use. They normalise the normal after it, so any positive multiple lights the
/// same; this one cannot overflow the normal's length (a TG that scales by 1e-30 has a
/// NormalMatrix of 1e30), and a power of two changes no bit of the result's direction.
glm::mat3 shaderNormalMatrix(const glm::mat4& view, const glm::mat4& tg);

/// A sphere around a set of points: the centre of their bounding box and the farthest point
/// from it. Not the smallest sphere, but tight enough for framing, and stable.
struct BoundingSphere {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
};

/// A mesh where its TG puts it.
struct PlacedMesh {
    const Mesh* mesh = nullptr;
    glm::mat4 transform{1.0f};
};

/// The bounding sphere of the meshes' positions, each taken by its transform; none when they
/// have no vertex. It does not overflow for coordinates up to FLT_MAX.
std::optional<BoundingSphere> boundingSphere(std::span<const PlacedMesh> meshes);

/// Points `c` at the sphere from the camera's current direction (+Z where eye = target), at
/// the distance where the sphere fits the vertical field of view with a 10% margin, and sets
/// near and far around it; an orthographic camera's height gets the same margin. A radius
/// that is not positive and finite counts as 1.
void frameSphere(Camera& c, const BoundingSphere& sphere);

} // namespace llum
