// What Scene.h declares (core): the shading modes' names, a transform list composed; reading,
// building and framing scenes is llum_scene's
// (src/scene/SceneLoader.cpp).
#include "llum/core/Scene.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace llum {

bool litWithFaceNormals(const Scene& scene) {
    return scene.shading == Shading::Flat && scene.flatNormal == FlatNormal::Face;
}

Mesh facetedMesh(const Mesh& mesh) {
    return expandFlat(mesh);
}

Scene facetedForDrawing(const Scene& scene) {
    Scene s = scene;
    if (litWithFaceNormals(scene))
        for (Object& o : s.objects)
            o.mesh = facetedMesh(o.mesh);
    return s;
}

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

MeshExtent meshExtent(const Mesh& mesh) {
    MeshExtent e;
    if (mesh.positions.empty())
        return e;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double diagonal = glm::length(glm::dvec3(hi) - glm::dvec3(lo));
    e.diagonal = diagonal < double(std::numeric_limits<float>::max()) ? float(diagonal) : 0.0f;
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 a(mesh.positions[mesh.indices[t + std::size_t(k)]]),
                b(mesh.positions[mesh.indices[t + std::size_t((k + 1) % 3)]]);
            sum += glm::length(b - a);
            ++n;
        }
    e.meanEdge = n > 0 ? float(sum / double(n)) : 0.0f;
    return e;
}

float normalOverlayLength(const MeshExtent& extent, const glm::mat4& tg) {
    // Half an edge: neighbouring vertices' lines do not reach each other (no hedgehog).
    const float own = std::min(0.5f * extent.meanEdge, 0.05f * extent.diagonal);
    const float scale = std::cbrt(std::abs(glm::determinant(glm::mat3(tg))));
    const float length = own * scale;
    return length > 0.0f && std::isfinite(length) ? length : 0.05f;
}

} // namespace llum
