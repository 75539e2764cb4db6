// The uniform-material programs (an object whose material is the same at every vertex reads
// it from uniforms, not from attributes and varyings) against the lecture's per-vertex path.
// Where the vertex shader lights (none, flat, gouraud) both read the same values: the same
// image, byte for byte. In phong the per-vertex path interpolates the material, and
// llvmpipe's perspective-correct interpolation (a/w interpolated, times w) does not give back
// a constant exactly: a few pixels may round to the next 8-bit level. (Declaring the
// material varyings `flat` makes the two byte-identical here, which is how that was told
// apart from a difference in the lighting code.) Objects whose material varies keep the
// per-vertex path and show every material.
#include "TestData.h"
#include "Tolerance.h"
#include "gl/GlTestUtil.h"

#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"
#include "llum/scene/SceneLoader.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

using namespace llum;
using namespace llum::test;

namespace {

const char* const BUNNY = "/usr/share/glmark2/models/bunny.obj";

// Renders with the uniform path on and off (restoring the default), on the shared renderer.
struct BothPaths {
    Image uniform, perVertex;
    bool usedUniform = false; // object 0 was drawn with a uniform-material program
};

BothPaths renderBoth(const Scene& s) {
    GlRenderer& r = renderer();
    BothPaths out;
    out.uniform = render(s);
    out.usedUniform = r.drawsWithUniformMaterial(0);
    r.setUniformMaterials(false);
    out.perVertex = render(s);
    r.setUniformMaterials(true);
    return out;
}

// Byte for byte where the vertex shader lights; in phong, at most PIXEL_FORMULA_TOLERANCE
// (1/255) at no more than IMAGE_MAX_FRACTION of the pixels (the interpolation of a constant).
void expectSamePicture(const BothPaths& b, Shading shading) {
    ASSERT_EQ(b.uniform.pixels.size(), b.perVertex.pixels.size());
    std::size_t differing = 0;
    int maxDiff = 0;
    for (std::size_t i = 0; i < b.uniform.pixels.size(); i += 4) {
        int d = 0;
        for (std::size_t c = 0; c < 4; ++c)
            d = std::max(d,
                         std::abs(int(b.uniform.pixels[i + c]) - int(b.perVertex.pixels[i + c])));
        differing += d > 0;
        maxDiff = std::max(maxDiff, d);
    }
    if (shading != Shading::Phong) {
        EXPECT_EQ(differing, 0u) << "pixels differ, by up to " << maxDiff;
        return;
    }
    std::printf("phong: %zu of %zu pixels differ, by up to %d/255\n", differing,
                b.uniform.pixels.size() / 4, maxDiff);
    EXPECT_LE(maxDiff, PIXEL_FORMULA_TOLERANCE);
    EXPECT_LE(double(differing), IMAGE_MAX_FRACTION * double(b.uniform.pixels.size() / 4))
        << differing << " pixels differ";
}

// A sphere under two close lights, one attenuated: every term of the formula shows.
Scene sphereScene() {
    Scene s = quadScene(96, 1, {0.6f, 0.8f, 1.4f});
    Light second;
    second.position = {-1.0f, -0.3f, 1.0f};
    second.color = {0.4f, 0.5f, 0.9f};
    second.attenuation = {1.0f, 0.3f, 0.2f};
    s.lights.push_back(second);
    Object& o = s.objects[0];
    o.mesh = makeSphere(24, 12);
    o.mesh.setMaterial(*o.spec.material);
    computeVertexNormals(o.mesh, Weighting::Uniform);
    s.camera.eye = {0, 0, 3};
    return s;
}

void expectSameImageInEveryMode(Scene s) {
    for (Shading shading : {Shading::None, Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (SpecularModel specular : {SpecularModel::Phong, SpecularModel::Blinn})
            for (bool twoSided : {false, true}) {
                s.shading = shading;
                s.specular = specular;
                s.twoSided = twoSided;
                SCOPED_TRACE(testing::Message()
                             << toString(shading) << " blinn " << (specular == SpecularModel::Blinn)
                             << " two-sided " << twoSided);
                const BothPaths b = renderBoth(s);
                EXPECT_TRUE(b.usedUniform);
                expectSamePicture(b, s.shading);
            }
}

// Vertices above y = 0 red, the others blue (ambient and specular off: plain colours).
void twoMaterials(Mesh& m) {
    Material red, blue;
    red.ambient = blue.ambient = glm::vec3(0);
    red.specular = blue.specular = glm::vec3(0);
    red.diffuse = {1, 0, 0};
    blue.diffuse = {0, 0, 1};
    m.setMaterial(blue);
    for (std::size_t v = 0; v < m.vertexCount(); ++v)
        if (m.positions[v].y > 0) {
            m.ambient[v] = red.ambient;
            m.diffuse[v] = red.diffuse;
            m.specular[v] = red.specular;
            m.shininess[v] = red.shininess;
        }
}

// Pixels of the image that are pure red and pure blue (shading None: kd as it is).
std::pair<int, int> redAndBlue(const Image& img) {
    int red = 0, blue = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const glm::ivec3 p = pixel(img, x, y);
            red += p == glm::ivec3(255, 0, 0);
            blue += p == glm::ivec3(0, 0, 255);
        }
    return {red, blue};
}

} // namespace

TEST(UniformMaterial, SphereLooksAsOnThePerVertexPathInEveryMode) {
    expectSameImageInEveryMode(sphereScene());
}

TEST(UniformMaterial, BunnyLooksAsOnThePerVertexPathInEveryMode) {
    LLUM_REQUIRE_TEST_DATA(BUNNY, "glmark2-data");
    Object o;
    o.spec.mesh = BUNNY;
    buildObject(o);
    Scene s = sceneForObject(std::move(o));
    s.image.width = 200;
    s.image.height = 150;
    expectSameImageInEveryMode(s);
}

TEST(UniformMaterial, AMeshWithTwoMaterialsKeepsThePerVertexPathAndShowsBoth) {
    Scene s = sphereScene();
    s.shading = Shading::None;
    twoMaterials(s.objects[0].mesh);
    const BothPaths b = renderBoth(s);
    EXPECT_FALSE(b.usedUniform);
    expectSamePicture(b, s.shading);
    const auto [red, blue] = redAndBlue(b.uniform);
    EXPECT_GT(red, 300);
    EXPECT_GT(blue, 300);
}

TEST(UniformMaterial, UniformAndPerVertexObjectsInOneFrameMatchThePerVertexPath) {
    // Both programs in one frame: each must get the frame's matrices and lights.
    Scene s = sphereScene();
    Object varied = s.objects[0];
    twoMaterials(varied.mesh);
    varied.transform = glm::translate(glm::mat4(1), {0.9f, 0.0f, 0.0f}) *
                       glm::scale(glm::mat4(1), glm::vec3(0.5f));
    s.objects[0].transform = glm::translate(glm::mat4(1), {-0.6f, 0.0f, 0.0f});
    s.objects.push_back(varied);
    for (Shading shading : {Shading::None, Shading::Gouraud, Shading::Phong}) {
        s.shading = shading;
        SCOPED_TRACE(toString(shading));
        const BothPaths b = renderBoth(s);
        EXPECT_TRUE(b.usedUniform);
        EXPECT_FALSE(renderer().drawsWithUniformMaterial(1));
        expectSamePicture(b, s.shading);
    }
}

TEST(UniformMaterial, AMaterialEditInPlaceIsDetectedAgain) {
    // The viewer's path: uploadObject with buffers of the same size overwrites them.
    Scene s = sphereScene();
    s.shading = Shading::None;
    GlRenderer& r = renderer();
    r.upload(s);
    EXPECT_TRUE(r.drawsWithUniformMaterial(0));
    twoMaterials(s.objects[0].mesh);
    r.uploadObject(s, 0);
    EXPECT_FALSE(r.drawsWithUniformMaterial(0));
    r.draw(s);
    const auto [red, blue] = redAndBlue(r.readback());
    EXPECT_GT(red, 300);
    EXPECT_GT(blue, 300);
    Material green;
    green.diffuse = {0, 1, 0};
    s.objects[0].mesh.setMaterial(green);
    r.uploadObject(s, 0);
    EXPECT_TRUE(r.drawsWithUniformMaterial(0));
}
