// compare, explain, render --backend and --reference, through the binary.
#include "Tolerance.h"
#include "cli/CliRun.h"

#include "llum/core/Image.h"
#include "llum/io/Png.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace llum::test;
namespace fs = std::filesystem;

namespace {

const char* SCENE = R"({
  "camera": { "eye": [0.3, 0.2, 2.5], "target": [0, 0, 0] },
  "lights": [ { "position": [0.4, 0.3, 0.8] }, { "position": [0, 0, -3] } ],
  "shading": "phong",
  "objects": [ { "primitive": "quad", "subdivisions": 2,
                 "material": { "diffuse": [0.6, 0.4, 0.2], "shininess": 16 } } ],
  "image": { "width": 48, "height": 40 }
})";

fs::path sceneIn(const fs::path& dir) {
    writeText(dir / "scene.json", SCENE);
    return dir / "scene.json";
}

} // namespace

TEST(CliSoft, RenderWithTheCpuBackendMatchesTheGpuThroughReference) {
    const fs::path dir = freshDir("soft-reference");
    const fs::path scene = sceneIn(dir);
    const fs::path gl = dir / "gl.png", cpu = dir / "cpu.png", diff = dir / "diff.png";
    RunResult r = runLlum({"render", scene.string(), "-o", gl.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    r = runLlum({"render", scene.string(), "-o", cpu.string(), "--backend", "cpu", "--reference",
                 gl.string(), "--diff", diff.string()});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("reference: pass"), std::string::npos) << r.out;
    EXPECT_EQ(llum::readPng(cpu).width, 48);
    EXPECT_EQ(llum::readPng(diff).height, 40);

    // Another shading against the same reference fails, exit 1, and still writes the render.
    fs::remove(cpu);
    r = runLlum({"render", scene.string(), "-o", cpu.string(), "--backend", "cpu", "--shading",
                 "none", "--reference", gl.string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.out.find("reference: FAIL"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(cpu));

    r = runLlum({"render", scene.string(), "-o", cpu.string(), "--backend", "vulkan"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("llum: error:", 0), 0u) << r.err;
}

TEST(CliSoft, CompareExitsZeroOneOrTwo) {
    const fs::path dir = freshDir("soft-compare");
    const fs::path scene = sceneIn(dir);
    const fs::path a = dir / "a.png", b = dir / "b.png", diff = dir / "diff.png";
    ASSERT_EQ(runLlum({"render", scene.string(), "-o", a.string()}).status, 0);
    ASSERT_EQ(runLlum({"render", scene.string(), "-o", b.string(), "--shading", "gouraud"}).status,
              0);
    RunResult r = runLlum({"compare", a.string(), a.string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("max_diff 0"), std::string::npos) << r.out;
    r = runLlum({"compare", a.string(), b.string(), "--diff", diff.string()});
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("fraction_over"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(diff));
    // Loose enough limits let the same pair pass.
    r = runLlum({"compare", a.string(), b.string(), "--max-diff", "255"});
    EXPECT_EQ(r.status, 0) << r.out;
    r = runLlum({"compare", a.string(), b.string(), "--max-fraction", "1"});
    EXPECT_EQ(r.status, 0) << r.out;
    // Usage errors: 2; a missing file or a size mismatch: 1.
    EXPECT_EQ(runLlum({"compare", a.string()}).status, 2);
    EXPECT_EQ(runLlum({"compare", a.string(), b.string(), "--max-diff", "300"}).status, 2);
    r = runLlum({"compare", a.string(), (dir / "missing.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.rfind("llum: error:", 0), 0u) << r.err;
    ASSERT_EQ(runLlum({"render", scene.string(), "-o", b.string(), "--width", "20"}).status, 0);
    r = runLlum({"compare", a.string(), b.string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("differ in size"), std::string::npos) << r.err;
}

TEST(CliSoft, ExplainPrintsTheTermsAndTheCpuAndGpuPixels) {
    const fs::path dir = freshDir("soft-explain");
    const fs::path scene = sceneIn(dir);
    const fs::path gl = dir / "gl.png";
    ASSERT_EQ(runLlum({"render", scene.string(), "-o", gl.string()}).status, 0);
    const llum::Image img = llum::readPng(gl);

    RunResult r = runLlum({"explain", scene.string(), "--pixel", "24,20"});
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* s : {"triangle", "SCA", "SCO", "perspective-corrected", "ambient", "diffuse_0",
                          "specular_1", "back-facing light", "CPU pixel", "GPU pixel"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;

    r = runLlum({"explain", scene.string(), "--pixel", "24,20", "--json", "--shading", "phong"});
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const glm::u8vec4 p = img.at(24, 20);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(j["gpu"][c].get<int>(), int(p[c]), 0);
        EXPECT_NEAR(j["cpu"][c].get<int>(), int(p[c]), IMAGE_MAX_DIFF);
        // The printed terms add up to the colour.
        double sum = j["fragment"]["ambient"][c].get<double>();
        for (const auto& l : j["fragment"]["lights"])
            sum += l["diffuse"][c].get<double>() + l["specular"][c].get<double>();
        EXPECT_NEAR(sum, j["color"][c].get<double>(), 1e-5);
    }
    EXPECT_EQ(j["vertices"].size(), 3u);

    r = runLlum({"explain", scene.string(), "--pixel", "24,20", "--shading", "flat", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["provoking"], 2);

    EXPECT_EQ(runLlum({"explain", scene.string(), "--pixel", "99,1"}).status, 2);
    EXPECT_EQ(runLlum({"explain", scene.string(), "--pixel", "a,b"}).status, 2);
    EXPECT_EQ(runLlum({"explain", scene.string()}).status, 2);
}
