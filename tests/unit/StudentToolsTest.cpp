// The student's side of the viewer without a window (llum_check's StudentTools): the lights
// the student's program gets and the arguments its trace and watch take.
#include "llum/check/StudentTools.h"

#include "llum/scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <chrono>
#include <filesystem>
#include <thread>

using namespace llum;
using namespace llum::check;

// A model alone is lit from the eye: the student's program gets that light where it is in
// the world under the camera (llum check's binding takes a light position as a world one).
TEST(StudentTools, AnEyeLightReachesTheStudentAsTheWorldLightItIs) {
    Scene scene = defaultScene();
    scene.camera.eye = {1.0f, 2.0f, 3.0f};
    scene.camera.target = {0.0f, 0.5f, 0.0f};
    Light eye;
    eye.space = Space::Eye;
    eye.position = {0.0f, 0.0f, 0.0f};
    eye.direction = {0.0f, 0.0f, -1.0f};
    Light world;
    world.space = Space::World;
    world.position = {4.0f, 5.0f, 6.0f};
    scene.lights = {eye, world};
    const std::vector<Light> l = studentLights(scene);
    ASSERT_EQ(l.size(), 2u);
    EXPECT_EQ(l[0].space, Space::World);
    EXPECT_LT(glm::length(l[0].position - scene.camera.eye), 1e-5f);
    const glm::vec3 forward = glm::normalize(scene.camera.target - scene.camera.eye);
    EXPECT_LT(glm::length(l[0].direction - forward), 1e-5f);
    EXPECT_EQ(l[1].position, world.position);
    // The light's own view-space position is what it was: view * world = the eye's origin.
    const glm::vec4 back = scene.camera.view() * glm::vec4(l[0].position, 1.0f);
    EXPECT_LT(glm::length(glm::vec3(back)), 1e-5f);
}

TEST(StudentTools, OnlyTheSetArgumentsGoToExplainAndRender) {
    bool names = false;
    EXPECT_EQ(
        traceArguments({"--names", "m.json", "--set", "modeLlum=0", "--set", "k=1,2"}, &names),
        (std::vector<std::string>{"--set", "modeLlum=0", "--set", "k=1,2"}));
    EXPECT_TRUE(names);
}

namespace {

std::filesystem::path toolsDir(const std::string& name) {
    const std::filesystem::path d =
        std::filesystem::path(LLUM_TEST_OUT_DIR) / "StudentToolsTest" / name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

ChildCommand::State pollUntilDone(ChildCommand& c) {
    while (c.poll() == ChildCommand::State::Running)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return c.state();
}

} // namespace

// A command's stdout once it is done, its stderr's last line when it fails, and a loop killed
// once it has burnt its CPU time (the trace of a pixel where the student's shader loops).
TEST(StudentTools, AChildCommandIsDoneFailedOrTimedOut) {
    const std::filesystem::path dir = toolsDir("child");
    ChildCommand ok({"/bin/sh", "-c", "echo one; echo two"}, dir, "ok", 10.0, 60.0);
    ASSERT_EQ(pollUntilDone(ok), ChildCommand::State::Done);
    EXPECT_EQ(ok.output(), "one\ntwo\n");
    ChildCommand bad({"/bin/sh", "-c", "echo first >&2; echo the last line >&2; exit 3"}, dir,
                     "bad", 10.0, 60.0);
    ASSERT_EQ(pollUntilDone(bad), ChildCommand::State::Failed);
    EXPECT_EQ(bad.error(), "the last line");
    ChildCommand quiet({"/bin/sh", "-c", "exit 4"}, dir, "quiet", 10.0, 60.0);
    ASSERT_EQ(pollUntilDone(quiet), ChildCommand::State::Failed);
    EXPECT_EQ(quiet.error(), "exit status 4");
    ChildCommand loop({"/bin/sh", "-c", "while :; do :; done"}, dir, "loop", 0.2, 60.0);
    ASSERT_EQ(pollUntilDone(loop), ChildCommand::State::TimedOut);
    EXPECT_GT(loop.cpuSeconds(), 0.2);
    ChildCommand sleeper({"/bin/sh", "-c", "sleep 30"}, dir, "sleeper", 10.0, 0.3);
    ASSERT_EQ(pollUntilDone(sleeper), ChildCommand::State::TimedOut);
    EXPECT_GE(sleeper.seconds(), 0.3);
}

// While it lives the scene is the view's as the student's program gets it; then as it was.
TEST(StudentTools, AStudentViewIsTheViewsSceneWhileItLives) {
    Scene scene = defaultScene();
    scene.image.width = 640;
    scene.image.height = 480;
    scene.shading = Shading::Phong;
    Light eye;
    eye.space = Space::Eye;
    eye.position = {0.0f, 0.0f, 0.0f};
    scene.lights = {eye};
    {
        const StudentView view(scene, 320, 0, Shading::Gouraud);
        EXPECT_EQ(scene.image.width, 320);
        EXPECT_EQ(scene.image.height, 1); // at least a pixel
        EXPECT_EQ(scene.shading, Shading::Gouraud);
        ASSERT_EQ(scene.lights.size(), 1u);
        EXPECT_EQ(scene.lights[0].space, Space::World);
        EXPECT_LT(glm::length(scene.lights[0].position - scene.camera.eye), 1e-5f);
    }
    EXPECT_EQ(scene.image.width, 640);
    EXPECT_EQ(scene.image.height, 480);
    EXPECT_EQ(scene.shading, Shading::Phong);
    EXPECT_EQ(scene.lights[0].space, Space::Eye);
    EXPECT_EQ(scene.lights[0].position, glm::vec3(0.0f));
}
