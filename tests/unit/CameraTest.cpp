#include "llum/core/Camera.h"
#include "llum/scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace llum;

namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

glm::vec3 transformPoint(const glm::mat4& m, const glm::vec3& p) {
    const glm::vec4 q = m * glm::vec4(p, 1.0f);
    return glm::vec3(q) / q.w;
}

} // namespace

TEST(Camera, ViewPutsTheEyeAtTheOriginLookingDownMinusZ) {
    Camera c; // eye (0,0,3), target origin, up +Y
    const glm::mat4 view = c.view();
    expectNear(transformPoint(view, {0, 0, 0}), {0, 0, -3});
    expectNear(transformPoint(view, {0, 0, 3}), {0, 0, 0});
    expectNear(transformPoint(view, {1, 2, 0}), {1, 2, -3});
}

TEST(Camera, ViewFromTheSideRotatesTheWorld) {
    Camera c;
    c.eye = {3, 0, 0}; // looking down -X: world +X is towards the observer, world -Z is right
    const glm::mat4 view = c.view();
    expectNear(transformPoint(view, {0, 0, 0}), {0, 0, -3});
    expectNear(transformPoint(view, {0, 0, -1}), {1, 0, -3});
    expectNear(transformPoint(view, {0, 1, 0}), {0, 1, -3});
}

TEST(Camera, PerspectiveMapsTheFrustumEdgesToNdc) {
    Camera c;
    c.fovy = 90.0f;
    c.near = 1.0f;
    c.far = 10.0f;
    const glm::mat4 proj = c.proj(2.0f);
    // tan(45°) = 1: at depth d the view is y in [-d, d] and x in [-2d, 2d].
    expectNear(transformPoint(proj, {0, 5, -5}), {0, 1, transformPoint(proj, {0, 0, -5}).z});
    EXPECT_NEAR(transformPoint(proj, {10, 0, -5}).x, 1.0f, 1e-5f);
    EXPECT_NEAR(transformPoint(proj, {0, 0, -1}).z, -1.0f, 1e-5f); // near plane
    EXPECT_NEAR(transformPoint(proj, {0, 0, -10}).z, 1.0f, 1e-4f); // far plane
}

TEST(Camera, PerspectiveFovyIsInDegrees) {
    Camera c;
    c.fovy = 60.0f;
    const glm::mat4 proj = c.proj(1.0f);
    const float y = std::tan(glm::radians(30.0f)) * 4.0f; // the top edge at depth 4
    EXPECT_NEAR(transformPoint(proj, {0, y, -4}).y, 1.0f, 1e-5f);
}

TEST(Camera, OrthographicHeightIsTheViewVolumeHeight) {
    Camera c;
    c.projection = Projection::Orthographic;
    c.height = 4.0f;
    c.near = 0.5f;
    c.far = 20.0f;
    const glm::mat4 proj = c.proj(1.5f);
    EXPECT_NEAR(transformPoint(proj, {0, 2, -3}).y, 1.0f, 1e-6f);
    EXPECT_NEAR(transformPoint(proj, {0, -2, -7}).y, -1.0f, 1e-6f);
    EXPECT_NEAR(transformPoint(proj, {3, 0, -3}).x, 1.0f, 1e-6f); // width = 4 * 1.5
    EXPECT_NEAR(transformPoint(proj, {-3, 0, -3}).x, -1.0f, 1e-6f);
    EXPECT_NEAR(transformPoint(proj, {0, 0, -0.5f}).z, -1.0f, 1e-6f);
    EXPECT_NEAR(transformPoint(proj, {0, 0, -20}).z, 1.0f, 1e-5f);
}

TEST(Camera, NormalMatrixOfANonUniformScale) {
    const glm::mat4 tg = glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1));
    const glm::mat3 nm = normalMatrix(glm::mat4(1.0f), tg);
    const glm::vec3 n = nm * (glm::vec3(1, 1, 0) / std::sqrt(2.0f));
    // Proportional to (0.5, 1, 0), not to the scaled (2, 1, 0).
    expectNear(glm::normalize(n), glm::normalize(glm::vec3(0.5f, 1.0f, 0.0f)));
    // It stays perpendicular to the scaled surface: the tangent (1,-1,0) becomes (2,-1,0).
    EXPECT_NEAR(glm::dot(n, glm::vec3(tg * glm::vec4(1, -1, 0, 0))), 0.0f, 1e-6f);
}

TEST(Camera, NormalMatrixIncludesTheView) {
    Camera c;
    c.eye = {3, 0, 0};
    const glm::mat3 nm = normalMatrix(c.view(), glm::mat4(1.0f));
    // A surface facing the observer (+X in the world) faces +Z in SCO.
    expectNear(glm::normalize(nm * glm::vec3(1, 0, 0)), {0, 0, 1});
}

TEST(SceneForModel, FramesTheBoundingSphere) {
    const std::filesystem::path dir = std::filesystem::path(LLUM_TEST_OUT_DIR) / "camera";
    std::filesystem::create_directories(dir);
    const std::filesystem::path obj = dir / "offcentre.obj";
    {
        std::ofstream out(obj);
        // A tetrahedron far from the origin, 6 units across.
        out << "v 10 4 -2\nv 16 4 -2\nv 13 9 -2\nv 13 5 3\n"
               "f 1 2 3\nf 1 4 2\nf 2 4 3\nf 3 4 1\n";
    }
    const Scene scene = sceneForModel(obj);
    ASSERT_EQ(scene.objects.size(), 1u);
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].space, Space::Eye);
    expectNear(scene.lights[0].position, {0, 0, 0});
    EXPECT_FALSE(scene.lights[0].directional);
    const Camera& cam = scene.camera;
    EXPECT_EQ(cam.projection, Projection::Perspective);
    EXPECT_FLOAT_EQ(cam.fovy, 60.0f);
    EXPECT_NEAR(cam.eye.x, cam.target.x, 1e-5f); // along +Z from the centre
    EXPECT_NEAR(cam.eye.y, cam.target.y, 1e-5f);
    EXPECT_GT(cam.eye.z, cam.target.z);
    EXPECT_GT(cam.near, 0.0f);
    EXPECT_GT(cam.far, cam.near);

    // TG takes the bounding sphere (centre: the box's middle (13, 6.5, 0.5); radius: the
    // farthest vertex) to the unit sphere at the origin.
    const glm::mat4& tg = scene.objects[0].transform;
    expectNear(transformPoint(tg, {13, 6.5f, 0.5f}), {0, 0, 0});
    const glm::mat4 pv = cam.proj(1.0f) * cam.view();
    const glm::vec3 centre = cam.target;
    float radius = 0.0f;
    std::vector<glm::vec3> points;
    for (const glm::vec3& p : scene.objects[0].mesh.positions) {
        points.push_back(transformPoint(tg, p));
        radius = std::max(radius, glm::distance(points.back(), centre));
    }
    EXPECT_NEAR(radius, 1.0f, 1e-5f);
    // Every vertex and the sphere's extreme points across the view are inside NDC, with room.
    for (const glm::vec3& d : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}) {
        points.push_back(centre + radius * d);
        points.push_back(centre - radius * d);
    }
    for (const glm::vec3& p : points) {
        const glm::vec3 ndc = transformPoint(pv, p);
        EXPECT_LT(std::abs(ndc.x), 1.0f) << p.x << " " << p.y << " " << p.z;
        EXPECT_LT(std::abs(ndc.y), 1.0f);
        EXPECT_GT(ndc.z, -1.0f);
        EXPECT_LT(ndc.z, 1.0f);
    }
    // The top of the sphere as the eye sees it (tangent to the view cone) is inside too, and
    // the framing is not loose: the sphere's silhouette fills most of the height.
    const float distance = glm::distance(cam.eye, centre);
    const float halfAngle = std::asin(radius / distance);
    EXPECT_LT(halfAngle, glm::radians(30.0f));
    EXPECT_GT(halfAngle, glm::radians(20.0f));
}

TEST(BoundingSphere, BoxCentreAndFarthestPointOverAllMeshesWithoutOverflow) {
    Mesh a, b;
    a.positions = {{0, 0, 0}, {2, 0, 0}};
    b.positions = {{0, 4, 0}};
    const glm::mat4 up = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0));
    const std::vector<PlacedMesh> both = {{&a, glm::mat4(1.0f)}, {&b, up}};
    const std::optional<BoundingSphere> s = boundingSphere(both);
    ASSERT_TRUE(s.has_value());
    expectNear(s->centre, {1, 2.5f, 0}); // the box (0..2, 0..5)
    EXPECT_NEAR(s->radius, std::sqrt(1.0f + 2.5f * 2.5f), 1e-6f);
    EXPECT_FALSE(boundingSphere({}).has_value());

    // Near FLT_MAX: the box's middle and the squared distances must not overflow.
    Mesh huge;
    huge.positions = {{3e38f, 0, 0}, {-3e38f, 0, 0}, {3e38f, 3e38f, 0}};
    const PlacedMesh h{&huge, glm::mat4(1.0f)};
    const BoundingSphere big = *boundingSphere({&h, 1});
    EXPECT_FLOAT_EQ(big.centre.y, 1.5e38f);
    EXPECT_TRUE(std::isfinite(big.radius));
    EXPECT_GT(big.radius, 3e38f);
}

TEST(FrameSphere, FitsTheSphereFromTheCurrentDirection) {
    Camera c;
    c.eye = {0, 0, -5};
    c.target = {0, 0, 0};
    c.fovy = 60.0f;
    frameSphere(c, {{1, 2, 3}, 2.0f});
    expectNear(c.target, {1, 2, 3});
    const float distance = 1.1f * 2.0f / std::sin(glm::radians(30.0f));
    expectNear(c.eye, {1, 2, 3 - distance});
    EXPECT_FLOAT_EQ(c.near, 0.5f * (distance - 2.0f));
    EXPECT_FLOAT_EQ(c.far, 2.0f * (distance + 2.0f));
    EXPECT_FLOAT_EQ(c.height, Camera{}.height); // perspective: the height is left alone
    c.projection = Projection::Orthographic;
    frameSphere(c, {{0, 0, 0}, 0.0f}); // no size: a unit sphere
    EXPECT_FLOAT_EQ(c.height, 2.2f);
}
