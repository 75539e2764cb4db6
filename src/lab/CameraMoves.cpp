#include "llum/lab/CameraMoves.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace llum::lab::camera {

namespace {

glm::vec3 rotate(const glm::vec3& v, float degrees, const glm::vec3& axis) {
    return glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(degrees), axis) * glm::vec4(v, 0));
}

// The visible height at the target's depth.
float visibleHeight(const Camera& c) {
    if (c.projection == Projection::Orthographic)
        return c.height;
    return 2.0f * glm::distance(c.eye, c.target) * std::tan(glm::radians(0.5f * c.fovy));
}

} // namespace

void orbit(Camera& c, float yaw, float pitch) {
    const glm::vec3 up = glm::normalize(c.up);
    glm::vec3 offset = c.eye - c.target;
    const float distance = glm::length(offset);
    if (distance == 0.0f)
        return;
    offset = rotate(offset, -yaw, up);
    // Keep the angle between the offset and up within (2, 178) degrees.
    const float angle =
        glm::degrees(std::acos(std::clamp(glm::dot(offset / distance, up), -1.0f, 1.0f)));
    const float next = std::clamp(angle - pitch, 2.0f, 178.0f);
    const glm::vec3 right = glm::normalize(glm::cross(up, offset));
    offset = rotate(offset, angle - next, right);
    c.eye = c.target + offset;
}

void pan(Camera& c, float dx, float dy, int viewHeight) {
    const glm::vec3 forward = glm::normalize(c.target - c.eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float perPixel = visibleHeight(c) / float(std::max(viewHeight, 1));
    const glm::vec3 move = (-dx * right + dy * up) * perPixel;
    c.eye += move;
    c.target += move;
}

void zoom(Camera& c, float factor) {
    if (!(factor > 0.0f))
        return;
    if (c.projection == Projection::Orthographic) {
        c.height /= factor;
        return;
    }
    const glm::vec3 offset = (c.eye - c.target) / factor;
    if (glm::length(offset) > 1e-4f)
        c.eye = c.target + offset;
}

void frame(Camera& c, const Scene& scene) {
    std::vector<PlacedMesh> meshes;
    for (const Object& o : scene.objects)
        meshes.push_back({&o.mesh, o.transform});
    if (const std::optional<BoundingSphere> s = boundingSphere(meshes))
        frameSphere(c, *s);
}

void setProjection(Camera& c, Projection p) {
    if (p == c.projection)
        return;
    if (p == Projection::Orthographic)
        c.height = visibleHeight(c);
    c.projection = p;
}

glm::vec3 project(const Camera& c, const glm::vec3& world, int w, int h) {
    const glm::vec3 win =
        glm::project(world, c.view(), c.proj(float(w) / float(h)), glm::vec4(0, 0, w, h));
    return {win.x, float(h) - win.y, win.z};
}

glm::vec3 unproject(const Camera& c, const glm::vec3& window, int w, int h) {
    return glm::unProject(glm::vec3(window.x, float(h) - window.y, window.z), c.view(),
                          c.proj(float(w) / float(h)), glm::vec4(0, 0, w, h));
}

std::optional<glm::vec3> dragPoint(const Camera& c, const glm::vec3& world, glm::vec2 from,
                                   glm::vec2 to, int w, int h) {
    const glm::vec4 eye = c.view() * glm::vec4(world, 1.0f);
    if (c.projection == Projection::Perspective && eye.z >= 0.0f)
        return std::nullopt; // at or behind the eye
    const float depth = project(c, world, w, h).z;
    return world + unproject(c, glm::vec3(to, depth), w, h) -
           unproject(c, glm::vec3(from, depth), w, h);
}

glm::vec3 lightWorldPosition(const Camera& c, const Light& l) {
    if (l.space == Space::World)
        return l.position;
    return glm::vec3(glm::inverse(c.view()) * glm::vec4(l.position, 1.0f));
}

void placeLight(const Camera& c, Light& l, const glm::vec3& world) {
    l.position = l.space == Space::World ? world : glm::vec3(c.view() * glm::vec4(world, 1.0f));
}

} // namespace llum::lab::camera
