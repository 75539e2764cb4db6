// llum_lab's camera moves and light drag (llum/lab/CameraMoves.h), shared by the viewer and
// the page: no OpenGL, so both front ends' interaction is tested here at once.
#include "llum/lab/CameraMoves.h"

#include "llum/scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

using namespace llum;
namespace camera = llum::lab::camera;

TEST(LabCamera, OrbitKeepsTheDistanceAndZoomChangesIt) {
    Camera c;
    c.eye = {0, 0, 5};
    camera::orbit(c, 90.0f, 0.0f);
    EXPECT_NEAR(glm::distance(c.eye, c.target), 5.0f, 1e-4f);
    EXPECT_NEAR(c.eye.x, -5.0f, 1e-4f); // dragging right turns the scene right: the eye goes left
    camera::orbit(c, 0.0f, 300.0f);     // clamped short of the pole
    EXPECT_LT(glm::dot(glm::normalize(c.eye - c.target), c.up), 1.0f);
    camera::zoom(c, 2.0f);
    EXPECT_NEAR(glm::distance(c.eye, c.target), 2.5f, 1e-4f);
}

TEST(LabCamera, PanMovesEyeAndTargetTogether) {
    Camera c;
    camera::pan(c, 100.0f, 0.0f, 100);
    EXPECT_LT(c.target.x, 0.0f); // the scene follows the cursor to the right
    EXPECT_NEAR(c.eye.x, c.target.x, 1e-6f);
    // The point under the cursor stays under it: a pan of the whole view height moves by
    // the visible height at the target's depth.
    EXPECT_NEAR(-c.target.x, 2.0f * 3.0f * std::tan(glm::radians(30.0f)), 1e-4f);
}

TEST(LabCamera, FrameFitsTheSceneAndProjectUnprojectAgree) {
    Scene s = defaultScene();
    camera::frame(s.camera, s);
    const glm::vec3 p = camera::project(s.camera, s.camera.target, 200, 100);
    EXPECT_NEAR(p.x, 100.0f, 1e-3f);
    EXPECT_NEAR(p.y, 50.0f, 1e-3f);
    const glm::vec3 back = camera::unproject(s.camera, p, 200, 100);
    EXPECT_NEAR(glm::distance(back, s.camera.target), 0.0f, 1e-3f);
    camera::setProjection(s.camera, Projection::Orthographic);
    EXPECT_GT(s.camera.height, 0.0f);
}

TEST(LabCamera, FrameIsTheLibrarysFramingAndSurvivesAHugeScene) {
    Scene s = defaultScene();
    Camera expected = s.camera;
    camera::frame(s.camera, s);
    std::vector<PlacedMesh> meshes;
    for (const Object& o : s.objects)
        meshes.push_back({&o.mesh, o.transform});
    frameSphere(expected, *boundingSphere(meshes));
    EXPECT_EQ(s.camera.eye, expected.eye);
    EXPECT_EQ(s.camera.target, expected.target);
    EXPECT_EQ(s.camera.near, expected.near);
    EXPECT_EQ(s.camera.far, expected.far);

    // Coordinates near FLT_MAX: (lo + hi) / 2 and float squared distances would overflow.
    Scene huge;
    Object o;
    o.mesh.positions = {{2e38f, 0, 0}, {3e38f, 0, 0}, {3e38f, 1e38f, 0}};
    o.mesh.indices = {0, 1, 2};
    huge.objects.push_back(o);
    camera::frame(huge.camera, huge);
    EXPECT_FLOAT_EQ(huge.camera.target.x, 2.5e38f);
    EXPECT_FLOAT_EQ(huge.camera.target.y, 0.5e38f);
    EXPECT_TRUE(std::isfinite(huge.camera.eye.z));
    // An empty scene leaves the camera as it is.
    Scene none;
    const glm::vec3 eye = none.camera.eye;
    camera::frame(none.camera, none);
    EXPECT_EQ(none.camera.eye, eye);
}

TEST(LabCamera, ADraggedPointFollowsTheCursorAtItsOwnDepth) {
    // Camera at (0, 0, 5) looking at the origin, fovy 60, a 200 x 100 view: at the depth of
    // z = 0 (distance 5) the view is 2 * 5 * tan(30) high, so 100 pixels are that much.
    Camera c;
    c.eye = {0, 0, 5};
    const float perPixel = 2.0f * 5.0f * std::tan(glm::radians(30.0f)) / 100.0f;
    const glm::vec3 p{0.5f, -0.25f, 0.0f};
    const glm::vec3 before = camera::project(c, p, 200, 100);
    const std::optional<glm::vec3> q =
        camera::dragPoint(c, p, {120, 40}, {150, 30}, 200, 100); // 30 right, 10 up
    ASSERT_TRUE(q.has_value());
    EXPECT_NEAR(q->x, 0.5f + 30.0f * perPixel, 1e-4f);
    EXPECT_NEAR(q->y, -0.25f + 10.0f * perPixel, 1e-4f);
    EXPECT_NEAR(q->z, 0.0f, 1e-4f); // in the plane parallel to the screen
    const glm::vec3 after = camera::project(c, *q, 200, 100);
    EXPECT_NEAR(after.x - before.x, 30.0f, 1e-2f);
    EXPECT_NEAR(after.y - before.y, -10.0f, 1e-2f);
    EXPECT_NEAR(after.z, before.z, 1e-6f);
    // Behind the eye: no place on the screen to drag it from.
    EXPECT_FALSE(camera::dragPoint(c, {0, 0, 6}, {0, 0}, {10, 10}, 200, 100).has_value());
}

TEST(LabCamera, ALightInEyeSpaceIsPlacedInItsOwnSpace) {
    // The eye at (0, 0, 5): the world point (1, 2, 0) is (1, 2, -5) in SCO.
    Camera c;
    c.eye = {0, 0, 5};
    Light eye;
    eye.space = Space::Eye;
    camera::placeLight(c, eye, {1, 2, 0});
    EXPECT_NEAR(eye.position.x, 1.0f, 1e-5f);
    EXPECT_NEAR(eye.position.y, 2.0f, 1e-5f);
    EXPECT_NEAR(eye.position.z, -5.0f, 1e-5f);
    const glm::vec3 back = camera::lightWorldPosition(c, eye);
    EXPECT_NEAR(glm::distance(back, glm::vec3(1, 2, 0)), 0.0f, 1e-5f);
    Light world;
    camera::placeLight(c, world, {1, 2, 0});
    EXPECT_EQ(world.position, glm::vec3(1, 2, 0));
    EXPECT_EQ(camera::lightWorldPosition(c, world), glm::vec3(1, 2, 0));
}
