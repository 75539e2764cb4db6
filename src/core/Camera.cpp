#include "llum/core/Camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace llum {

glm::mat4 Camera::view() const {
    return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::proj(float aspect) const {
    if (projection == Projection::Orthographic) {
        const float halfHeight = 0.5f * height;
        const float halfWidth = halfHeight * aspect;
        return glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, near, far);
    }
    return glm::perspective(glm::radians(fovy), aspect, near, far);
}

glm::mat3 normalMatrix(const glm::mat4& view, const glm::mat4& tg) {
    // In double: the determinant of a TG that scales by 1e-30 (1e-90) is 0 in float, and the
    // inverse would be infinite; its entries (1e30) fit a float again.
    const glm::dmat3 m = glm::dmat3(glm::dmat4(view) * glm::dmat4(tg));
    return glm::mat3(glm::inverse(glm::transpose(m)));
}

glm::mat3 shaderNormalMatrix(const glm::mat4& view, const glm::mat4& tg) {
    glm::mat3 nm = normalMatrix(view, tg);
    float largest = 0.0f;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            largest = std::max(largest, std::abs(nm[c][r]));
    if (largest > 0.0f && std::isfinite(largest)) {
        int exponent = 0;
        std::frexp(largest, &exponent);
        nm *= std::ldexp(1.0f, -exponent);
    }
    return nm;
}

std::optional<BoundingSphere> boundingSphere(std::span<const PlacedMesh> meshes) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    bool any = false;
    for (const PlacedMesh& m : meshes)
        for (const glm::vec3& p : m.mesh->positions) {
            const glm::vec3 q = glm::vec3(m.transform * glm::vec4(p, 1.0f));
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
            any = true;
        }
    if (!any)
        return std::nullopt;
    BoundingSphere s;
    s.centre = 0.5f * lo + 0.5f * hi; // (lo + hi) / 2 would overflow near FLT_MAX
    // In double: the squared distances of a 1e30-sized model overflow a float.
    double r2 = 0.0;
    const glm::dvec3 c(s.centre);
    for (const PlacedMesh& m : meshes)
        for (const glm::vec3& p : m.mesh->positions) {
            const glm::dvec3 d = glm::dvec3(glm::vec3(m.transform * glm::vec4(p, 1.0f))) - c;
            r2 = std::max(r2, glm::dot(d, d));
        }
    s.radius = float(std::sqrt(r2));
    return s;
}

void frameSphere(Camera& c, const BoundingSphere& sphere) {
    const float radius =
        sphere.radius > 0.0f && std::isfinite(sphere.radius) ? sphere.radius : 1.0f;
    glm::vec3 dir = c.eye - c.target;
    dir = glm::length(dir) > 0.0f ? glm::normalize(dir) : glm::vec3(0.0f, 0.0f, 1.0f);
    // The sphere fits a cone of half-angle fovy/2 at distance r / sin(fovy/2); 10% margin.
    const float distance = 1.1f * radius / std::sin(glm::radians(0.5f * c.fovy));
    c.target = sphere.centre;
    c.eye = sphere.centre + distance * dir;
    if (c.projection == Projection::Orthographic)
        c.height = 2.2f * radius;
    c.near = std::max(0.5f * (distance - radius), 1e-3f * radius);
    c.far = 2.0f * (distance + radius);
}

} // namespace llum
