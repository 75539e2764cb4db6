#include "StudentTools.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace llum::viewer {

std::vector<Light> studentLights(const Scene& scene) {
    std::vector<Light> lights = scene.lights;
    const glm::mat4 toWorld = glm::inverse(scene.camera.view());
    for (Light& l : lights) {
        if (l.space != Space::Eye)
            continue;
        l.position = glm::vec3(toWorld * glm::vec4(l.position, 1.0f));
        const glm::vec3 d = glm::vec3(toWorld * glm::vec4(l.direction, 0.0f));
        if (glm::length(d) > 0.0f)
            l.direction = glm::normalize(d);
        l.space = Space::World;
    }
    return lights;
}

} // namespace llum::viewer
