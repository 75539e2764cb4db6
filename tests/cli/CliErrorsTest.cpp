// SPEC §4 error rules, driven through the binary: one "llum: error:" line naming what and
// where, exit status 2 for usage and 1 for the rest, and no output file (an existing one is
// left as it was).
#include "cli/CliRun.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

using namespace llum::test;
namespace fs = std::filesystem;

namespace {

// Renders `scene` text; the command must fail with `status` and leave no output.
RunResult renderFails(const std::string& name, const std::string& scene, int status,
                      const std::vector<std::string>& parts) {
    const fs::path dir = freshDir(name);
    writeText(dir / "scene.json", scene);
    const RunResult r =
        runLlum({"render", (dir / "scene.json").string(), "-o", (dir / "out.png").string()});
    expectError(r, status, parts);
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string(), "scene.json") << "left behind: " << e.path();
    return r;
}

} // namespace

TEST(CliErrors, MissingSceneFile) {
    const fs::path dir = freshDir("missing");
    const RunResult r =
        runLlum({"render", (dir / "nothere.json").string(), "-o", (dir / "out.png").string()});
    expectError(r, 1, {"nothere.json"});
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(CliErrors, MalformedJsonGivesLineAndColumn) {
    // The missing comma is on line 3.
    renderFails("malformed", "{\n  \"camera\": {\n    \"eye\": [0, 0 3]\n  }\n}\n", 1,
                {"scene.json:3:"});
}

TEST(CliErrors, UnknownKeyIsNamed) {
    renderFails("unknown-key", "{\n  \"ambiant\": [0.2, 0.2, 0.2],\n  \"objects\": []\n}\n", 1,
                {"ambiant", "scene.json:2:"});
}

TEST(CliErrors, WrongTypeNamesTheKeyPath) {
    renderFails("wrong-type", "{\n  \"camera\": { \"fovy\": \"wide\" }\n}\n", 1,
                {"camera.fovy", "scene.json:2:"});
}

TEST(CliErrors, NegativeShininessNamesTheKeyPath) {
    renderFails(
        "shininess",
        "{\n  \"objects\": [\n    { \"primitive\": \"cube\" },\n"
        "    { \"primitive\": \"quad\",\n      \"material\": { \"shininess\": -3 } }\n  ]\n}\n",
        1, {"objects[1].material.shininess", "scene.json:5:"});
}

TEST(CliErrors, NineLightsAreTooMany) {
    std::string lights;
    for (int i = 0; i < 9; ++i)
        lights += std::string(i ? ", " : "") + "{ \"position\": [0, 0, 1] }";
    renderFails("lights", "{ \"lights\": [" + lights + "], \"objects\": [] }", 1, {"lights"});
}

TEST(CliErrors, ZeroSizeImage) {
    renderFails("zero-size", "{ \"image\": { \"width\": 0, \"height\": 16 } }", 1, {"image.width"});
}

TEST(CliErrors, UnsupportedModelFormat) {
    const fs::path dir = freshDir("format");
    writeText(dir / "model.xyz", "this is not a model\n");
    const RunResult r =
        runLlum({"render", (dir / "model.xyz").string(), "-o", (dir / "out.png").string()});
    expectError(r, 1, {"model.xyz"});
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(CliErrors, ModelWithNanCoordinates) {
    const fs::path dir = freshDir("nan");
    writeText(dir / "nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
    const RunResult r =
        runLlum({"render", (dir / "nan.obj").string(), "-o", (dir / "out.png").string()});
    expectError(r, 1, {"nan.obj"});
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(CliErrors, AnExistingOutputIsLeftAsItWasWhenTheCommandFails) {
    const fs::path dir = freshDir("keep");
    writeText(dir / "out.png", "precious");
    writeText(dir / "scene.json", "{ \"image\": { \"width\": -5 } }");
    const RunResult r =
        runLlum({"render", (dir / "scene.json").string(), "-o", (dir / "out.png").string()});
    expectError(r, 1, {"image.width"});
    EXPECT_EQ(readText(dir / "out.png"), "precious");
}

TEST(CliErrors, UsageErrorsExitWithTwo) {
    const fs::path dir = freshDir("usage");
    writeText(dir / "scene.json", VALID_SCENE);
    const std::string scene = (dir / "scene.json").string(), out = (dir / "out.png").string();
    expectError(runLlum({}), 2, {});
    expectError(runLlum({"paint", scene}), 2, {"paint"});
    expectError(runLlum({"render", scene}), 2, {"--output"});
    expectError(runLlum({"render", scene, "-o", out, "--shading", "toon"}), 2, {"toon"});
    expectError(runLlum({"render", scene, "-o", out, "--width", "0"}), 2, {"--width"});
    expectError(runLlum({"render", scene, "-o", out, "--samples", "64"}), 2, {"--samples"});
    expectError(runLlum({"render", scene, "-o", out, "--bogus"}), 2, {"--bogus"});
    EXPECT_FALSE(fs::exists(out));
}

TEST(CliErrors, NormalsOfAMissingModel) {
    const fs::path dir = freshDir("normals-missing");
    const RunResult r =
        runLlum({"normals", (dir / "no.obj").string(), "-o", (dir / "out.obj").string()});
    expectError(r, 1, {"no.obj"});
    EXPECT_FALSE(fs::exists(dir / "out.obj"));
}

TEST(CliErrors, AnImageTooLargeIsRefusedBeforeAnythingIsAllocated) {
    // Each side is allowed, the whole is not: 16384 x 16384 pixels.
    renderFails("too-large", "{ \"image\": { \"width\": 16384, \"height\": 16384 } }", 1,
                {"image", "268435456 pixels"});
    const fs::path dir = freshDir("too-large-cli");
    writeText(dir / "scene.json", VALID_SCENE);
    const RunResult r =
        runLlum({"render", (dir / "scene.json").string(), "-o", (dir / "out.png").string(),
                 "--width", "16384", "--height", "8193"});
    expectError(r, 2, {"pixels"});
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}
#ifdef LLUM_HAS_VIEWER
TEST(CliErrors, ViewWithoutADisplaySaysSoInOneLine) {
    std::string display = std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "";
    std::string wayland = std::getenv("WAYLAND_DISPLAY") ? std::getenv("WAYLAND_DISPLAY") : "";
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    const RunResult r = runLlum({"view"});
    if (!display.empty())
        setenv("DISPLAY", display.c_str(), 1);
    if (!wayland.empty())
        setenv("WAYLAND_DISPLAY", wayland.c_str(), 1);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "llum: error: no display to open a window on ($DISPLAY is not set); use "
                     "llum render to render headless\n");
}

TEST(CliErrors, ViewWithAMalformedSizeIsAUsageError) {
    const RunResult r = runLlum({"view", "--size", "12by3"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
}
#endif
