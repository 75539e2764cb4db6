#include "llum/lecture/LectureScenes.h"

#include "llum/scene/SceneLoader.h"

#include <cstdlib>

namespace llum::lecture {

std::filesystem::path realModel() {
    const char* env = std::getenv("LLUM_REAL_MODEL");
    return env != nullptr && *env != '\0' ? std::filesystem::path(env) : BUNNY;
}

Object lectureSquare(int subdivisions) {
    Object quad;
    quad.spec.primitive = Primitive::Quad;
    quad.spec.subdivisions = subdivisions;
    quad.spec.material =
        Material{{0.3f, 0.2f, 0.1f}, {0.7f, 0.45f, 0.2f}, {0.8f, 0.8f, 0.8f}, 30.0f};
    buildObject(quad);
    return quad;
}

Scene squareUnderLight(float lightHeight, Shading shading, int subdivisions, int size,
                       glm::vec2 lightOffset) {
    Scene s;
    s.camera.eye = {0.0f, 0.0f, 2.4f};
    s.camera.fovy = 50.0f;
    s.ambient = glm::vec3(0.15f);
    Light light;
    light.position = {lightOffset.x, lightOffset.y, lightHeight};
    s.lights.push_back(light);
    s.shading = shading;
    s.image.width = s.image.height = size;
    s.image.background = {0.05f, 0.05f, 0.07f};
    s.objects.push_back(lectureSquare(subdivisions));
    return s;
}

Scene objectScene(const std::string& what, Shading shading, NormalsMode normals, int size) {
    Object o;
    if (const std::optional<Primitive> p = findPrimitive(what); p && what != "quad") {
        o.spec.primitive = p;
        o.spec.slices = 16;
        o.spec.stacks = 8;
        o.spec.tessellation = 6;
    } else {
        o.spec.mesh = what;
    }
    o.spec.normals = normals;
    o.spec.material = Material{{0.35f, 0.18f, 0.1f}, {0.8f, 0.4f, 0.2f}, {0.9f, 0.9f, 0.9f}, 40.0f};
    if (what == "cube") {
        o.spec.steps = {TransformStep::rotate(30.0f, {1, 0, 0}),
                        TransformStep::rotate(35.0f, {0, 1, 0}),
                        TransformStep::scale(glm::vec3(0.6f))};
        o.transform = composeTransform(o.spec.steps);
    }
    buildObject(o);
    Scene s = sceneForObject(std::move(o));
    s.ambient = glm::vec3(0.25f);
    s.lights.clear();
    Light light;
    light.position = {2.0f, 2.5f, 3.0f}; // eye space: above, right, in front
    light.space = Space::Eye;
    s.lights.push_back(light);
    s.shading = shading;
    s.image.width = s.image.height = size;
    s.image.background = {0.0f, 0.0f, 0.0f};
    return s;
}

Scene finalScene(Shading shading, int size) {
    Scene s = defaultScene();
    s.shading = shading;
    s.image.width = s.image.height = size;
    return s;
}

} // namespace llum::lecture
