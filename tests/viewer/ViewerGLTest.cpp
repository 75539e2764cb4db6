// `llum view` in a real window (run under xvfb-run by ctest): scripted screenshots against
// `llum render` of the same settings.
#include "Tolerance.h"
#include "cli/CliRun.h"

#include "llum/Image.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

using namespace llum::test;
namespace fs = std::filesystem;

namespace {

// The fraction of pixels whose largest channel difference exceeds IMAGE_MAX_DIFF (a local
// comparison until the project has a shared one).
double overFraction(const llum::Image& a, const llum::Image& b, int x0 = 0) {
    std::size_t over = 0;
    for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x) {
            const glm::u8vec4 p = a.at(x0 + x, y), q = b.at(x, y);
            int d = 0;
            for (int c = 0; c < 3; ++c)
                d = std::max(d, std::abs(int(p[c]) - int(q[c])));
            over += d > IMAGE_MAX_DIFF;
        }
    return double(over) / double(b.width * b.height);
}

RunResult view(const fs::path& dir, const std::string& script,
               std::vector<std::string> extra = {}) {
    writeText(dir / "script.txt", script);
    std::vector<std::string> args = {"view"};
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"--script", (dir / "script.txt").string()});
    return runLlum(args);
}

} // namespace

TEST(ViewerGL, SplitHalvesEqualLlumRenderOfTheSameSettings) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run under xvfb-run";
    const fs::path dir = freshDir("viewer-split");
    const std::string s = dir.string();
    const RunResult r = view(dir,
                             "split gouraud phong\nscreenshot " + s + "/split.png\nsave " + s +
                                 "/scene.json\nsplit off\nscreenshot " + s + "/one.png\nquit\n",
                             {"--size", "320x160"});
    ASSERT_EQ(r.status, 0) << r.err;
    const llum::Image split = llum::readPng(dir / "split.png");
    ASSERT_EQ(split.width, 320);
    ASSERT_EQ(split.height, 160);
    // The saved scene is what the window showed: render each half's settings headless.
    for (const auto& [mode, x0] : {std::pair{"gouraud", 0}, {"phong", 160}}) {
        const fs::path out = dir / (std::string(mode) + ".png");
        const RunResult rr = runLlum({"render", s + "/scene.json", "-o", out.string(), "--shading",
                                      mode, "--width", "160", "--height", "160"});
        ASSERT_EQ(rr.status, 0) << rr.err;
        EXPECT_LE(overFraction(split, llum::readPng(out), x0), IMAGE_MAX_FRACTION) << mode;
    }
    // The single view too, at the view's full size (the default scene, phong).
    const RunResult rr = runLlum({"render", s + "/scene.json", "-o", s + "/full.png", "--width",
                                  "320", "--height", "160", "--shading", "phong"});
    ASSERT_EQ(rr.status, 0) << rr.err;
    EXPECT_LE(overFraction(llum::readPng(dir / "one.png"), llum::readPng(dir / "full.png")),
              IMAGE_MAX_FRACTION);
}

TEST(ViewerGL, WireframeAndNormalsOverlaysChangePixels) {
    const fs::path dir = freshDir("viewer-wireframe");
    const std::string s = dir.string();
    const RunResult r = view(dir,
                             "screenshot " + s + "/plain.png\nwireframe on\nscreenshot " + s +
                                 "/wire.png\nwireframe off\nvertex-normals on\nscreenshot " + s +
                                 "/normals.png\nvertex-normals off\nlight-markers on\nscreenshot " +
                                 s + "/markers.png\nwindow-screenshot " + s + "/window.png\nquit\n",
                             {"--size", "200x150"});
    ASSERT_EQ(r.status, 0) << r.err;
    const llum::Image plain = llum::readPng(dir / "plain.png");
    for (const char* name : {"wire.png", "normals.png", "markers.png"})
        EXPECT_GT(overFraction(llum::readPng(dir / name), plain), 0.002)
            << name; // a marker: ~90 px
    // The window screenshot has the panel beside the 3D view.
    const llum::Image window = llum::readPng(dir / "window.png");
    EXPECT_GT(window.width, 200);
    EXPECT_EQ(window.height, 150);
}

TEST(ViewerGL, AModelOpensAndTheScreenshotHasTheViewSize) {
    const fs::path dir = freshDir("viewer-model");
    const RunResult r =
        view(dir, "shading flat\nscreenshot " + (dir / "cube.png").string() + "\nquit\n",
             {std::string(LLUM_TEST_DATA_DIR) + "/cube.obj", "--size", "64x48"});
    ASSERT_EQ(r.status, 0) << r.err;
    const llum::Image img = llum::readPng(dir / "cube.png");
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 48);
}

TEST(ViewerGL, AnUnknownScriptLineIsAnErrorNamingItsLine) {
    const fs::path dir = freshDir("viewer-unknown");
    const RunResult r = view(dir, "shading phong\n# fine\nfrobnicate\nquit\n");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("llum: error: " + (dir / "script.txt").string() +
                         ":3: unknown command \"frobnicate\""),
              std::string::npos)
        << r.err;
}

TEST(ViewerGL, ALineThatFailsWhileRunningNamesItsLine) {
    const fs::path dir = freshDir("viewer-runtime");
    const RunResult r =
        view(dir, "shading phong\nlight 5 color 1 1 1\nquit\n", {"--size", "32x32"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("script.txt:2: light 5:"), std::string::npos) << r.err;
}

TEST(ViewerGL, BenchmarkPrintsTheFrameRate) {
    const fs::path dir = freshDir("viewer-bench");
    const RunResult r = runLlum({"view", "--size", "64x64", "--benchmark-frames", "3"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find(" fps ("), std::string::npos) << r.out;
}
