#include "llum/Camera.h"

#include <algorithm>
#include <cmath>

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

} // namespace llum
