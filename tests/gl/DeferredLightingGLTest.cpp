// Deferred per-fragment lighting (GlRenderer::setDeferredLighting): phong lit once per covered
// pixel in a second pass, from the unit normal, point and material the first pass kept of the
// nearest fragment. It is the forward phong shader's computation moved, not approximated: the
// same N (interpolated, renormalised, turned for a back face when two-sided), the same P and
// material reach the same color_vertex, so every picture here must be the forward draw's, byte
// for byte; and the formula must run exactly once per covered pixel.
#include "TestData.h"
#include "gl/GlTestUtil.h"

#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"
#include "llum/scene/SceneLoader.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

using namespace llum;
using namespace llum::test;

namespace {

const char* const BUNNY = "/usr/share/glmark2/models/bunny.obj";

struct BothWays {
    Image deferred, forward;
    bool usedDeferred = false;
};

// Renders deferred (wherever it can, not only where the default would) and forward, on the
// shared renderer, and leaves the default.
BothWays renderBoth(const Scene& s) {
    GlRenderer& r = renderer();
    BothWays out;
    r.setDeferredLighting(true, true);
    out.deferred = render(s);
    out.usedDeferred = r.drewDeferred();
    r.setDeferredLighting(false);
    out.forward = render(s);
    EXPECT_FALSE(r.drewDeferred());
    r.setDeferredLighting(true);
    return out;
}

std::size_t differingPixels(const Image& a, const Image& b) {
    std::size_t n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            if (pixel(a, x, y) != pixel(b, x, y)) {
                if (++n <= 3)
                    std::printf("pixel (%d, %d): deferred %d %d %d, forward %d %d %d\n", x, y,
                                pixel(a, x, y).r, pixel(a, x, y).g, pixel(a, x, y).b,
                                pixel(b, x, y).r, pixel(b, x, y).g, pixel(b, x, y).b);
            }
    return n;
}

void expectSameBytes(const Scene& s) {
    if (!renderer().hasDeferredLighting())
        GTEST_SKIP() << "the driver has no GL_EXT_shader_framebuffer_fetch";
    const BothWays b = renderBoth(s);
    EXPECT_TRUE(b.usedDeferred);
    EXPECT_EQ(differingPixels(b.deferred, b.forward), 0u);
}

Object primitive(const std::string& name, const glm::mat4& tg = glm::mat4(1.0f)) {
    Object o;
    o.spec.primitive = findPrimitive(name);
    Material m;
    m.ambient = {0.2f, 0.1f, 0.1f};
    m.diffuse = {0.7f, 0.5f, 0.3f};
    m.specular = glm::vec3(0.9f);
    m.shininess = 40.0f;
    o.spec.material = m;
    buildObject(o);
    o.transform = tg;
    return o;
}

Light pointLight(glm::vec3 position, glm::vec3 color) {
    Light l;
    l.position = position;
    l.color = color;
    return l;
}

Scene phong(Scene s) {
    s.shading = Shading::Phong;
    return s;
}

TEST(DeferredLighting, TheDefaultSceneIsTheForwardDrawByteForByte) {
    for (int size : {64, 255, 512}) {
        Scene s = phong(defaultScene());
        s.image.width = size;
        s.image.height = size * 3 / 4;
        SCOPED_TRACE(size);
        expectSameBytes(s);
    }
}

TEST(DeferredLighting, TheBunnyFromSeveralViews) {
    LLUM_REQUIRE_TEST_DATA(BUNNY, "glmark2-data");
    Object o;
    o.spec.mesh = BUNNY;
    buildObject(o);
    const Scene framed = phong(sceneForObject(std::move(o)));
    for (const glm::vec3 dir : {glm::vec3(0, 0, 1), glm::vec3(1, 0.3f, 0), glm::vec3(-1, -1, -1)}) {
        Scene s = framed;
        s.image.width = 320;
        s.image.height = 240;
        s.camera.eye = s.camera.target +
                       glm::normalize(dir) * glm::length(framed.camera.eye - framed.camera.target);
        SCOPED_TRACE(testing::Message() << dir.x << " " << dir.y << " " << dir.z);
        expectSameBytes(s);
    }
}

// Several objects, each its own material slot; every lighting option of SPEC §2 and its
// extensions: 8 lights (points, attenuated, a directional one, one in eye space), Blinn,
// two-sided, culling, an orthographic camera, a mirroring TG.
TEST(DeferredLighting, EveryLightingOptionAndSeveralObjects) {
    Scene base;
    base.camera.eye = {0.5f, 1.0f, 4.0f};
    base.image.width = 200;
    base.image.height = 150;
    base.shading = Shading::Phong;
    base.objects.push_back(primitive("sphere", glm::translate(glm::mat4(1), {-1.1f, 0, 0})));
    base.objects.push_back(primitive("cube", glm::translate(glm::mat4(1), {1.1f, 0, 0})));
    base.objects.push_back(
        primitive("quad", glm::scale(glm::translate(glm::mat4(1), {0, -1, 0}), {3, 1, 3}) *
                              glm::rotate(glm::mat4(1), -1.5707964f, {1, 0, 0})));
    base.objects.push_back(primitive("torus", glm::scale(glm::mat4(1), {-0.6f, 0.6f, 0.6f})));
    base.objects[1].mesh.setMaterial(
        Material{{0.1f, 0.2f, 0.1f}, {0.2f, 0.8f, 0.3f}, {0.5f, 0.5f, 0.2f}, 8.0f});
    base.objects[2].mesh.setMaterial(Material{
        {0.05f, 0.05f, 0.2f}, {0.3f, 0.3f, 0.9f}, glm::vec3(1.0f), 0.0f}); // n = 0: no highlight
    base.lights.push_back(pointLight({2, 2, 2}, {1, 1, 1}));
    for (const char* variant :
         {"one light", "eight lights", "blinn", "two-sided", "culled", "ortho", "eye space"}) {
        Scene s = base;
        const std::string v = variant;
        if (v == "eight lights") {
            for (int i = 1; i < 8; ++i) {
                Light l = pointLight({-2.0f + 0.6f * float(i), 1.5f, 1.0f - 0.4f * float(i)},
                                     {0.15f * float(i), 0.3f, 1.0f - 0.1f * float(i)});
                l.attenuation = {1.0f, 0.1f * float(i), 0.02f * float(i)};
                if (i == 3) {
                    l.directional = true;
                    l.direction = {0.3f, 1.0f, 0.2f};
                }
                s.lights.push_back(l);
            }
        }
        if (v == "blinn")
            s.specular = SpecularModel::Blinn;
        if (v == "two-sided") {
            s.twoSided = true;
            s.camera.eye = {0.3f, -2.5f, 2.0f}; // under the floor: its back shows
        }
        if (v == "culled")
            s.cullBackFaces = true;
        if (v == "ortho") {
            s.camera.projection = Projection::Orthographic;
            s.camera.height = 4.0f;
        }
        if (v == "eye space")
            s.lights[0].space = Space::Eye;
        SCOPED_TRACE(variant);
        expectSameBytes(s);
    }
}

// The lighting pass is kept to the box the objects' bounding spheres project to; objects at
// the image's edge, half outside it, and one the near plane cuts (the whole image then) lose
// no pixel.
TEST(DeferredLighting, ObjectsAtTheEdgesAndAcrossTheNearPlaneLoseNoPixel) {
    Scene s;
    s.image.width = 160;
    s.image.height = 120;
    s.shading = Shading::Phong;
    s.lights.push_back(pointLight({0, 2, 3}, {1, 1, 1}));
    // Alone, off centre: the box is the sphere's outline and a pixel, in both projections.
    s.objects.push_back(primitive("sphere", glm::translate(glm::mat4(1), {0.7f, 0.4f, 0})));
    expectSameBytes(s);
    Scene ortho = s;
    ortho.camera.projection = Projection::Orthographic;
    ortho.camera.height = 3.0f;
    expectSameBytes(ortho);
    s.objects.clear();
    s.objects.push_back(primitive("sphere", glm::translate(glm::mat4(1), {-2.2f, 1.5f, 0})));
    s.objects.push_back(primitive("sphere", glm::translate(glm::mat4(1), {2.3f, -1.2f, 0})));
    expectSameBytes(s);
    Scene cut = s;
    cut.objects.push_back(
        primitive("cube", glm::scale(glm::translate(glm::mat4(1), {0, 0, 2.5f}), glm::vec3(1.5f))));
    expectSameBytes(cut);
}

// Where it cannot (several samples a pixel, a material that varies over the mesh, more objects
// than slots, another mode, the switch off) the frame is drawn forward.
TEST(DeferredLighting, WhereItCannotTheFrameIsDrawnForward) {
    GlRenderer& r = renderer();
    if (!r.hasDeferredLighting())
        GTEST_SKIP() << "the driver has no GL_EXT_shader_framebuffer_fetch";
    Scene s = phong(defaultScene());
    s.image.width = 64;
    s.image.height = 48;
    r.setDeferredLighting(true, true);
    render(s);
    EXPECT_TRUE(r.drewDeferred());

    Scene msaa = s;
    msaa.image.samples = 4;
    render(msaa);
    EXPECT_FALSE(r.drewDeferred());

    Scene gouraud = s;
    gouraud.shading = Shading::Gouraud;
    render(gouraud);
    EXPECT_FALSE(r.drewDeferred());

    Scene varying = s;
    Mesh& m = varying.objects[0].mesh;
    m.diffuse[0] = {0.0f, 1.0f, 0.0f};
    ASSERT_FALSE(m.uniformMaterial().has_value());
    const BothWays b = renderBoth(varying);
    EXPECT_FALSE(b.usedDeferred);

    Scene many = s;
    while (many.objects.size() <= 16)
        many.objects.push_back(many.objects[0]);
    render(many);
    EXPECT_FALSE(r.drewDeferred());

    r.setDeferredLighting(false);
    render(s);
    EXPECT_FALSE(r.drewDeferred());
    r.setDeferredLighting(true);
}

// By default it is chosen where it wins on llvmpipe (docs/benchmarks.md): 4 lights or more
// and a triangle drawn for every 10 pixels or more.
TEST(DeferredLighting, TheDefaultChoosesItForManyLightsAndSmallTriangles) {
    GlRenderer& r = renderer();
    if (!r.hasDeferredLighting())
        GTEST_SKIP() << "the driver has no GL_EXT_shader_framebuffer_fetch";
    LLUM_REQUIRE_TEST_DATA(BUNNY, "glmark2-data");
    Object o;
    o.spec.mesh = BUNNY;
    buildObject(o);
    Scene s = phong(sceneForObject(std::move(o))); // 69,666 triangles
    s.image.width = 400;
    s.image.height = 300;
    for (int i = 0; i < 7; ++i)
        s.lights.push_back(pointLight({float(i) - 3.0f, 2.0f, 2.0f}, glm::vec3(0.1f)));
    r.setExactCulling(false); // both sides: 69,666 triangles for 120,000 pixels
    render(s);
    EXPECT_TRUE(r.drewDeferred());
    Scene large = s;
    large.image.width = 1200;
    large.image.height = 900; // a triangle for every 15.5 pixels
    render(large);
    EXPECT_FALSE(r.drewDeferred());
    Scene three = s;
    three.lights.resize(3);
    render(three);
    EXPECT_FALSE(r.drewDeferred());
    r.setExactCulling(true); // the back faces out: about half the triangles
    render(large);
    EXPECT_FALSE(r.drewDeferred());
}

// The point of it: the formula runs once per covered pixel (the counting variant counts the
// second pass), where the forward draw runs it for every fragment that passes the depth test
// when drawn, hidden later or not.
TEST(DeferredLighting, TheFormulaRunsOncePerCoveredPixel) {
    GlRenderer& r = renderer();
    if (!r.hasDeferredLighting() || !r.hasLightingCounter())
        GTEST_SKIP() << "the driver has no framebuffer fetch or no atomic counters";
    LLUM_REQUIRE_TEST_DATA(BUNNY, "glmark2-data");
    Object o;
    o.spec.mesh = BUNNY;
    buildObject(o);
    Scene s = phong(sceneForObject(std::move(o)));
    s.image.width = 400;
    s.image.height = 300;
    r.upload(s);
    r.setDeferredLighting(true, true);
    const std::uint64_t covered = r.coveredPixels(s);
    const std::optional<std::uint64_t> deferred = r.countLightingEvaluations(s);
    ASSERT_TRUE(deferred.has_value());
    EXPECT_TRUE(r.drewDeferred());
    r.setDeferredLighting(false);
    const std::optional<std::uint64_t> forward = r.countLightingEvaluations(s);
    r.setDeferredLighting(true);
    std::printf("covered %llu, lit deferred %llu, forward %llu\n", (unsigned long long)covered,
                (unsigned long long)*deferred, (unsigned long long)*forward);
    EXPECT_GT(covered, 10000u);
    EXPECT_EQ(*deferred, covered);
    EXPECT_GT(*forward, covered);
}

} // namespace
