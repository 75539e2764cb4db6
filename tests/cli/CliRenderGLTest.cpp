// The CLI's rendering paths, driven through the binary (OpenGL: the GL tier).
#include "TestData.h"
#include "cli/CliRun.h"

#include "llum/core/Image.h"
#include "llum/core/ImageCompare.h"
#include "llum/io/Png.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

using namespace llum::test;
namespace fs = std::filesystem;

namespace {

const char* BUNNY = "/usr/share/glmark2/models/bunny.obj";

// Pixels that are not the (black) background.
double coverage(const llum::Image& img) {
    std::size_t lit = 0;
    for (std::size_t i = 0; i < img.pixels.size(); i += 4)
        lit += img.pixels[i] || img.pixels[i + 1] || img.pixels[i + 2];
    return double(lit) / double(img.width * img.height);
}

int maxDiff(const llum::Image& a, const llum::Image& b) {
    return llum::compareImages(a, b, 0).maxDiff;
}

} // namespace

TEST(CliRender, RenderSceneWithCommandLineOverrides) {
    const fs::path dir = freshDir("render-scene");
    writeText(dir / "scene.json", R"({
      "camera": { "eye": [0, 0, 2], "target": [0, 0, 0] },
      "lights": [ { "position": [0, 0, 1] } ],
      "shading": "phong",
      "objects": [ { "primitive": "quad", "material": { "diffuse": [0.4, 0.6, 0.8] } } ],
      "image": { "width": 40, "height": 40 }
    })");
    const fs::path out = dir / "out.png";
    RunResult r = runLlum({"render", (dir / "scene.json").string(), "-o", out.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    llum::Image img = llum::readPng(out);
    EXPECT_EQ(img.width, 40);
    EXPECT_EQ(img.height, 40);

    // Overrides: size, and shading none shows kd unlit: round(255 * (0.4, 0.6, 0.8)).
    r = runLlum({"render", (dir / "scene.json").string(), "-o", out.string(), "--width", "64",
                 "--height", "32", "--shading", "none", "--samples", "4"});
    ASSERT_EQ(r.status, 0) << r.err;
    img = llum::readPng(out);
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 32);
    const glm::u8vec4 c = img.at(32, 16);
    EXPECT_EQ(int(c.r), 102);
    EXPECT_EQ(int(c.g), 153);
    EXPECT_EQ(int(c.b), 204);
    EXPECT_EQ(int(c.a), 255);
}

TEST(CliRender, RenderTheBunnyAloneInAllFourModes) {
    LLUM_REQUIRE_TEST_DATA(BUNNY, "glmark2-data");
    const fs::path dir = freshDir("bunny");
    std::vector<llum::Image> images;
    for (const char* mode : {"none", "flat", "gouraud", "phong"}) {
        const fs::path out = dir / (std::string(mode) + ".png");
        const RunResult r = runLlum({"render", BUNNY, "-o", out.string(), "--shading", mode,
                                     "--width", "200", "--height", "150"});
        ASSERT_EQ(r.status, 0) << r.err;
        images.push_back(llum::readPng(out));
        // Framed on its bounding sphere: the model fills a good part of the view, not all.
        EXPECT_GT(coverage(images.back()), 0.15) << mode;
        EXPECT_LT(coverage(images.back()), 0.9) << mode;
    }
    for (std::size_t i = 0; i < images.size(); ++i)
        for (std::size_t j = i + 1; j < images.size(); ++j)
            EXPECT_GT(maxDiff(images[i], images[j]), 10) << "modes " << i << " and " << j;
}

TEST(CliRender, RenderModelsOfOtherFormats) {
    const std::vector<std::string> models = {
        "/usr/share/assimp/models/PLY/cube.ply",
        "/usr/share/assimp/models/STL/Spider_ascii.stl",
        "/usr/share/assimp/models/OFF/Wuson.off",
        "/usr/share/glmark2/models/horse.3ds",
        "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
    };
    const fs::path dir = freshDir("formats");
    for (const std::string& m : models) {
        if (!fs::exists(m)) {
            ADD_FAILURE() << m << " is missing (Debian packages assimp-testmodels, glmark2-data)";
            continue;
        }
        const fs::path out = dir / (fs::path(m).stem().string() + ".png");
        const RunResult r =
            runLlum({"render", m, "-o", out.string(), "--width", "96", "--height", "96"});
        ASSERT_EQ(r.status, 0) << m << ": " << r.err;
        EXPECT_GT(coverage(llum::readPng(out)), 0.05) << m;
    }
}

TEST(CliRender, DemoRendersTheDefaultSceneInFourModesAndPrintsThePaths) {
    const fs::path dir = freshDir("demo");
    const RunResult r = runLlum({"demo", "--out", dir.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream lines(r.out);
    int n = 0;
    std::vector<llum::Image> images;
    std::string sceneFile;
    for (std::string line; std::getline(lines, line); ++n) {
        ASSERT_TRUE(fs::exists(line)) << line;
        if (fs::path(line).extension() == ".json") {
            sceneFile = line;
            continue;
        }
        images.push_back(llum::readPng(line));
        EXPECT_GT(coverage(images.back()), 0.2) << line;
    }
    EXPECT_EQ(n, 5); // four PNGs, then their scene
    ASSERT_EQ(images.size(), 4u);
    EXPECT_GT(maxDiff(images[2], images[3]), 20) << "gouraud and phong must differ";
    // The scene beside the images, and the name `default`, explain a pixel of them at the
    // same coordinates: the same explanation, and its GPU pixel is the phong image's.
    ASSERT_EQ(fs::path(sceneFile).filename(), "default.json");
    const RunResult byName = runLlum({"explain", "default", "--pixel", "385,420", "--json"});
    const RunResult byFile = runLlum({"explain", sceneFile, "--pixel", "385,420", "--json"});
    ASSERT_EQ(byName.status, 0) << byName.err;
    ASSERT_EQ(byFile.status, 0) << byFile.err;
    EXPECT_EQ(byName.out, byFile.out);
    const nlohmann::json j = nlohmann::json::parse(byName.out);
    ASSERT_TRUE(j.at("hit").get<bool>());
    const glm::u8vec4 phong = images[3].at(385, 420);
    EXPECT_EQ(j.at("gpu")[0].get<int>(), int(phong.r));
    EXPECT_EQ(j.at("gpu")[1].get<int>(), int(phong.g));
    EXPECT_EQ(j.at("gpu")[2].get<int>(), int(phong.b));
}

TEST(CliRender, BenchJsonHasTheSpecifiedKeys) {
    // tests/data/pyramid.ply: a square base (2 triangles) and 4 sides.
    const RunResult r = runLlum({"bench", std::string(LLUM_TEST_DATA_DIR) + "/pyramid.ply",
                                 "--json", "--frames", "3", "--width", "64", "--height", "64"});
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("triangles").get<int>(), 6);
    for (const char* key : {"load_ms", "normals_ms", "trivial_frame_ms"})
        EXPECT_GE(j.at(key).get<double>(), 0.0) << key;
    for (const char* mode : {"none", "flat", "gouraud", "phong"})
        EXPECT_GT(j.at("frame_ms").at(mode).get<double>(), 0.0) << mode;
    if (j.contains("invocations")) // drivers with GL_ARB_pipeline_statistics_query
        EXPECT_GE(j.at("invocations").at("fragment").get<std::uint64_t>(), 1u);
    // The pixels the model covers: the same in every mode; the driver's fragment count (per
    // block, before the depth test) is never below it.
    const auto covered = j.at("covered_pixels").at("phong").get<std::uint64_t>();
    EXPECT_GT(covered, 0u);
    for (const char* mode : {"none", "flat", "gouraud", "phong"}) {
        EXPECT_EQ(j.at("covered_pixels").at(mode).get<std::uint64_t>(), covered) << mode;
        if (j.contains("fragment_invocations"))
            EXPECT_GE(j.at("fragment_invocations").at(mode).get<std::uint64_t>(), covered) << mode;
    }
}

TEST(CliRender, AModelAloneLooksTheSameWhateverItsSizeAndPlace) {
    // The same two triangles at unit size, 1e30 across, and 1e6 away from the origin: a
    // model alone is framed on its bounding sphere, so the three images agree.
    const fs::path dir = freshDir("scale");
    const std::string faces = "f 1 2 3\nf 2 4 3\n";
    writeText(dir / "unit.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\n" + faces);
    writeText(dir / "huge.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1e30 0\nv 1e30 1e30 1e30\n" + faces);
    writeText(dir / "far.obj", "v 1e6 0 0\nv 1000001 0 0\nv 1e6 1 0\nv 1000001 1 1\n" + faces);
    std::vector<llum::Image> images;
    for (const char* name : {"unit", "huge", "far"}) {
        const fs::path out = dir / (std::string(name) + ".png");
        const RunResult r = runLlum({"render", (dir / (std::string(name) + ".obj")).string(), "-o",
                                     out.string(), "--width", "64", "--height", "64"});
        ASSERT_EQ(r.status, 0) << r.err;
        images.push_back(llum::readPng(out));
    }
    EXPECT_GT(coverage(images[0]), 0.1);
    // Float rounding of the far model's coordinates (1e6 + 1 has 7 digits) moves an edge by
    // a pixel at most: compare the lit interiors, not every edge pixel.
    EXPECT_LE(maxDiff(images[0], images[1]), 2);
    EXPECT_LE(std::abs(coverage(images[0]) - coverage(images[2])), 0.02);
}
