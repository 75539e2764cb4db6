// `llum-student --serve` (llum/check/StudentServer.h): the student's program drawing in a child
// process, a scene sent and its image received. The image must be the one StudentProgram
// draws in this process, byte for byte; a loop or a crash in the child costs the caller at most
// the time limit.
#include "check/CheckTestUtil.h"
#include "llum/gl/Context.h"

#include "llum/check/StudentProgram.h"
#include "llum/check/StudentServer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <thread>

using namespace llum;
using namespace llum::check;

namespace {

ShaderPair casePair(const std::string& name) {
    return readShaderPair(test::caseDir(name) / "student.vert",
                          test::caseDir(name) / "student.frag");
}

// llum check's first probe, the scene the trial draws, at a size that is no square.
Scene probeScene() {
    Scene s = probeScenes(64).front().second;
    s.image.width = 96;
    s.image.height = 72;
    return s;
}

// A frame drawn while its process gets no CPU for `seconds` (stopped, as a loaded machine
// leaves it waiting), then continued.
void starve(int pid, double seconds) {
    ::kill(pid, SIGSTOP);
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    ::kill(pid, SIGCONT);
}

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

constexpr double FRAME = 2.0, SETUP = 10.0;

} // namespace

TEST(CheckServerGL, TheChildsImagesAreTheProgramsInThisProcessByteForByte) {
    const ShaderPair pair = casePair("phong");
    StudentServer server(pair, {});
    gl::HeadlessContext context;
    StudentProgram here(pair, CheckOptions{});
    Scene scene = probeScene();
    auto both = [&](std::uint64_t version, const char* what) {
        ASSERT_TRUE(server.send(scene, version)) << what;
        const std::optional<Image> child = server.receive(FRAME, SETUP);
        ASSERT_TRUE(child) << what << ": " << server.error();
        const Image mine = here.render(scene, version);
        EXPECT_EQ(child->width, mine.width) << what;
        EXPECT_EQ(child->height, mine.height) << what;
        EXPECT_TRUE(child->pixels == mine.pixels) << what;
        std::size_t lit = 0;
        for (int y = 0; y < mine.height; ++y)
            for (int x = 0; x < mine.width; ++x)
                lit += mine.at(x, y) != mine.at(0, 0);
        EXPECT_GT(lit, std::size_t(mine.width * mine.height / 10)) << what << ": nothing drawn";
    };
    both(1, "the first request, with its meshes");
    scene.lights[0].position = glm::vec3(-2.0f, 0.5f, 1.0f);
    scene.camera.eye = glm::vec3(1.0f, 1.0f, 2.5f);
    scene.objects[0].transform = glm::scale(glm::mat4(1.0f), glm::vec3(0.8f, 1.0f, 0.8f));
    both(1, "light, camera and transform moved, the meshes kept");
    scene.image.width = 50;
    scene.ambient = glm::vec3(0.4f, 0.1f, 0.1f);
    both(1, "another size and ambient");
    // New meshes under a new version: the child takes them.
    Object second = scene.objects[0];
    second.mesh.setMaterial(Material{});
    second.transform = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0.0f, -1.0f));
    scene.objects.push_back(second);
    both(2, "a second object");
    scene.objects.erase(scene.objects.begin());
    both(3, "the first object gone");
    both(0, "version 0: the meshes every time");
}

TEST(CheckServerGL, ALoopOnlyAFarLightTriggersCostsTheLimitAndNoMore) {
    StudentServer server(casePair("loop-at-light"), {});
    Scene scene = probeScene();
    ASSERT_TRUE(server.send(scene, 1));
    ASSERT_TRUE(server.receive(FRAME, SETUP)) << server.error(); // the probe's light: it draws
    scene.lights[0].position.x = 20.0f;
    const auto start = std::chrono::steady_clock::now();
    ASSERT_TRUE(server.send(scene, 1));
    EXPECT_FALSE(server.receive(1.0, SETUP));
    // Stopped by its CPU time (1 s of it), not by the clock's bound.
    EXPECT_LT(since(start), STUDENT_WALL_SECONDS);
    EXPECT_EQ(server.error(), "timed out: no image after 1 s of CPU time (an endless loop?)");
    // Gone for good: the next frame fails at once.
    EXPECT_FALSE(server.send(scene, 1));
    EXPECT_FALSE(server.receive(FRAME, SETUP));
}

TEST(CheckServerGL, ACrashOfTheChildIsReportedWithItsSignal) {
    // No shader crashes llvmpipe reliably: the child is killed as a crash would kill it, by
    // SIGILL (an illegal instruction, a JIT's bug), which AddressSanitizer leaves alone (it
    // catches SIGSEGV and SIGBUS and exits 1 with its own report: the CI's ASan tier).
    StudentServer server(casePair("phong"), {});
    Scene scene = probeScene();
    ASSERT_TRUE(server.send(scene, 1));
    ASSERT_TRUE(server.receive(FRAME, SETUP)) << server.error();
    ASSERT_EQ(::kill(server.pid(), SIGILL), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const auto start = std::chrono::steady_clock::now();
    server.send(scene, 1); // false already when the write finds the pipe closed
    EXPECT_FALSE(server.receive(FRAME, SETUP));
    EXPECT_LT(since(start), 1.0);
    EXPECT_EQ(server.error(), "the driver crashed (signal 4)");
}

TEST(CheckServerGL, APairThatDoesNotBuildSaysWhyAtTheFirstFrame) {
    StudentServer server(casePair("link-error"), {});
    ASSERT_TRUE(server.send(probeScene(), 1));
    EXPECT_FALSE(server.receive(FRAME, SETUP));
    EXPECT_NE(server.error().find("link"), std::string::npos) << server.error();
}

// The frame's limit is the CPU time the program computes, not the clock's: a process left
// waiting 3 s (a loaded machine) still gives its frame within FRAME (2 s of CPU time), the same
// image as when it was not.
TEST(CheckServerGL, AFrameThatWaitsForTheCpuIsNotTimedOut) {
    StudentServer server(casePair("phong"), {});
    const Scene scene = probeScene();
    ASSERT_TRUE(server.send(scene, 1));
    const std::optional<Image> first = server.receive(FRAME, SETUP);
    ASSERT_TRUE(first) << server.error();
    ASSERT_TRUE(server.send(scene, 1));
    std::thread starving(starve, server.pid(), 3.0);
    const auto start = std::chrono::steady_clock::now();
    const std::optional<Image> waited = server.receive(FRAME, SETUP);
    starving.join();
    ASSERT_TRUE(waited) << server.error();
    EXPECT_GE(since(start), 3.0); // it could not answer before it was continued
    EXPECT_TRUE(waited->pixels == first->pixels);
}

// A process that computes nothing and never answers is stopped by the clock's bound.
TEST(CheckServerGL, AProcessThatNeverAnswersIsStoppedByTheClock) {
    StudentServer server(casePair("phong"), {});
    const Scene scene = probeScene();
    ASSERT_TRUE(server.send(scene, 1));
    ASSERT_TRUE(server.receive(FRAME, SETUP)) << server.error();
    ::kill(server.pid(), SIGSTOP); // never continued: the kill ends it
    const auto start = std::chrono::steady_clock::now();
    ASSERT_TRUE(server.send(scene, 1));
    EXPECT_FALSE(server.receive(FRAME, SETUP, 3.0));
    EXPECT_GE(since(start), 3.0);
    EXPECT_EQ(server.error(), "timed out: no image after 3 s (the program draws nothing)");
}
