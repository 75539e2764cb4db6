// The probe scenes: each one chosen so that one common mistake shows (docs/check.md).
#include "CheckInternal.h"

#include "llum/scene/SceneLoader.h"

#include <glm/gtc/matrix_transform.hpp>

namespace llum::check {

namespace {

Material material(glm::vec3 kd, glm::vec3 ks, float n, glm::vec3 ka = glm::vec3(0.2f)) {
    Material m;
    m.ambient = ka;
    m.diffuse = kd;
    m.specular = ks;
    m.shininess = n;
    return m;
}

Object object(Primitive primitive, int subdivisions, const Material& m,
              const glm::mat4& tg = glm::mat4(1.0f)) {
    Object o;
    o.spec.primitive = primitive;
    o.spec.subdivisions = subdivisions;
    o.spec.material = m;
    o.transform = tg;
    buildObject(o);
    return o;
}

Light light(glm::vec3 position, glm::vec3 color = glm::vec3(1.0f)) {
    Light l;
    l.position = position;
    l.color = color;
    l.space = Space::World;
    return l;
}

Probe probe(std::string id, std::string purpose, int size, std::vector<Light> lights,
            std::vector<Object> objects) {
    Probe p{std::move(id), std::move(purpose), Scene{}, false, {}};
    p.scene.image.width = p.scene.image.height = size;
    p.scene.ambient = glm::vec3(0.2f);
    p.scene.lights = std::move(lights);
    p.scene.objects = std::move(objects);
    return p;
}

} // namespace

std::vector<Probe> makeProbes(int size) {
    const Material shiny = material({0.8f, 0.35f, 0.2f}, glm::vec3(0.7f), 20.0f);
    std::vector<Probe> probes;
    // A tinted light: a term lit by white instead of If shows.
    probes.push_back(probe("plain", "a wrong formula (the plain case)", size,
                           {light({2.0f, 2.0f, 3.0f}, {1.0f, 0.85f, 0.6f})},
                           {object(Primitive::Icosphere, 3, shiny)}));
    probes.back().feature = Probe::Feature::Specular; // and on its highlight

    probes.push_back(
        probe("close-light", "per vertex or per fragment (a big quad, a close light)", size,
              {light({0.25f, 0.15f, 0.6f})},
              {object(Primitive::Quad, 1, material({0.3f, 0.6f, 0.8f}, glm::vec3(0.8f), 30.0f),
                      glm::scale(glm::mat4(1.0f), glm::vec3(1.6f)))}));
    probes.back().ownLight = true;

    Probe moving = probe(
        "moving-camera", "the light not multiplied by view (the camera moves, the light stays)",
        size, {light({-1.0f, 2.0f, 2.0f})}, {object(Primitive::Icosphere, 3, shiny)});
    moving.scene.camera.eye = {2.4f, 1.0f, 1.3f};
    probes.push_back(std::move(moving));

    const glm::mat4 squash =
        glm::scale(glm::rotate(glm::mat4(1.0f), glm::radians(35.0f), glm::vec3(0, 0, 1)),
                   glm::vec3(1.7f, 0.55f, 1.0f));
    probes.push_back(
        probe("non-uniform-scale", "normals by mat3(view * TG) instead of the NormalMatrix", size,
              {light({1.5f, 1.0f, 3.0f})}, {object(Primitive::Icosphere, 3, shiny, squash)}));

    probes.push_back(probe(
        "light-behind", "specular without the N.L > 0 gate (a backlit sphere)", size,
        {light({0.3f, 0.6f, -3.0f})},
        {object(Primitive::Icosphere, 3, material({0.6f, 0.6f, 0.3f}, glm::vec3(1.0f), 4.0f))}));
    probes.back().ownLight = true;
    probes.back().feature = Probe::Feature::Ambient; // its unlit side

    Probe two =
        probe("two-lights", "the ambient term added once per light", size,
              {light({2.0f, 1.0f, 3.0f}, {0.8f, 0.5f, 0.4f}),
               light({-2.0f, -1.0f, 3.0f}, {0.3f, 0.4f, 0.8f})},
              {object(Primitive::Icosphere, 3,
                      material({0.5f, 0.5f, 0.5f}, glm::vec3(0.4f), 16.0f, glm::vec3(0.8f)))});
    two.scene.ambient = glm::vec3(0.35f);
    two.ownLight = true;
    probes.push_back(std::move(two));

    Probe grazing = probe(
        "grazing", "the normal not normalised again in the FS (a coarse, oblique sphere)", size,
        {light({1.0f, 1.5f, 2.0f})},
        {object(Primitive::Icosphere, 0, material({0.7f, 0.7f, 0.7f}, glm::vec3(0.9f), 40.0f))});
    grazing.scene.camera.eye = {0.0f, 2.6f, 1.5f};
    probes.push_back(std::move(grazing));

    probes.push_back(probe(
        "shininess-0", "pow misuse: shininess 0 means no highlight", size,
        {light({1.5f, 1.5f, 3.0f})},
        {object(Primitive::Icosphere, 3, material({0.3f, 0.5f, 0.3f}, glm::vec3(0.6f), 0.0f))}));

    probes.push_back(probe(
        "shininess-high", "pow misuse: a large shininess, a tight highlight", size,
        {light({1.0f, 1.0f, 3.0f})},
        {object(Primitive::Icosphere, 3, material({0.2f, 0.3f, 0.7f}, glm::vec3(1.0f), 300.0f))}));
    probes.back().feature = Probe::Feature::Specular; // its highlight's pixels
    return probes;
}

} // namespace llum::check
