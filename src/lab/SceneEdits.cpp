#include "llum/lab/SceneEdits.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"
#include "llum/core/Primitives.h"
#include "llum/scene/SceneLoader.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <optional>
#include <string>

namespace llum::lab::edit {

namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

const PrimitiveParameter* subdivisionsOf(const ObjectSpec& spec) {
    return spec.primitive ? findParameter(*spec.primitive, "subdivisions") : nullptr;
}

} // namespace

Light& light(Scene& scene, int i) {
    if (i < 0 || std::size_t(i) >= scene.lights.size())
        throw UsageError("light " + std::to_string(i) + ": the scene has " +
                         std::to_string(scene.lights.size()) + " light(s), numbered from 0");
    return scene.lights[std::size_t(i)];
}

Object& object(Scene& scene, int i) {
    if (i < 0 || std::size_t(i) >= scene.objects.size())
        throw UsageError("object " + std::to_string(i) + ": the scene has " +
                         std::to_string(scene.objects.size()) + " object(s), numbered from 0");
    return scene.objects[std::size_t(i)];
}

glm::vec3 colour(const glm::vec3& c) {
    if (!finite(c) || c.r < 0.0f || c.g < 0.0f || c.b < 0.0f)
        throw UsageError("a colour is three finite numbers, none negative");
    return c;
}

void setPosition(Light& l, const glm::vec3& p) {
    if (!finite(p))
        throw UsageError("a light's position is three finite numbers");
    l.position = p;
    l.directional = false;
}

void setDirection(Light& l, const glm::vec3& d) {
    if (!finite(d) || glm::length(d) == 0.0f)
        throw UsageError("a light's direction is three finite numbers, not the zero vector");
    l.direction = glm::normalize(d);
    l.directional = true;
}

void movePosition(Light& l, const glm::vec3& p) {
    if (!finite(p))
        throw UsageError("a light's position is three finite numbers");
    l.position = p;
}

void setColour(Light& l, const glm::vec3& c) {
    l.color = colour(c);
}

void attach(Light& l, const Camera& camera, bool attached) {
    const Space want = attached ? Space::Eye : Space::World;
    if (l.space == want)
        return;
    const glm::mat4 view = camera.view();
    const glm::mat4 m = attached ? view : glm::inverse(view);
    l.position = glm::vec3(m * glm::vec4(l.position, 1.0f));
    l.direction = glm::normalize(glm::vec3(m * glm::vec4(l.direction, 0.0f)));
    l.space = want;
}

std::size_t addLight(Scene& scene) {
    if (scene.lights.size() >= std::size_t(MAX_LIGHTS))
        throw UsageError("the scene has " + std::to_string(MAX_LIGHTS) +
                         " lights already, the most there can be");
    Light l;
    l.position = scene.camera.eye;
    l.space = Space::World;
    scene.lights.push_back(l);
    return scene.lights.size() - 1;
}

void removeLight(Scene& scene, int i) {
    light(scene, i);
    scene.lights.erase(scene.lights.begin() + i);
}

Material material(const Material& m) {
    colour(m.ambient);
    colour(m.diffuse);
    colour(m.specular);
    if (!std::isfinite(m.shininess) || m.shininess < 0.0f)
        throw UsageError("the shininess n is a finite number, not negative");
    return m;
}

Material material(const std::vector<float>& v) {
    if (v.size() != 10)
        throw UsageError("a material is ten numbers (ka rgb, kd rgb, ks rgb, n), not " +
                         std::to_string(v.size()));
    return material(Material{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}, v[9]});
}

void setMaterial(Object& o, const Material& m) {
    o.spec.material = material(m);
    o.mesh.setMaterial(m);
}

void setNormals(ObjectSpec& spec, NormalsMode mode) {
    if (mode == NormalsMode::File && spec.primitive)
        throw UsageError("a primitive has no file normals (use vertex or face)");
    spec.normals = mode;
}

bool takesSubdivisions(const ObjectSpec& spec) {
    return subdivisionsOf(spec) != nullptr;
}

void setSubdivisions(ObjectSpec& spec, int n) {
    const PrimitiveParameter* p = subdivisionsOf(spec);
    if (p == nullptr || n < p->min || n > p->max)
        throw UsageError("subdivisions apply to " + parameterRanges("subdivisions") +
                         (p == nullptr ? "" : ", not " + std::to_string(n)));
    spec.*p->field = n;
}

void setNormals(Scene& scene, const std::string& mode) {
    const std::optional<NormalsMode> m = parse<NormalsMode>(mode);
    if (!m || *m == NormalsMode::File)
        throw UsageError("normals are face or vertex, not \"" + mode + "\"");
    for (Object& o : scene.objects) {
        o.spec.normals = *m;
        o.spec.preferFileNormals = false;
        buildObject(o);
    }
}

void setWeighting(Scene& scene, const std::string& mode) {
    const std::optional<Weighting> w = parse<Weighting>(mode);
    if (!w)
        throw UsageError("the weighting is uniform, area or angle, not \"" + mode + "\"");
    for (Object& o : scene.objects) {
        o.spec.weighting = *w;
        buildObject(o);
    }
}

void setSubdivisions(Scene& scene, int n) {
    bool any = false;
    for (Object& o : scene.objects)
        if (takesSubdivisions(o.spec)) {
            setSubdivisions(o.spec, n);
            buildObject(o);
            any = true;
        }
    if (!any)
        throw UsageError("no object of this scene takes subdivisions (" +
                         parameterRanges("subdivisions") + ")");
}

} // namespace llum::lab::edit
