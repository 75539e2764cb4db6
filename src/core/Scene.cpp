// What Scene.h declares (core): the shading modes' names, a transform list composed; reading,
// building and framing scenes is llum_scene's
// (src/scene/SceneLoader.cpp).
#include "llum/Scene.h"

#include "llum/Error.h"
#include "llum/Names.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <limits>

namespace llum {

const char* toString(Shading s) {
    return format(s).data(); // the table's names are literals
}

Shading parseShading(const std::string& s) {
    if (const std::optional<Shading> m = parse<Shading>(s))
        return *m;
    throw UsageError("unknown shading mode \"" + s + "\" (valid: " + joinedNames<Shading>() + ")");
}

glm::mat4 composeTransform(const std::vector<TransformStep>& steps) {
    glm::mat4 tg(1.0f);
    for (const TransformStep& s : steps) {
        const glm::vec3 v(s.value);
        switch (s.kind) {
        case TransformStep::Kind::Translate:
            tg = glm::translate(tg, v);
            break;
        case TransformStep::Kind::Rotate:
            tg = glm::rotate(tg, glm::radians(s.value.x),
                             glm::normalize(glm::vec3(s.value.y, s.value.z, s.value.w)));
            break;
        case TransformStep::Kind::Scale:
            tg = glm::scale(tg, v);
            break;
        case TransformStep::Kind::Matrix:
            tg = tg * s.matrix;
            break;
        }
    }
    return tg;
}

float sceneScale(const Scene& scene) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const Object& o : scene.objects)
        for (const glm::vec3& p : o.mesh.positions) {
            const glm::vec3 q(o.transform * glm::vec4(p, 1.0f));
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
    const float size = glm::length(hi - lo);
    return size > 0.0f && size < std::numeric_limits<float>::max() ? 0.015f * size : 0.05f;
}

} // namespace llum
