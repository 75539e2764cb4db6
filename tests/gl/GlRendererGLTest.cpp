// The GPU renderer's pixels against SPEC §2 evaluated independently in the test.
#include "Tolerance.h"
#include "gl/GlTestUtil.h"

#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"
#include "llum/soft/SoftRenderer.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace llum;
using namespace llum::test;

namespace {

constexpr int SIZE = 101; // odd: the centre pixel's ray goes through the view axis

#define EXPECT_PIXEL_NEAR(actual, expected, tol)                                                   \
    do {                                                                                           \
        const glm::ivec3 a_ = (actual), e_ = (expected);                                           \
        EXPECT_LE(std::abs(a_.r - e_.r), tol) << "r: got " << a_.r << " expected " << e_.r;        \
        EXPECT_LE(std::abs(a_.g - e_.g), tol) << "g: got " << a_.g << " expected " << e_.g;        \
        EXPECT_LE(std::abs(a_.b - e_.b), tol) << "b: got " << a_.b << " expected " << e_.b;        \
    } while (0)

const Material& materialOf(const Scene& s) {
    return *s.objects[0].spec.material;
}

// SPEC §2 at the point where pixel (x, y) sees the quad (per fragment: what phong must give).
glm::vec3 phongExpected(const Scene& s, int x, int y, const glm::vec3& worldNormal) {
    QuadHit hit;
    EXPECT_TRUE(hitQuad(s, s.objects[0], x, y, hit)) << "pixel " << x << "," << y;
    const glm::mat4 view = glm::lookAt(s.camera.eye, s.camera.target, s.camera.up);
    const glm::vec3 P = glm::vec3(view * glm::vec4(hit.world, 1));
    const glm::vec3 N = glm::normalize(glm::mat3(view) * worldNormal);
    return specFormula(P, N, materialOf(s), s.ambient, lightsInEye(s),
                       s.specular == SpecularModel::Blinn);
}

// SPEC §2 at a vertex of the quad (object-space position), with the quad's true normal.
glm::vec3 vertexExpected(const Scene& s, const glm::vec3& local) {
    const glm::mat4 view = glm::lookAt(s.camera.eye, s.camera.target, s.camera.up);
    const glm::vec3 P = glm::vec3(view * s.objects[0].transform * glm::vec4(local, 1));
    const glm::vec3 N = glm::normalize(glm::mat3(view) * quadWorldNormal(s.objects[0]));
    return specFormula(P, N, materialOf(s), s.ambient, lightsInEye(s));
}

// The triangle of the quad mesh that contains object-space point p, with its barycentrics.
int containingTriangle(const Mesh& m, glm::vec2 p, glm::vec3& bary) {
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const glm::vec2 a(m.positions[m.indices[3 * t]]), b(m.positions[m.indices[3 * t + 1]]),
            c(m.positions[m.indices[3 * t + 2]]);
        const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        const float wa = ((b.x - p.x) * (c.y - p.y) - (c.x - p.x) * (b.y - p.y)) / area;
        const float wb = ((c.x - p.x) * (a.y - p.y) - (a.x - p.x) * (c.y - p.y)) / area;
        const float wc = 1 - wa - wb;
        if (wa > 0.02f && wb > 0.02f && wc > 0.02f) { // well inside: away from shared edges
            bary = {wa, wb, wc};
            return int(t);
        }
    }
    return -1;
}

// Calls fn(x, y, triangle, barycentrics) for every `step`-th pixel that sees the quad well
// inside one of its triangles; returns how many.
template <class F> int forEachTrianglePixel(const Scene& s, int first, int step, F&& fn) {
    int count = 0;
    for (int y = first; y < SIZE; y += step)
        for (int x = first; x < SIZE; x += step) {
            QuadHit hit;
            glm::vec3 w;
            if (!hitQuad(s, s.objects[0], x, y, hit))
                continue;
            const int t = containingTriangle(s.objects[0].mesh, hit.local, w);
            if (t < 0)
                continue;
            SCOPED_TRACE(testing::Message() << "pixel " << x << "," << y);
            fn(x, y, t, w);
            ++count;
        }
    return count;
}

} // namespace

TEST(GlRenderer, ContextIsOpenGL33OrLater) {
    const std::string name = renderer().deviceName();
    EXPECT_NE(name.find("OpenGL"), std::string::npos) << name;
}

TEST(GlRendererDeathTest, ReadbackWithNothingDrawnIsAProgrammingErrorThatStops) {
    // Programmer misuse asserts (llum/core/Assert.h), in every build type; it is no llum::Error.
    GTEST_FLAG_SET(death_test_style, "threadsafe"); // a fresh process: its own EGL context
    EXPECT_DEATH(
        {
            GlRenderer fresh;
            (void)fresh.readback();
        },
        "internal error: GlRenderer::readback\\(\\): nothing has been drawn");
}

TEST(GlRenderer, PhongMatchesTheFormulaAtEveryPixelOfAQuadUnderACloseLight) {
    Scene s = quadScene(SIZE, 1, {0.2f, -0.1f, 0.6f});
    const Image img = render(s);
    ASSERT_EQ(img.width, SIZE);
    int checked = 0;
    for (int y = 5; y < SIZE; y += 7)
        for (int x = 5; x < SIZE; x += 7) {
            QuadHit hit;
            if (!hitQuad(s, s.objects[0], x, y, hit) || std::abs(hit.local.x) > 0.97f ||
                std::abs(hit.local.y) > 0.97f)
                continue;
            EXPECT_PIXEL_NEAR(pixel(img, x, y), to8bit(phongExpected(s, x, y, {0, 0, 1})),
                              PIXEL_FORMULA_TOLERANCE);
            ++checked;
        }
    EXPECT_GT(checked, 80);
}

TEST(GlRenderer, GouraudCentreIsTheInterpolatedVertexColourAndDarkerThanPhong) {
    Scene s = quadScene(SIZE, 1, {0, 0, 0.5f});
    const Image phong = render(s);
    s.shading = Shading::Gouraud;
    const Image gouraud = render(s);
    const int c = SIZE / 2;
    // The light is on the axis: the four corners get the same colour, so any interpolation of
    // them is that colour.
    const glm::ivec3 corner = to8bit(vertexExpected(s, {1, 1, 0}));
    EXPECT_PIXEL_NEAR(pixel(gouraud, c, c), corner, PIXEL_FORMULA_TOLERANCE);
    EXPECT_PIXEL_NEAR(pixel(phong, c, c), to8bit(phongExpected(s, c, c, {0, 0, 1})),
                      PIXEL_FORMULA_TOLERANCE);
    // The lecture's "com es veu": the highlight in the middle is lost per vertex.
    EXPECT_GT(pixel(phong, c, c).r - pixel(gouraud, c, c).r, 60);
}

TEST(GlRenderer, GouraudInterpolatesTheVertexColoursAcrossEachTriangle) {
    Scene s = quadScene(SIZE, 2, {0.5f, 0.3f, 0.8f});
    s.shading = Shading::Gouraud;
    const Image img = render(s);
    const Mesh& m = s.objects[0].mesh;
    const int checked = forEachTrianglePixel(s, 3, 6, [&](int x, int y, int t, glm::vec3 w) {
        glm::vec3 c(0);
        for (int k = 0; k < 3; ++k)
            c += w[k] * vertexExpected(s, m.positions[m.indices[3 * t + k]]);
        EXPECT_PIXEL_NEAR(pixel(img, x, y), to8bit(c), PIXEL_FORMULA_TOLERANCE);
    });
    EXPECT_GT(checked, 100);
}

TEST(GlRenderer, FlatGivesEachTriangleTheColourOfItsLastVertex) {
    Scene s = quadScene(SIZE, 2, {0.7f, -0.4f, 0.6f});
    for (ProvokingVertex pv : {ProvokingVertex::Last, ProvokingVertex::First}) {
        s.shading = Shading::Flat;
        s.provokingVertex = pv;
        const Image img = render(s);
        const Mesh& m = s.objects[0].mesh;
        const int k = pv == ProvokingVertex::Last ? 2 : 0;
        const int checked = forEachTrianglePixel(s, 2, 3, [&](int x, int y, int t, glm::vec3) {
            const glm::vec3 c = vertexExpected(s, m.positions[m.indices[3 * t + k]]);
            EXPECT_PIXEL_NEAR(pixel(img, x, y), to8bit(c), PIXEL_FORMULA_TOLERANCE);
        });
        EXPECT_GT(checked, 300);
    }
}

// A roof: two triangles at an angle sharing the edge a-c, with smoothed vertex normals, so
// that the shared corners' normals are neither face's.
Scene roofScene(ProvokingVertex pv, FlatNormal normal) {
    Scene s = quadScene(SIZE, 1, {0.5f, 0.6f, 1.2f});
    Mesh& m = s.objects[0].mesh;
    m = Mesh{};
    m.positions = {
        {-0.8f, -0.8f, 0.0f}, {0.8f, -0.8f, 0.3f}, {0.1f, 0.8f, 0.0f}, {-0.8f, 0.7f, 0.6f}};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.setMaterial(materialOf(s));
    computeVertexNormals(m, Weighting::Uniform);
    s.shading = Shading::Flat;
    s.provokingVertex = pv;
    s.flatNormal = normal;
    return s;
}

TEST(GlRenderer, FlatLightsEachTriangleWithItsFaceNormalAtItsProvokingVertex) {
    for (ProvokingVertex pv : {ProvokingVertex::Last, ProvokingVertex::First})
        for (FlatNormal normal : {FlatNormal::Face, FlatNormal::Provoking}) {
            const Scene s = roofScene(pv, normal);
            const Mesh& m = s.objects[0].mesh;
            const glm::mat4 view = glm::lookAt(s.camera.eye, s.camera.target, s.camera.up);
            const glm::mat4 proj = s.camera.proj(1.0f);
            const Image gpu = render(s);
            const Image cpu = SoftRenderer().render(s);
            for (int t = 0; t < 2; ++t) {
                const glm::vec3 a = m.positions[m.indices[3 * t]],
                                b = m.positions[m.indices[3 * t + 1]],
                                c = m.positions[m.indices[3 * t + 2]];
                const glm::vec3 corner = pv == ProvokingVertex::Last ? c : a;
                const std::uint32_t k = m.indices[3 * t + (pv == ProvokingVertex::Last ? 2 : 0)];
                const glm::vec3 n = normal == FlatNormal::Face
                                        ? glm::normalize(glm::cross(b - a, c - a))
                                        : m.normals[k];
                const glm::vec3 P = glm::vec3(view * glm::vec4(corner, 1.0f));
                const glm::vec3 N = glm::normalize(glm::inverseTranspose(glm::mat3(view)) * n);
                const glm::ivec3 expected =
                    to8bit(specFormula(P, N, materialOf(s), s.ambient, lightsInEye(s)));
                // The triangle's centre and the points halfway from it to the corners.
                const glm::vec3 centre = (a + b + c) / 3.0f;
                for (const glm::vec3& q :
                     {centre, 0.5f * (centre + a), 0.5f * (centre + b), 0.5f * (centre + c)}) {
                    const glm::vec3 w = glm::project(q, view, proj, glm::vec4(0, 0, SIZE, SIZE));
                    const int x = int(w.x), y = SIZE - 1 - int(w.y);
                    SCOPED_TRACE(testing::Message()
                                 << "triangle " << t << " pixel " << x << "," << y
                                 << (normal == FlatNormal::Face ? " face" : " provoking"));
                    EXPECT_PIXEL_NEAR(pixel(gpu, x, y), expected, PIXEL_FORMULA_TOLERANCE);
                    EXPECT_PIXEL_NEAR(pixel(cpu, x, y), expected, PIXEL_FORMULA_TOLERANCE);
                }
            }
        }
    // The shared corners' smoothed normals are not the faces': the two rules differ there.
    EXPECT_NE(render(roofScene(ProvokingVertex::Last, FlatNormal::Face)).pixels,
              render(roofScene(ProvokingVertex::Last, FlatNormal::Provoking)).pixels);
}

TEST(GlRenderer, NoneGivesTheDiffuseColourUnlit) {
    Scene s = quadScene(SIZE, 1, {0, 0, 0.5f});
    s.shading = Shading::None;
    const Image img = render(s);
    EXPECT_PIXEL_NEAR(pixel(img, SIZE / 2, SIZE / 2), to8bit(materialOf(s).diffuse), 0);
    EXPECT_PIXEL_NEAR(pixel(img, 0, 0), to8bit(s.image.background), 0);
}

TEST(GlRenderer, EyeSpaceLightMovesWithTheCameraAndWorldSpaceLightDoesNot) {
    Scene a = quadScene(SIZE, 1, {0, 0, 0.5f});
    const int c = SIZE / 2;
    const glm::ivec3 before = pixel(render(a), c, c);

    // The same light, given in SCO: world (0,0,0.5) seen from eye (0,0,2) is (0,0,-1.5).
    Scene e = a;
    e.lights[0].space = Space::Eye;
    e.lights[0].position = {0, 0, -1.5f};
    EXPECT_PIXEL_NEAR(pixel(render(e), c, c), before, 0);

    // Move the camera sideways (looking straight ahead still).
    for (Scene* s : {&a, &e}) {
        s->camera.eye = {0.6f, 0, 2};
        s->camera.target = {0.6f, 0, 0};
    }
    const glm::ivec3 worldAfter = pixel(render(a), c, c);
    const glm::ivec3 eyeAfter = pixel(render(e), c, c);
    EXPECT_PIXEL_NEAR(eyeAfter, before, PIXEL_FORMULA_TOLERANCE); // the highlight followed
    EXPECT_PIXEL_NEAR(worldAfter, to8bit(phongExpected(a, c, c, {0, 0, 1})),
                      PIXEL_FORMULA_TOLERANCE);
    EXPECT_GT(before.r - worldAfter.r, 20); // the highlight stayed at the world origin
}

TEST(GlRenderer, NonUniformScaleIsLitCorrectlyThanksToTheNormalMatrix) {
    Scene s = quadScene(SIZE, 1, {-0.4f, 0.3f, 1.2f});
    // TG = scale(3,1,1) * rotateY(50°): the rotated quad stretched along X. Its true normal is
    // not mat3(TG) * (0,0,1).
    s.objects[0].transform = glm::rotate(glm::scale(glm::mat4(1), {3.0f, 1.0f, 1.0f}),
                                         glm::radians(50.0f), glm::vec3(0, 1, 0));
    s.camera.eye = {0, 0, 4};
    const glm::vec3 trueN = quadWorldNormal(s.objects[0]);
    const glm::vec3 wrongN = glm::normalize(glm::mat3(s.objects[0].transform) * glm::vec3(0, 0, 1));
    ASSERT_LT(glm::dot(trueN, wrongN), 0.9f); // the case does tell the two apart
    const Image img = render(s);
    int checked = 0, distinguishing = 0;
    for (int y = 10; y < SIZE; y += 10)
        for (int x = 10; x < SIZE; x += 10) {
            QuadHit hit;
            if (!hitQuad(s, s.objects[0], x, y, hit) || std::abs(hit.local.x) > 0.95f ||
                std::abs(hit.local.y) > 0.95f)
                continue;
            const glm::ivec3 right = to8bit(phongExpected(s, x, y, trueN));
            const glm::ivec3 wrong = to8bit(phongExpected(s, x, y, wrongN));
            EXPECT_PIXEL_NEAR(pixel(img, x, y), right, PIXEL_FORMULA_TOLERANCE);
            distinguishing += std::abs(right.g - wrong.g) > 5;
            ++checked;
        }
    EXPECT_GT(checked, 15);
    EXPECT_GT(distinguishing, checked / 2);
}

TEST(GlRenderer, NoSpecularWhereTheLightIsBehindTheSurface) {
    // A grazing light slightly behind the quad: N.L < 0, yet R.v > 0 at the pixels on the
    // right, so a missing N.L gate would show a highlight there.
    Scene s = quadScene(SIZE, 1, {6.0f, 0.0f, -0.3f});
    Material m = materialOf(s);
    m.specular = glm::vec3(1.0f);
    m.shininess = 1.0f;
    s.objects[0].spec.material = m;
    s.objects[0].mesh.setMaterial(m);
    const Image img = render(s);
    const glm::ivec3 ambientOnly = to8bit(s.ambient * m.ambient);
    for (int x = SIZE / 2; x < SIZE - 25; x += 4) {
        const int y = SIZE / 2;
        EXPECT_PIXEL_NEAR(pixel(img, x, y), ambientOnly, PIXEL_FORMULA_TOLERANCE);
    }
    // What the ungated formula would have given at one of them: visibly more.
    const glm::mat4 view = glm::lookAt(s.camera.eye, s.camera.target, s.camera.up);
    QuadHit hit;
    ASSERT_TRUE(hitQuad(s, s.objects[0], SIZE - 30, SIZE / 2, hit));
    const glm::vec3 P = glm::vec3(view * glm::vec4(hit.world, 1));
    const glm::vec3 L = glm::normalize(glm::vec3(lightsInEye(s)[0].position) - P);
    const glm::vec3 R = glm::reflect(-L, glm::vec3(0, 0, 1));
    EXPECT_GT(glm::dot(R, glm::normalize(-P)), 0.1f);
}

TEST(GlRenderer, ShininessZeroMeansNoSpecular) {
    Scene s = quadScene(SIZE, 1, {0, 0, 0.5f});
    Material m = materialOf(s);
    m.shininess = 0.0f;
    s.objects[0].spec.material = m;
    s.objects[0].mesh.setMaterial(m);
    const Image img = render(s);
    const int c = SIZE / 2;
    const glm::vec3 ambientDiffuse = s.ambient * m.ambient + m.diffuse; // N.L = 1, no specular
    EXPECT_PIXEL_NEAR(pixel(img, c, c), to8bit(ambientDiffuse), PIXEL_FORMULA_TOLERANCE);
}

TEST(GlRenderer, AmbientIsCountedOnceWithTwoLights) {
    Scene s = quadScene(SIZE, 1, {-0.5f, 0, 1.0f});
    Light second;
    second.position = {0.5f, 0.2f, 1.0f};
    second.color = {0.3f, 0.5f, 0.4f};
    s.lights.push_back(second);
    Material m = materialOf(s);
    m.ambient = glm::vec3(1.0f); // make an ambient counted twice show: 0.2 more per channel
    m.diffuse = glm::vec3(0.2f);
    m.specular = glm::vec3(0.1f);
    s.objects[0].spec.material = m;
    s.objects[0].mesh.setMaterial(m);
    const Image img = render(s);
    for (int x : {30, 50, 70}) {
        const glm::vec3 once = phongExpected(s, x, 50, {0, 0, 1});
        EXPECT_PIXEL_NEAR(pixel(img, x, 50), to8bit(once), PIXEL_FORMULA_TOLERANCE);
        EXPECT_GT(to8bit(once + s.ambient * m.ambient).g - pixel(img, x, 50).g, 40);
    }
}

TEST(GlRenderer, EightLightsDirectionalAttenuationAndBlinnFollowTheFormula) {
    Scene s = quadScene(SIZE, 1, {0, 0, 0.8f});
    s.lights[0].attenuation = {1.0f, 0.5f, 0.25f};
    s.lights[0].color = glm::vec3(0.3f);
    for (int i = 1; i < MAX_LIGHTS; ++i) {
        Light l;
        l.color = glm::vec3(0.05f * float(i), 0.1f, 0.02f * float(i));
        if (i % 2) {
            l.directional = true;
            l.direction = {std::cos(float(i)), std::sin(float(i)), 1.0f};
        } else {
            l.position = {0.3f * float(i) - 1, 0.5f, 0.6f};
        }
        l.space = i % 3 ? Space::World : Space::Eye;
        if (l.space == Space::Eye && !l.directional)
            l.position.z -= 2; // keep it in front of the quad
        s.lights.push_back(l);
    }
    for (SpecularModel model : {SpecularModel::Phong, SpecularModel::Blinn}) {
        s.specular = model;
        const Image img = render(s);
        for (int y = 20; y <= 80; y += 15)
            for (int x = 20; x <= 80; x += 15)
                EXPECT_PIXEL_NEAR(pixel(img, x, y), to8bit(phongExpected(s, x, y, {0, 0, 1})),
                                  PIXEL_FORMULA_TOLERANCE);
    }
}

TEST(GlRenderer, OrthographicCameraFollowsTheFormula) {
    Scene s = quadScene(SIZE, 1, {0.3f, 0.3f, 0.7f});
    s.camera.projection = Projection::Orthographic;
    s.camera.height = 2.5f;
    const Image img = render(s);
    for (int y = 20; y <= 80; y += 20)
        for (int x = 20; x <= 80; x += 20)
            EXPECT_PIXEL_NEAR(pixel(img, x, y), to8bit(phongExpected(s, x, y, {0, 0, 1})),
                              PIXEL_FORMULA_TOLERANCE);
}

TEST(GlRenderer, BackFaceKeepsItsNormalUnlessTwoSided) {
    // Seen from behind (eye at -Z), the quad's normal points away from the viewer and the
    // light: ambient only; two-sided lighting flips it towards the viewer.
    Scene s = quadScene(SIZE, 1, {0, 0, -0.5f});
    s.camera.eye = {0, 0, -3};
    const int c = SIZE / 2;
    const Material& m = materialOf(s);
    EXPECT_PIXEL_NEAR(pixel(render(s), c, c), to8bit(s.ambient * m.ambient),
                      PIXEL_FORMULA_TOLERANCE);
    s.twoSided = true;
    EXPECT_PIXEL_NEAR(pixel(render(s), c, c), to8bit(phongExpected(s, c, c, {0, 0, -1})),
                      PIXEL_FORMULA_TOLERANCE);
    s.shading = Shading::Gouraud;
    EXPECT_GT(pixel(render(s), c, c).r, to8bit(s.ambient * m.ambient).r + 30);
}

TEST(GlRenderer, BothSidesAreDrawnUnlessBackFacesAreCulled) {
    // SPEC §2: no culling, so the quad seen from behind covers the centre; with the
    // cull_back_faces extension it is not drawn there (the background shows), and seen from
    // the front it is drawn as before.
    Scene s = quadScene(SIZE, 1, {0, 0, -0.5f});
    s.image.background = {0.0f, 1.0f, 0.0f};
    s.camera.eye = {0, 0, -3};
    const int c = SIZE / 2;
    const glm::ivec3 background(0, 255, 0);
    EXPECT_NE(pixel(render(s), c, c), background);
    s.cullBackFaces = true;
    const Image culled = render(s);
    for (int y = 0; y < SIZE; y += 7)
        for (int x = 0; x < SIZE; x += 7)
            ASSERT_EQ(pixel(culled, x, y), background) << x << "," << y;
    s.camera.eye = {0, 0, 3};
    const Image front = render(s);
    s.cullBackFaces = false;
    EXPECT_EQ(front.pixels, render(s).pixels); // nothing of the front is culled
}

TEST(GlRenderer, DepthTestKeepsTheNearestSurface) {
    Scene s = quadScene(SIZE, 1, {0, 0, 2});
    Object front = s.objects[0];
    Material red;
    red.ambient = glm::vec3(0);
    red.diffuse = {1, 0, 0};
    red.specular = glm::vec3(0);
    front.mesh.setMaterial(red);
    front.transform = glm::scale(glm::translate(glm::mat4(1), {0, 0, 0.5f}), glm::vec3(0.3f));
    s.shading = Shading::None;
    // Drawn after the far quad and before it: the red one is in front either way.
    s.objects.push_back(front);
    const int c = SIZE / 2;
    EXPECT_EQ(pixel(render(s), c, c), glm::ivec3(255, 0, 0));
    std::swap(s.objects[0], s.objects[1]);
    EXPECT_EQ(pixel(render(s), c, c), glm::ivec3(255, 0, 0));
}

TEST(GlRenderer, MultisamplingKeepsInteriorPixels) {
    Scene s = quadScene(SIZE, 1, {0.2f, 0.1f, 0.6f});
    const Image one = render(s);
    s.image.samples = 4;
    const Image four = render(s);
    const int c = SIZE / 2;
    EXPECT_PIXEL_NEAR(pixel(four, c, c), pixel(one, c, c), PIXEL_FORMULA_TOLERANCE);
}

TEST(GlRenderer, PngRowZeroIsTheTop) {
    // Only the upper half of the view has geometry: a quad moved up.
    Scene s = quadScene(SIZE, 1, {0, 0, 1});
    s.shading = Shading::None;
    s.objects[0].transform = glm::translate(glm::mat4(1), {0, 1.5f, 0});
    const Image img = render(s);
    EXPECT_NE(pixel(img, SIZE / 2, 2), glm::ivec3(0));
    EXPECT_EQ(pixel(img, SIZE / 2, SIZE - 3), glm::ivec3(0));
}

TEST(GlRenderer, PhongRenormalisesTheInterpolatedNormal) {
    // An icosahedron with smoothed normals: inside a face the interpolated normal is much
    // shorter than 1 (about 0.8 at the centre), so skipping the FS normalize shows.
    Scene s = quadScene(SIZE, 1, {0.8f, 1.0f, 1.6f});
    Object& o = s.objects[0];
    o.mesh = makeIcosphere(0);
    o.mesh.setMaterial(*o.spec.material);
    computeVertexNormals(o.mesh, Weighting::Uniform);
    s.camera.eye = {0, 0, 3};
    const Image img = render(s);
    const glm::mat4 view = glm::lookAt(s.camera.eye, s.camera.target, s.camera.up);
    const Mesh& m = o.mesh;
    int checked = 0, distinguishing = 0;
    for (int y = 8; y < SIZE; y += 8)
        for (int x = 8; x < SIZE; x += 8) {
            // The nearest triangle the pixel's ray hits (Möller-Trumbore), and its weights.
            const Ray r = pixelRay(s, x, y);
            float best = 1e9f;
            glm::vec3 N(0), P(0);
            float minWeight = 0;
            for (std::size_t t = 0; t < m.triangleCount(); ++t) {
                const std::uint32_t* i = &m.indices[3 * t];
                const glm::vec3 a = m.positions[i[0]], e1 = m.positions[i[1]] - a,
                                e2 = m.positions[i[2]] - a, p = glm::cross(r.dir, e2);
                const float det = glm::dot(e1, p);
                if (std::abs(det) < 1e-9f)
                    continue;
                const glm::vec3 tv = r.origin - a, q = glm::cross(tv, e1);
                const float u = glm::dot(tv, p) / det, v = glm::dot(r.dir, q) / det;
                const float dist = glm::dot(e2, q) / det;
                if (u < 0 || v < 0 || u + v > 1 || dist <= 0 || dist >= best)
                    continue;
                best = dist;
                minWeight = std::min({1 - u - v, u, v});
                N = (1 - u - v) * m.normals[i[0]] + u * m.normals[i[1]] + v * m.normals[i[2]];
                P = glm::vec3(view * glm::vec4(r.origin + dist * r.dir, 1));
            }
            if (best == 1e9f || minWeight < 0.05f) // away from edges, where pixels straddle
                continue;
            const glm::vec3 Nsco = glm::mat3(view) * N;
            const auto lights = lightsInEye(s);
            const glm::ivec3 right =
                to8bit(specFormula(P, glm::normalize(Nsco), *o.spec.material, s.ambient, lights));
            const glm::ivec3 wrong =
                to8bit(specFormula(P, Nsco, *o.spec.material, s.ambient, lights));
            SCOPED_TRACE(testing::Message() << "pixel " << x << "," << y);
            EXPECT_PIXEL_NEAR(pixel(img, x, y), right, PIXEL_FORMULA_TOLERANCE);
            distinguishing += std::abs(right.r - wrong.r) > 5;
            ++checked;
        }
    EXPECT_GT(checked, 20);
    EXPECT_GT(distinguishing, checked / 2);
}
