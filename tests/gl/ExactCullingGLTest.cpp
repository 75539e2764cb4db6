// The hidden back faces of closed meshes seen from outside left out of the draw
// (GlRenderer::setExactCulling, on by default): an object whose mesh is closed and oriented
// outwards, seen with the near plane clear of its bounding sphere, is drawn without the back
// faces that are more than two edges from any face not surely a back face on the screen. In
// exact arithmetic no back face is ever the nearest surface from outside; on the rasteriser's
// snapped geometry one can be at the outline (the CPU pipeline shows a back face nearer by
// 1.3e-4 in depth there, and a tie at 6e-8 that the draw order settles), which is why the
// faces near the outline stay, in the mesh's order. Every image here is the both-sided
// draw's, byte for byte: primitives, glmark2's bunny, a mesh of many tiny triangles, a
// mirrored TG, in every mode and side lighting, from fixed views and from hundreds of random
// ones; where the proof does not hold (the eye inside, the near plane cutting the mesh, an
// open mesh, a flipped face, an inside-out mesh) both sides are drawn.
#include "TestData.h"
#include "gl/GlTestUtil.h"

#include "llum/core/Normals.h"
#include "llum/core/Orientation.h"
#include "llum/core/Primitives.h"
#include "llum/core/SurfaceFacts.h"
#include "llum/scene/SceneLoader.h"
#include "llum/soft/Explain.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace llum;
using namespace llum::test;

namespace {

const char* const BUNNY = "/usr/share/glmark2/models/bunny.obj";

struct BothWays {
    Image exact, bothSides;
    bool culled = false; // object 0 was drawn with its back faces culled
};

BothWays renderBoth(const Scene& s) {
    GlRenderer& r = renderer();
    BothWays out;
    r.setExactCulling(true);
    out.exact = render(s);
    out.culled = r.culledBackFaces(0);
    r.setExactCulling(false);
    out.bothSides = render(s);
    EXPECT_FALSE(r.culledBackFaces(0));
    r.setExactCulling(true); // the default
    return out;
}

// The pixels that differ; the first few are printed (where, and both values).
std::size_t differingPixels(const Image& a, const Image& b) {
    std::size_t n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const glm::ivec3 pa = pixel(a, x, y), pb = pixel(b, x, y);
            if (pa == pb)
                continue;
            // How many of its 8 neighbours show the background (the corner's colour): > 0 on
            // the model's outline.
            int background = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (x + dx >= 0 && x + dx < a.width && y + dy >= 0 && y + dy < a.height)
                        background += pixel(b, x + dx, y + dy) == pixel(b, 0, 0);
            if (++n <= 4)
                std::printf("pixel (%d, %d): culled %d %d %d, both sides %d %d %d, %d neighbours "
                            "background\n",
                            x, y, pa.r, pa.g, pa.b, pb.r, pb.g, pb.b, background);
        }
    return n;
}

Material testMaterial() {
    Material m;
    m.ambient = {0.3f, 0.2f, 0.1f};
    m.diffuse = {0.6f, 0.4f, 0.2f};
    m.specular = glm::vec3(0.5f);
    m.shininess = 20.0f;
    return m;
}

Object primitive(const std::string& name, NormalsMode normals = NormalsMode::Vertex) {
    Object o;
    o.spec.primitive = findPrimitive(name);
    o.spec.normals = normals;
    o.spec.material = testMaterial();
    if (name == "icosphere")
        o.spec.subdivisions = 6; // 81,920 triangles: many smaller than a pixel
    buildObject(o);
    return o;
}

Object meshObject(Mesh m) {
    Object o;
    o.mesh = std::move(m);
    o.mesh.setMaterial(testMaterial());
    computeVertexNormals(o.mesh, Weighting::Uniform);
    return o;
}

// The object framed by llum (sceneForObject), then the eye moved around it: from the front,
// the side, above, below, and close: the bounding sphere 0.3 of its radius from the eye and
// the near plane just in front of it.
Scene view(Scene s, int which) {
    const glm::vec3 target = s.camera.target;
    const glm::vec3 back = s.camera.eye - target;
    const float d = glm::length(back);
    const glm::vec3 dirs[] = {glm::normalize(back),
                              {1, 0.2f, 0.1f},
                              {0.1f, 1, 0.3f},
                              {-0.4f, -0.8f, -0.5f},
                              {0.3f, 0.4f, 1.0f}};
    s.camera.eye = target + glm::normalize(dirs[which]) * d * (which == 3 ? 1.3f : 1.0f);
    if (which == 4) {
        const float r = surfaceFacts(s.objects[0].mesh).radius; // as framed: the same sphere
        s.camera.eye = target + glm::normalize(dirs[which]) * 1.3f * r;
        s.camera.near = 0.25f * r;
    }
    if (std::abs(glm::normalize(dirs[which]).y) > 0.9f)
        s.camera.up = {0, 0, 1};
    return s;
}
constexpr int VIEWS = 5;

// Every view, mode and side lighting: `expectCulled` says whether the culling must have been
// used; either way the images are the same bytes.
void expectTheSameBytes(const Scene& framed, bool expectCulled) {
    int renders = 0, differing = 0;
    for (int v = 0; v < VIEWS; ++v)
        for (Shading shading : {Shading::None, Shading::Flat, Shading::Gouraud, Shading::Phong})
            for (bool twoSided : {false, true}) {
                if (twoSided && shading == Shading::None)
                    continue;
                Scene s = view(framed, v);
                s.image.width = 160;
                s.image.height = 120;
                s.shading = shading;
                s.twoSided = twoSided;
                SCOPED_TRACE(testing::Message() << "view " << v << ", " << toString(shading)
                                                << (twoSided ? ", two-sided" : ""));
                const BothWays b = renderBoth(s);
                EXPECT_EQ(b.culled, expectCulled);
                const std::size_t n = differingPixels(b.exact, b.bothSides);
                EXPECT_EQ(n, 0u);
                ++renders;
                differing += n > 0;
            }
    std::printf("%d of %d renders differ\n", differing, renders);
}

TEST(ExactCulling, TheFactsOfThePrimitives) {
    EXPECT_TRUE(surfaceFacts(primitive("sphere").mesh).outward);
    EXPECT_TRUE(surfaceFacts(primitive("cube").mesh).outward);
    EXPECT_TRUE(surfaceFacts(primitive("cube", NormalsMode::Face).mesh).outward);
    EXPECT_TRUE(surfaceFacts(primitive("torus").mesh).outward);
    EXPECT_TRUE(surfaceFacts(primitive("icosphere").mesh).outward);
    EXPECT_FALSE(surfaceFacts(primitive("quad").mesh).closed);
}

TEST(ExactCulling, ClosedPrimitivesAreCulledFromEveryView) {
    for (const char* name : {"sphere", "cube", "torus", "icosphere"})
        for (NormalsMode normals : {NormalsMode::Vertex, NormalsMode::Face}) {
            SCOPED_TRACE(testing::Message()
                         << name << (normals == NormalsMode::Face ? " face" : ""));
            expectTheSameBytes(sceneForObject(primitive(name, normals)), true);
        }
}

TEST(ExactCulling, TheTeapot) {
    const Object teapot = primitive("teapot");
    expectTheSameBytes(sceneForObject(teapot),
                       surfaceFacts(teapot.mesh).backFacesHiddenFromOutside());
}

TEST(ExactCulling, TheBunnyIsCulledFromEveryView) {
    LLUM_REQUIRE_TEST_DATA(BUNNY, "glmark2-data");
    Object o;
    o.spec.mesh = BUNNY;
    buildObject(o);
    EXPECT_TRUE(surfaceFacts(o.mesh).outward);
    expectTheSameBytes(sceneForObject(std::move(o)), true);
}

TEST(ExactCulling, AMirroringTransformCullsTheOtherWinding) {
    Scene s = sceneForObject(primitive("torus"));
    s.objects[0].transform = glm::scale(glm::mat4(1), glm::vec3(-1.0f, 1.0f, 0.8f));
    expectTheSameBytes(s, true);
}

TEST(ExactCulling, TheEyeInsideAClosedMeshDrawsBothSides) {
    Scene s = sceneForObject(primitive("sphere"));
    s.camera.eye = {0.1f, 0.2f, 0.3f};
    s.camera.target = {0, 0, -1};
    s.camera.near = 0.05f;
    const BothWays b = renderBoth(s);
    EXPECT_FALSE(b.culled);
    EXPECT_EQ(differingPixels(b.exact, b.bothSides), 0u);
    // The inside is what is seen: every pixel is the sphere's.
    const Image& img = b.exact;
    EXPECT_NE(pixel(img, img.width / 2, img.height / 2), to8bit(s.image.background));
}

TEST(ExactCulling, ANearPlaneThatCutsTheMeshDrawsBothSides) {
    Scene s = sceneForObject(primitive("sphere"));
    s.camera.eye = {0, 0, 3};
    s.camera.target = {0, 0, 0};
    s.camera.near = 2.5f; // the plane z = 0.5 cuts the unit sphere: its inside shows
    const BothWays b = renderBoth(s);
    EXPECT_FALSE(b.culled);
    EXPECT_EQ(differingPixels(b.exact, b.bothSides), 0u);
    // Just clear of the sphere (its nearest point is 2 away), it culls again.
    s.camera.near = 1.9f;
    EXPECT_TRUE(renderBoth(s).culled);
    s.camera.near = 2.0f; // touching: not proven clear
    EXPECT_FALSE(renderBoth(s).culled);
}

TEST(ExactCulling, AnOpenMeshDrawsBothSides) {
    Mesh m = makeSphere(24, 12);
    m.indices.resize(m.indices.size() - 3 * 24); // no bottom cap: a bowl
    Scene s = sceneForObject(meshObject(std::move(m)));
    s.camera.eye = {0.3f, -2.5f, 1.5f}; // looking into the bowl: its inside shows
    const BothWays b = renderBoth(s);
    EXPECT_FALSE(b.culled);
    EXPECT_EQ(differingPixels(b.exact, b.bothSides), 0u);
}

TEST(ExactCulling, AMeshWithOneFlippedFaceDrawsBothSides) {
    Mesh m = makeIcosphere(1);
    std::swap(m.indices[0], m.indices[1]);
    EXPECT_TRUE(surfaceFacts(m).closed);
    EXPECT_FALSE(surfaceFacts(m).oriented);
    Scene s = sceneForObject(meshObject(std::move(m)));
    const BothWays b = renderBoth(s);
    EXPECT_FALSE(b.culled);
    EXPECT_EQ(differingPixels(b.exact, b.bothSides), 0u);
}

TEST(ExactCulling, AnInsideOutMeshDrawsBothSides) {
    Mesh m = makeSphere(24, 12);
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
        std::swap(m.indices[t], m.indices[t + 1]);
    Scene s = sceneForObject(meshObject(std::move(m)));
    // A model alone is turned the right way out (SPEC §4); a scene draws what it says: undo.
    ASSERT_EQ(s.notes.size(), 1u);
    flipWinding(s.objects[0].mesh);
    EXPECT_FALSE(surfaceFacts(s.objects[0].mesh).outward);
    const BothWays b = renderBoth(s);
    EXPECT_FALSE(b.culled);
    EXPECT_EQ(differingPixels(b.exact, b.bothSides), 0u);
}

// A renderer of its own (its own context), made and dropped while the shared one lives: the
// shared one's context must survive it.
TEST(ExactCulling, IsOnByDefault) {
    const Scene s = sceneForObject(primitive("sphere"));
    {
        GlRenderer r;
        r.render(s);
        EXPECT_TRUE(r.culledBackFaces(0));
    }
    render(s);
    EXPECT_TRUE(renderer().culledBackFaces(0));
}

TEST(ExactCulling, ObjectsAreDecidedOneByOne) {
    Scene s = sceneForObject(primitive("sphere"));
    Object quad = primitive("quad");
    quad.transform = glm::translate(glm::mat4(1), glm::vec3(0.5f, 0, 1.2f)) *
                     glm::rotate(glm::mat4(1), glm::radians(150.0f), glm::vec3(0, 1, 0));
    s.objects.push_back(std::move(quad));
    Object inner = primitive("cube");
    inner.transform = glm::scale(glm::mat4(1), glm::vec3(0.3f));
    s.objects.push_back(std::move(inner));
    const BothWays b = renderBoth(s);
    GlRenderer& r = renderer();
    r.setExactCulling(true);
    render(s);
    EXPECT_TRUE(r.culledBackFaces(0));
    EXPECT_FALSE(r.culledBackFaces(1));
    EXPECT_TRUE(r.culledBackFaces(2));
    EXPECT_EQ(differingPixels(b.exact, b.bothSides), 0u);
}

// The viewer rewrites an object's buffers in place when its sizes hold (uploadObject): the
// triangles left out are chosen again for the moved positions, not kept from the last view.
TEST(ExactCulling, AMeshRewrittenInPlaceIsChosenAgain) {
    GlRenderer& r = renderer();
    Scene s = sceneForObject(primitive("torus"));
    s.image.width = 160;
    s.image.height = 120;
    r.upload(s);
    r.draw(s);
    ASSERT_TRUE(r.culledBackFaces(0));
    for (glm::vec3& p : s.objects[0].mesh.positions) // the torus turned over, in place
        p = glm::vec3(p.x, -p.z, p.y);
    computeVertexNormals(s.objects[0].mesh, Weighting::Uniform);
    r.uploadObject(s, 0);
    r.draw(s);
    EXPECT_TRUE(r.culledBackFaces(0));
    const Image culled = r.readback();
    r.setExactCulling(false);
    r.draw(s);
    const Image both = r.readback();
    r.setExactCulling(true);
    EXPECT_EQ(differingPixels(culled, both), 0u);
}

TEST(ExactCulling, TheCullBackFacesExtensionStillCullsEverything) {
    Scene s = sceneForObject(primitive("quad"));
    s.cullBackFaces = true;
    s.camera.eye = {0, 0, -3}; // behind the quad: nothing drawn
    const Image img = render(s);
    EXPECT_TRUE(renderer().culledBackFaces(0));
    for (std::size_t i = 0; i < img.pixels.size(); i += 4)
        ASSERT_EQ(img.pixels[i] + img.pixels[i + 1] + img.pixels[i + 2], 0);
}

// For a failure: what the CPU pipeline saw at each differing pixel (every fragment, in
// drawing order, with its depth and facing).
void explainDifferences(const Scene& s, const BothWays& b) {
    for (int y = 0; y < s.image.height; ++y)
        for (int x = 0; x < s.image.width; ++x) {
            if (pixel(b.exact, x, y) == pixel(b.bothSides, x, y))
                continue;
            const PixelExplanation e = explainPixel(s, x, y);
            std::printf("pixel (%d, %d): the CPU pipeline's winner is triangle %u\n", x, y,
                        e.triangle);
            for (const PixelExplanation::Fragment& f : e.fragments)
                std::printf("  triangle %u depth %.9g %s\n", f.triangle, f.depth,
                            f.front ? "front" : "back");
        }
}

// Random views of the closed models: random directions and distances, sizes, modes, side
// lighting, a third with a stretching or mirroring TG. The same bytes in every one.
TEST(ExactCulling, RandomViewsGiveTheSameBytes) {
    LLUM_REQUIRE_TEST_DATA(BUNNY, "glmark2-data");
    // LLUM_CULLING_VIEWS=N: more (1,500 were drawn when the culling was made the default).
    const char* env = std::getenv("LLUM_CULLING_VIEWS");
    const int count = env ? std::max(1, std::atoi(env)) : 120;
    std::vector<Object> objects;
    for (const char* name : {"sphere", "icosphere", "torus", "cube"})
        objects.push_back(primitive(name));
    {
        Object o;
        o.spec.mesh = BUNNY;
        buildObject(o);
        objects.push_back(std::move(o));
    }
    std::srand(12345);
    auto rnd = [] { return float(std::rand()) / float(RAND_MAX); };
    int renders = 0, differing = 0, culled = 0;
    for (int k = 0; k < count; ++k) {
        Object o = objects[std::size_t(k) % objects.size()];
        if (k % 3 == 0)
            o.transform = glm::scale(glm::mat4(1),
                                     glm::vec3(rnd() < 0.3f ? -1.0f : 1.0f, 0.5f + rnd(), 1.0f));
        Scene s = sceneForObject(o);
        const glm::vec3 dir = glm::normalize(glm::vec3(rnd() - 0.5f, rnd() - 0.5f, rnd() - 0.5f));
        const float d = glm::length(s.camera.eye - s.camera.target) * (0.8f + 1.5f * rnd());
        s.camera.eye = s.camera.target + dir * d;
        if (std::abs(dir.y) > 0.9f)
            s.camera.up = {0, 0, 1};
        const int sizes[][2] = {{97, 71}, {160, 120}, {640, 480}, {333, 250}};
        s.image.width = sizes[k % 4][0];
        s.image.height = sizes[k % 4][1];
        s.shading = Shading(k % 4);
        s.twoSided = (k / 4) % 2;
        const BothWays b = renderBoth(s);
        culled += b.culled;
        const std::size_t n = differingPixels(b.exact, b.bothSides);
        if (n > 0)
            explainDifferences(s, b);
        ++renders;
        differing += n > 0;
    }
    std::printf("%d of %d random renders differ (%d culled)\n", differing, renders, culled);
    EXPECT_EQ(differing, 0);
}

} // namespace
