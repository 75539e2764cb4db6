// The CPU renderer's stages, on cases worked out by hand.
#include "soft/Pipeline.h"

#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"
#include "llum/soft/SoftRenderer.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace llum;
using namespace llum::soft;

namespace {

constexpr int W = 8, H = 8;

// A vertex at window position (x, y) (GL rows, y up) with clip w = `w`.
ClipVertex at(float x, float y, float w = 1.0f, float z = 0.0f) {
    return {glm::vec4((2.0f * x / W - 1.0f) * w, (2.0f * y / H - 1.0f) * w, z * w, w),
            glm::vec3(0.0f)};
}

std::set<std::pair<int, int>> covered(const SetupTriangle& t) {
    std::set<std::pair<int, int>> s;
    rasterise(t, 0, H, [&](int x, int y, const auto&) { s.insert({x, y}); });
    return s;
}

SetupTriangle setup(ClipVertex a, ClipVertex b, ClipVertex c, int w = W, int h = H) {
    SetupTriangle t;
    EXPECT_TRUE(setupTriangle(a, b, c, w, h, t));
    return t;
}

} // namespace

TEST(SoftRasteriser, CoversThePixelCentresInsideTheTriangle) {
    // (0,0) (4,0) (0,4): centres (i + 0.5, j + 0.5) with i + j + 1 < 4 are inside; those with
    // i + j = 3 lie on the hypotenuse, a right-hand edge (the interior is to its lower left),
    // so they are not drawn: 6 pixels.
    const auto s = covered(setup(at(0, 0), at(4, 0), at(0, 4)));
    const std::set<std::pair<int, int>> expected = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {0, 2}};
    EXPECT_EQ(s, expected);
    // The same triangle given clockwise is the same set of pixels, back-facing.
    const SetupTriangle cw = setup(at(0, 0), at(0, 4), at(4, 0));
    EXPECT_EQ(covered(cw), expected);
    EXPECT_FALSE(cw.front);
    EXPECT_TRUE(setup(at(0, 0), at(4, 0), at(0, 4)).front);
}

TEST(SoftRasteriser, TopLeftRuleOnASquareWhoseEdgesRunThroughPixelCentres) {
    // The square with corners on the centres of pixels (0,0) and (4,4), split on its diagonal
    // (which runs through the centres (k, k)). Its left and low-y edges are "top-left" in the
    // rasteriser's rows, its right and high-y ones are not: pixels 0..3 x 0..3, each once.
    const SetupTriangle a = setup(at(0.5f, 0.5f), at(4.5f, 0.5f), at(4.5f, 4.5f));
    const SetupTriangle b = setup(at(0.5f, 0.5f), at(4.5f, 4.5f), at(0.5f, 4.5f));
    const auto sa = covered(a), sb = covered(b);
    std::set<std::pair<int, int>> all = sa;
    for (const auto& p : sb)
        EXPECT_TRUE(all.insert(p).second) << "pixel " << p.first << "," << p.second << " twice";
    std::set<std::pair<int, int>> expected;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            expected.insert({x, y});
    EXPECT_EQ(all, expected);
    // The diagonal is a left edge of `a` (its interior is at higher x), a right edge of `b`:
    // its centres (k, k) go to `a`.
    for (int k = 0; k < 4; ++k)
        EXPECT_TRUE(sa.count({k, k})) << k;
}

TEST(SoftRasteriser, ASharedEdgeNeverDrawsAPixelTwiceOrDropsOne) {
    // A jittered grid on the half-pixel lattice: many pixel centres lie exactly on edges and
    // vertices. Every pixel inside the grid is drawn exactly once.
    constexpr int N = 6, SIZE = 64;
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> jitter(-3, 3);
    glm::vec2 p[N + 1][N + 1];
    for (int j = 0; j <= N; ++j)
        for (int i = 0; i <= N; ++i) {
            const bool border = i == 0 || j == 0 || i == N || j == N;
            p[j][i] = glm::vec2(4 + 9 * i, 4 + 9 * j) +
                      (border ? glm::vec2(0) : 0.5f * glm::vec2(jitter(rng), jitter(rng)));
        }
    auto v = [&](glm::vec2 q) {
        return ClipVertex{glm::vec4(2 * q.x / SIZE - 1, 2 * q.y / SIZE - 1, 0, 1), glm::vec3(0)};
    };
    std::vector<int> count(SIZE * SIZE, 0);
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            const glm::vec2 a = p[j][i], b = p[j][i + 1], c = p[j + 1][i + 1], d = p[j + 1][i];
            // Alternate the diagonal and the winding, so both orientations share edges.
            const bool alt = (i + j) % 2;
            const glm::vec2 tris[2][3] = {{a, b, alt ? d : c}, {alt ? b : a, c, d}};
            for (const auto& t : tris) {
                SetupTriangle s;
                const bool ccw = (i % 3) != 0;
                if (!(ccw ? setupTriangle(v(t[0]), v(t[1]), v(t[2]), SIZE, SIZE, s)
                          : setupTriangle(v(t[0]), v(t[2]), v(t[1]), SIZE, SIZE, s)))
                    continue;
                rasterise(s, 0, SIZE, [&](int x, int y, const auto&) { ++count[y * SIZE + x]; });
            }
        }
    // The grid's outline is the square [4, 58]^2: centres 4.5 .. 57.5 are inside.
    for (int y = 0; y < SIZE; ++y)
        for (int x = 0; x < SIZE; ++x) {
            const bool inside = x >= 4 && x < 58 && y >= 4 && y < 58;
            ASSERT_EQ(count[y * SIZE + x], inside ? 1 : 0) << "pixel " << x << "," << y;
        }
}

TEST(SoftRasteriser, VerticesSnapToOneTwoHundredFiftySixthOfAPixel) {
    // 1/1024 pixel to the right of a centre snaps back onto it: on the left edge, drawn.
    const SetupTriangle t = setup(at(2.5f + 1.0f / 1024, 0.1f), at(6, 4), at(2.5f, 7.9f));
    EXPECT_EQ(t.fx[0], 2 * FIXED_ONE);
    EXPECT_TRUE(covered(t).count({2, 4}));
}

TEST(SoftRasteriser, PerspectiveCorrectWeightsDifferFromScreenSpaceOnes) {
    // Window (2,2), (6,2), (2,6) with clip w = 1, 3, 1. At the centre (4.5, 2.5) of pixel
    // (4, 2) the window-space weights are (0.25, 0.625, 0.125) (the lecture's C_a, C_b, C_s);
    // with perspective, (0.25/1, 0.625/3, 0.125/1) normalised = (3/7, 5/14, 3/14).
    const SetupTriangle t = setup(at(2, 2, 1), at(6, 2, 3), at(2, 6, 1));
    const Weights p = weightsAt(t, 4, 2, Interpolation::PerspectiveCorrect);
    EXPECT_NEAR(p.screen[0], 0.25f, 1e-6f);
    EXPECT_NEAR(p.screen[1], 0.625f, 1e-6f);
    EXPECT_NEAR(p.screen[2], 0.125f, 1e-6f);
    EXPECT_NEAR(p.perspective[0], 3.0f / 7.0f, 1e-6f);
    EXPECT_NEAR(p.perspective[1], 5.0f / 14.0f, 1e-6f);
    EXPECT_NEAR(p.perspective[2], 3.0f / 14.0f, 1e-6f);
    const Weights a = weightsAt(t, 4, 2, Interpolation::Affine);
    EXPECT_EQ(a.perspective, a.screen);
}

TEST(SoftRasteriser, NearPlaneClippingCutsATriangleIntoAQuad) {
    // v0 is behind the near plane (z < -w): the edges v0v1 and v2v0 cross z = -w half-way.
    const ClipPolygon p = clipTriangle(
        {glm::vec4(0, 0, -3, 1), glm::vec4(1, 0, 1, 3), glm::vec4(0, 1, 1, 3)}, 100.0f);
    ASSERT_EQ(p.count, 4);
    for (int i = 0; i < p.count; ++i) {
        EXPECT_GE(p.v[i].clip.z + p.v[i].clip.w, -1e-6f) << i;
        EXPECT_NEAR(p.v[i].bary.x + p.v[i].bary.y + p.v[i].bary.z, 1.0f, 1e-6f);
    }
    // v0v1: d = z + w goes -2 -> 4, so t = 1/3: (2/3, 1/3, 0); then v1, v2; then v2v0: 4 -> -2,
    // t = 2/3 from v2: (2/3, 0, 1/3).
    EXPECT_NEAR(p.v[0].bary.x, 2.0f / 3.0f, 1e-6f);
    EXPECT_NEAR(p.v[0].bary.y, 1.0f / 3.0f, 1e-6f);
    EXPECT_EQ(p.v[1].bary, glm::vec3(0, 1, 0));
    EXPECT_EQ(p.v[2].bary, glm::vec3(0, 0, 1));
    EXPECT_NEAR(p.v[3].bary.x, 2.0f / 3.0f, 1e-6f);
    EXPECT_NEAR(p.v[3].bary.z, 1.0f / 3.0f, 1e-6f);
    // Wholly behind: nothing left. Wholly inside: untouched.
    EXPECT_EQ(clipTriangle({glm::vec4(0, 0, -3, 1), glm::vec4(1, 0, -3, 1), glm::vec4(0, 1, -2, 1)},
                           100.0f)
                  .count,
              0);
    EXPECT_EQ(
        clipTriangle({glm::vec4(0, 0, 0, 1), glm::vec4(1, 0, 0, 1), glm::vec4(0, 1, 0, 1)}, 100.0f)
            .count,
        3);
}

namespace {

Scene twoQuads(float zFirst, float zSecond) {
    Scene s;
    s.camera.eye = {0, 0, 3};
    s.image.width = s.image.height = 32;
    s.shading = Shading::None;
    for (float z : {zFirst, zSecond}) {
        Object o;
        o.mesh = makeQuad(1);
        computeVertexNormals(o.mesh, Weighting::Uniform);
        Material m;
        m.diffuse = z == zFirst ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
        o.mesh.setMaterial(m);
        o.transform[3] = glm::vec4(0, 0, z, 1);
        s.objects.push_back(std::move(o));
    }
    return s;
}

} // namespace

TEST(SoftRenderer, DepthTestKeepsTheNearestWhateverTheOrderAndTheFirstOnATie) {
    const SoftRenderer r;
    const glm::u8vec4 red(255, 0, 0, 255), blue(0, 0, 255, 255);
    EXPECT_EQ(r.render(twoQuads(0.5f, 0.0f)).at(16, 16), red);  // red nearer, drawn first
    EXPECT_EQ(r.render(twoQuads(0.0f, 0.5f)).at(16, 16), blue); // blue nearer, drawn second
    EXPECT_EQ(r.render(twoQuads(0.0f, 0.0f)).at(16, 16), red);  // GL_LESS: a tie keeps the first
    EXPECT_EQ(r.render(twoQuads(0.0f, 0.0f)).at(0, 0), glm::u8vec4(0, 0, 0, 255)); // background
}

TEST(SoftRenderer, ThreadCountDoesNotChangeTheImage) {
    Scene s = twoQuads(0.3f, -0.2f);
    s.shading = Shading::Phong;
    s.lights.push_back(Light{});
    s.image.width = 97;
    s.image.height = 75;
    RenderOptions one, four;
    one.threads = 1;
    four.threads = 4;
    EXPECT_EQ(SoftRenderer().render(s, one).pixels, SoftRenderer().render(s, four).pixels);
}

TEST(SoftRenderer, AffineAndPerspectiveAgreeFaceOnAndDifferOnASlantedQuad) {
    Scene s = twoQuads(0.0f, -50.0f); // the second quad far behind, hidden
    s.shading = Shading::Gouraud;
    s.lights.push_back(Light{});
    s.lights[0].position = {0.8f, 0.8f, 0.3f};
    RenderOptions affine;
    affine.interpolation = Interpolation::Affine;
    const SoftRenderer r;
    EXPECT_EQ(r.render(s).pixels, r.render(s, affine).pixels); // every w equal: same weights
    s.objects[0].transform = glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0.5f, -0.866f, 0),
                                       glm::vec4(0, 0.866f, 0.5f, 0), glm::vec4(0, 0, 0, 1));
    const Image a = r.render(s, affine), p = r.render(s);
    int differ = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        differ += std::abs(int(a.pixels[i]) - int(p.pixels[i])) > 2;
    EXPECT_GT(differ, 20);
}
