// What `llum bench --json` counts besides time, on scenes whose counts follow by hand: the
// lighting formula's evaluations (GlRenderer::countLightingEvaluations, an atomic counter in
// the counting variant of the programs) and the pixels covered (GlRenderer::coveredPixels).
// The orthographic camera of height 2 on the axis maps the square [-1,1]^2 onto the whole
// image, pixel edges on the square's edges: at 32x32 it covers 1024 pixels, each once (the
// two triangles share the diagonal, and the fill rule gives its pixels to one of them).
#include "gl/GlTestUtil.h"

#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

using namespace llum;
using namespace llum::test;

namespace {

constexpr int SIDE = 32;

Scene squareScene() {
    Scene s = quadScene(SIDE, 1, {0.2f, 0.1f, 0.8f});
    s.camera.projection = Projection::Orthographic;
    s.camera.height = 2.0f;
    s.camera.eye = {0, 0, 2};
    s.camera.target = {0, 0, 0};
    return s;
}

std::uint64_t lightingOf(Scene s, Shading shading) {
    s.shading = shading;
    GlRenderer& r = renderer();
    r.upload(s);
    const std::optional<std::uint64_t> n = r.countLightingEvaluations(s);
    EXPECT_TRUE(n.has_value());
    return n.value_or(0);
}

} // namespace

TEST(WorkCounters, PhongLightsEachCoveredPixelOnce) {
    if (!renderer().hasLightingCounter())
        GTEST_SKIP() << "no GL_ARB_shader_atomic_counters";
    const Scene s = squareScene();
    EXPECT_EQ(lightingOf(s, Shading::Phong), 1024u);
    EXPECT_EQ(renderer().coveredPixels(s), 1024u);
    // Half the square's side: [-0.5, 0.5]^2 is pixels 8..23 in each direction, 16 x 16.
    Scene half = s;
    half.objects[0].transform = glm::scale(glm::mat4(1.0f), glm::vec3(0.5f, 0.5f, 1.0f));
    EXPECT_EQ(lightingOf(half, Shading::Phong), 256u);
    EXPECT_EQ(renderer().coveredPixels(half), 256u);
}

TEST(WorkCounters, PerVertexModesLightEachShadedVertexOncePerSide) {
    if (!renderer().hasLightingCounter())
        GTEST_SKIP() << "no GL_ARB_shader_atomic_counters";
    GlRenderer& r = renderer();
    Scene s = squareScene();
    for (Shading shading : {Shading::Gouraud, Shading::Flat})
        for (bool twoSided : {false, true}) {
            s.twoSided = twoSided;
            s.shading = shading;
            r.upload(s);
            r.beginInvocationCount();
            r.draw(s);
            const ShaderInvocations inv = r.endInvocationCount();
            const std::uint64_t n = lightingOf(s, shading);
            // 4 vertices, each shaded at least once; once per side when two-sided.
            EXPECT_GE(n, twoSided ? 8u : 4u) << toString(shading);
            if (inv.available)
                EXPECT_EQ(n, (twoSided ? 2 : 1) * inv.vertex) << toString(shading);
        }
    EXPECT_EQ(lightingOf(s, Shading::None), 0u);
}

TEST(WorkCounters, AFragmentHiddenWhenDrawnIsNotLit) {
    if (!renderer().hasLightingCounter())
        GTEST_SKIP() << "no GL_ARB_shader_atomic_counters";
    // Two squares filling the image, one 0.5 nearer. Drawn forward (the lecture's pipeline):
    // near one first, the far one's fragments fail the depth test before the shader, 1024
    // evaluations; far one first, both lit, 2048. Lit deferred: once per covered pixel, 1024
    // either way.
    Scene s = squareScene();
    s.objects.push_back(s.objects[0]);
    const glm::mat4 nearer = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0.5f));
    s.objects[0].transform = nearer;
    renderer().setDeferredLighting(false);
    EXPECT_EQ(lightingOf(s, Shading::Phong), 1024u);
    std::swap(s.objects[0].transform, s.objects[1].transform);
    EXPECT_EQ(lightingOf(s, Shading::Phong), 2048u);
    renderer().setDeferredLighting(true);
    EXPECT_EQ(renderer().coveredPixels(s), 1024u);
    if (renderer().hasDeferredLighting()) {
        renderer().setDeferredLighting(true, true);
        EXPECT_EQ(lightingOf(s, Shading::Phong), 1024u);
        std::swap(s.objects[0].transform, s.objects[1].transform);
        EXPECT_EQ(lightingOf(s, Shading::Phong), 1024u);
        renderer().setDeferredLighting(true);
    }
}
