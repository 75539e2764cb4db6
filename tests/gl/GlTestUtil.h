#pragma once

#include "llum/core/Scene.h"
#include "llum/gl/GlRenderer.h"

#include <glm/glm.hpp>

#include <ostream>
#include <vector>

namespace llum::test {

/// One renderer (one EGL context) for the whole test binary.
GlRenderer& renderer();

/// Fails the test for every OpenGL error pending (glGetError), naming `step`.
void expectNoGlError(const char* step);

/// Renders with renderer() (upload, draw, readback: glGetError checked after each step) and
/// keeps the image: when the test fails, every image it
/// rendered is written to $LLUM_TEST_OUT/gl-failures/<suite>.<test>-<n>.png.
Image render(const Scene& scene);

/// A light in SCO, for the test's own evaluation of SPEC §2.
struct TestLight {
    glm::vec4 position; ///< w = 0: directional, xyz towards the light
    glm::vec3 color;
    glm::vec3 attenuation{1, 0, 0};
};

/// SPEC §2 transcribed on its own (not llum::shade), so the shaders are checked against the
/// contract and not against llum's other copy of it.
glm::vec3 specFormula(const glm::vec3& P, const glm::vec3& N, const Material& m,
                      const glm::vec3& Ia, const std::vector<TestLight>& lights,
                      bool blinn = false);

/// The scene's lights in SCO, transformed by hand.
std::vector<TestLight> lightsInEye(const Scene& scene);

/// round(255 * clamp(c, 0, 1)) per channel.
glm::ivec3 to8bit(const glm::vec3& c);

/// The world-space ray through the centre of pixel (x, y), row 0 at the top.
struct Ray {
    glm::vec3 origin, dir;
};
Ray pixelRay(const Scene& scene, int x, int y);

/// Where the pixel's ray meets the plane of the object's quad ([-1,1]^2, z = 0, under TG):
/// the point in object space (z = 0) and in world space; false if it misses the square.
struct QuadHit {
    glm::vec2 local;
    glm::vec3 world;
};
bool hitQuad(const Scene& scene, const Object& quad, int x, int y, QuadHit& hit);

/// A quad seen face on from eye (0,0,2), fovy 60, one light, phong, `size` x `size` image.
Scene quadScene(int size, int subdivisions, const glm::vec3& lightWorld);

/// The quad's true unit normal in world space from its transformed edges (independent of
/// the NormalMatrix).
glm::vec3 quadWorldNormal(const Object& quad);

glm::ivec3 pixel(const Image& img, int x, int y);

} // namespace llum::test
