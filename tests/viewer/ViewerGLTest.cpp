// `llum view` in a real window (run under xvfb-run by ctest): scripted screenshots against
// `llum render` of the same settings.
#include "Tolerance.h"
#include "cli/CliRun.h"

#include "llum/core/BitmapFont.h"
#include "llum/core/Image.h"
#include "llum/core/ImageCompare.h"
#include "llum/io/Png.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <utility>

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

// What a split view's label looks like, drawn here with BitmapFont as the viewer documents
// it: a black box at (4, 24) with 2 pixels around white text at scale 1 (views < 480 wide).
llum::Image withLabel(llum::Image img, const std::string& text) {
    const llum::BitmapFont font(1);
    for (int y = 24; y < 24 + font.height(text) + 4; ++y)
        for (int x = 4; x < 4 + font.width(text) + 4 && x < img.width; ++x)
            img.set(x, y, {0, 0, 0, 255});
    font.draw(img, 6, 26, text, glm::vec3(1.0f));
    return img;
}

RunResult view(const fs::path& dir, const std::string& script,
               std::vector<std::string> extra = {}) {
    writeText(dir / "script.txt", script);
    std::vector<std::string> args = {"view"};
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"--script", (dir / "script.txt").string()});
    return runLlum(args);
}

/// The scene `llum view` saved.
nlohmann::json savedScene(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

/// Runs `script` (then `save DIR/NAME.json` and quit) on the default scene in a 200x100 view,
/// and returns the saved scene.
nlohmann::json afterScript(const fs::path& dir, const std::string& name,
                           const std::string& script) {
    const fs::path saved = dir / (name + ".json");
    const RunResult r =
        view(dir, script + "save " + saved.string() + "\nquit\n", {"--size", "200x100"});
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    return r.status == 0 ? savedScene(saved) : nlohmann::json::object();
}

void expectSameCamera(const nlohmann::json& a, const nlohmann::json& b, const char* what) {
    for (const char* key : {"eye", "target", "up"})
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(a["camera"][key][i].get<double>(), b["camera"][key][i].get<double>(), 1e-5)
                << what << ": camera." << key << "[" << i << "]";
}

} // namespace

// The mouse, driven by the script's `mouse` / `scroll` lines, which replace the window's
// pointer and go through the same code: each gesture must do what its documented
// equivalent does.
TEST(ViewerGL, ALeftDragOrbitsAsTheOrbitCommand) {
    const fs::path dir = freshDir("viewer-drag-orbit");
    // 50 px right and 20 px up at 0.4 degrees per pixel: 20 degrees of yaw, -8 of pitch.
    const nlohmann::json dragged =
        afterScript(dir, "dragged", "mouse 100 80 left\nmouse 150 60 left\nmouse 150 60 none\n");
    const nlohmann::json orbited = afterScript(dir, "orbited", "camera orbit 20 -8\n");
    const nlohmann::json still = afterScript(dir, "still", "");
    expectSameCamera(dragged, orbited, "drag vs camera orbit");
    EXPECT_GT(std::abs(dragged["camera"]["eye"][0].get<double>() -
                       still["camera"]["eye"][0].get<double>()),
              0.1)
        << "the drag moved the camera";
}

TEST(ViewerGL, ShiftDragPansAndScrollZoomsAsTheirCommands) {
    const fs::path dir = freshDir("viewer-drag-pan");
    // 30 px right, 10 down in a 100 px high view: pan 0.3 0.1 (fractions of the height).
    const nlohmann::json dragged = afterScript(
        dir, "dragged", "mouse 100 50 shift-left\nmouse 130 60 shift-left\nmouse 130 60 none\n");
    expectSameCamera(dragged, afterScript(dir, "panned", "camera pan 0.3 0.1\n"),
                     "shift drag vs camera pan");
    const nlohmann::json middle =
        afterScript(dir, "middle", "mouse 100 50 middle\nmouse 130 60 middle\nmouse 130 60 none\n");
    expectSameCamera(middle, dragged, "middle drag vs shift drag");
    // Two steps of the wheel: 1.1^2.
    expectSameCamera(afterScript(dir, "scrolled", "scroll 100 50 2\n"),
                     afterScript(dir, "zoomed", "camera zoom 1.21\n"), "scroll vs camera zoom");
    // Over the panel (x >= the view's width) the wheel does not zoom the view.
    expectSameCamera(afterScript(dir, "panel", "scroll 250 50 2\n"), afterScript(dir, "none", ""),
                     "scroll outside the view");
}

TEST(ViewerGL, DraggingALightMarkerMovesTheLightInItsDepthPlane) {
    const fs::path dir = freshDir("viewer-drag-light");
    // The light at the origin, the camera on +z at 5 looking at it: its marker is at the
    // view's centre (100, 50). Dragged 30 px right at that depth, it moves right by
    // 30 px * (2 * 5 * tan(fovy / 2)) / 100 px in world units.
    const std::string setup = "light 0 space world\nlight 0 position 0 0 0\ncamera eye 0 0 5\n"
                              "camera target 0 0 0\nlight-markers on\n";
    const nlohmann::json moved = afterScript(
        dir, "moved", setup + "mouse 100 50 left\nmouse 130 50 left\nmouse 130 50 none\n");
    const double fovy = moved["camera"]["fovy"].get<double>() * 3.14159265358979 / 180.0;
    const double expected = 30.0 * 2.0 * 5.0 * std::tan(fovy / 2.0) / 100.0;
    const nlohmann::json& p = moved["lights"][0]["position"];
    // The marker is picked at its pixel (half a pixel off the exact centre at most).
    EXPECT_NEAR(p[0].get<double>(), expected, 0.5 * expected / 30.0);
    EXPECT_NEAR(p[1].get<double>(), 0.0, 0.5 * expected / 30.0);
    EXPECT_NEAR(p[2].get<double>(), 0.0, 1e-3);
    // The camera stayed where it was: the drag went to the light, not to an orbit.
    EXPECT_NEAR(moved["camera"]["eye"][2].get<double>(), 5.0, 1e-5);
    // Without markers the same drag orbits instead and the light stays.
    const nlohmann::json orbited =
        afterScript(dir, "orbited",
                    "light 0 space world\nlight 0 position 0 0 0\ncamera eye 0 0 5\n"
                    "camera target 0 0 0\nlight-markers off\n"
                    "mouse 100 50 left\nmouse 130 50 left\nmouse 130 50 none\n");
    EXPECT_EQ(orbited["lights"][0]["position"][0].get<double>(), 0.0);
    EXPECT_LT(orbited["camera"]["eye"][2].get<double>(), 5.0 - 1e-3);
}

TEST(ViewerGL, ADroppedFileOpensAsTheOpenCommand) {
    const fs::path dir = freshDir("viewer-drop");
    const std::string cube = std::string(LLUM_TEST_DATA_DIR) + "/cube.obj";
    const nlohmann::json dropped = afterScript(dir, "dropped", "drop " + cube + "\n");
    const nlohmann::json opened = afterScript(dir, "opened", "open " + cube + "\n");
    ASSERT_EQ(dropped["objects"].size(), 1u);
    EXPECT_EQ(dropped["objects"], opened["objects"]);
    EXPECT_NE(dropped["objects"][0].dump().find("cube.obj"), std::string::npos)
        << dropped["objects"][0].dump();
    // A file that cannot be read ends the script run with an error naming its line.
    const RunResult r =
        view(dir, "drop " + (dir / "missing.obj").string() + "\nquit\n", {"--size", "32x32"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("script.txt:1: "), std::string::npos) << r.err;
}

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
    // The saved scene is what the window showed: render each half's settings headless, and
    // label it as each view is labelled.
    for (const auto& [mode, x0] : {std::pair{"gouraud", 0}, {"phong", 160}}) {
        const fs::path out = dir / (std::string(mode) + ".png");
        const RunResult rr = runLlum({"render", s + "/scene.json", "-o", out.string(), "--shading",
                                      mode, "--width", "160", "--height", "160"});
        ASSERT_EQ(rr.status, 0) << rr.err;
        const llum::Image render = llum::readPng(out);
        const std::string label =
            std::to_string(x0 / 160) + ": " + mode + ", vertex normals, phong R.v";
        EXPECT_LE(overFraction(split, withLabel(render, label), x0), IMAGE_MAX_FRACTION) << mode;
        // The label is there: without it the halves differ.
        EXPECT_GT(overFraction(split, render, x0), 0.01) << mode;
    }
    // The single view too, at the view's full size (the default scene, phong).
    const RunResult rr = runLlum({"render", s + "/scene.json", "-o", s + "/full.png", "--width",
                                  "320", "--height", "160", "--shading", "phong"});
    ASSERT_EQ(rr.status, 0) << rr.err;
    EXPECT_LE(overFraction(llum::readPng(dir / "one.png"), llum::readPng(dir / "full.png")),
              IMAGE_MAX_FRACTION);
}

TEST(ViewerGL, TheHeatMapViewCarriesTheLegendOfLlumCompare) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run under xvfb-run";
    const fs::path dir = freshDir("viewer-heat-legend");
    const RunResult r = view(
        dir, "split gouraud phong\nheatmap on\nscreenshot " + (dir / "s.png").string() + "\nquit\n",
        {"--size", "300x160"});
    ASSERT_EQ(r.status, 0) << r.err;
    const llum::Image shot = llum::readPng(dir / "s.png");
    ASSERT_EQ(shot.width, 300);
    // Three views of 100: the heat map's legend lies across the bottom of the third, the bar
    // (its rows 3..10) as drawHeatMapLegend draws it.
    llum::Image legend(100, llum::HEAT_MAP_LEGEND_HEIGHT);
    llum::drawHeatMapLegend(legend, 0, 0, 100);
    const int top = shot.height - llum::HEAT_MAP_LEGEND_HEIGHT;
    for (int y = 3; y <= 10; ++y)
        for (int x = 2; x < 98; ++x)
            ASSERT_EQ(shot.at(200 + x, top + y), legend.at(x, y)) << x << ", " << y;
    // Its right end is the scale's yellow, its left end black.
    EXPECT_EQ(shot.at(200 + 97, top + 6), glm::u8vec4(255, 255, 0, 255));
    EXPECT_EQ(shot.at(200 + 2, top + 6), glm::u8vec4(0, 0, 0, 255));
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
    const RunResult r = view(dir,
                             "shading flat\nscreenshot " + (dir / "cube.png").string() + "\nsave " +
                                 (dir / "scene.json").string() + "\nquit\n",
                             {std::string(LLUM_TEST_DATA_DIR) + "/cube.obj", "--size", "64x48"});
    ASSERT_EQ(r.status, 0) << r.err;
    const llum::Image img = llum::readPng(dir / "cube.png");
    ASSERT_EQ(img.width, 64);
    ASSERT_EQ(img.height, 48);
    // What the view showed is the model: `llum render` of the saved scene draws the same.
    const RunResult rr =
        runLlum({"render", (dir / "scene.json").string(), "-o", (dir / "render.png").string(),
                 "--width", "64", "--height", "48"});
    ASSERT_EQ(rr.status, 0) << rr.err;
    EXPECT_LE(overFraction(img, llum::readPng(dir / "render.png")), IMAGE_MAX_FRACTION);
    EXPECT_NE(savedScene(dir / "scene.json").dump().find("cube.obj"), std::string::npos);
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
    // "llum view: 3 frames of 64x64 (phong, N triangles) in S s: F fps (M ms per frame)": the
    // frames and size asked for, and the rate and the time a frame both from the same S.
    int frames = 0, width = 0, height = 0;
    char shading[16] = "";
    unsigned long triangles = 0;
    double seconds = 0.0, fps = 0.0, ms = 0.0;
    ASSERT_EQ(std::sscanf(r.out.c_str(),
                          "llum view: %d frames of %dx%d (%15[a-z], %lu triangles) in %lf s: %lf "
                          "fps (%lf ms per frame",
                          &frames, &width, &height, shading, &triangles, &seconds, &fps, &ms),
              8)
        << r.out;
    EXPECT_EQ(frames, 3);
    EXPECT_EQ(width, 64);
    EXPECT_EQ(height, 64);
    EXPECT_GT(triangles, 0u);
    // S is printed to the millisecond (+-0.0005 s), F to 0.05, M to 0.005.
    ASSERT_GT(seconds, 0.0005) << r.out;
    EXPECT_GE(fps, 3.0 / (seconds + 0.0005) - 0.05) << r.out;
    EXPECT_LE(fps, 3.0 / (seconds - 0.0005) + 0.05) << r.out;
    EXPECT_NEAR(ms, 1000.0 * seconds / 3.0, 1000.0 * 0.0005 / 3.0 + 0.005) << r.out;
}

namespace {

// Pixels of the 3D view (x < width, below the corner's text) that differ between a and b, by
// their distance to `centre`: {near (within `radius`), far}.
std::pair<int, int> changedPixels(const llum::Image& a, const llum::Image& b, int width,
                                  glm::vec2 centre, float radius) {
    int near = 0, far = 0;
    for (int y = 24; y < a.height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::u8vec4 p = a.at(x, y), q = b.at(x, y);
            if (p.r == q.r && p.g == q.g && p.b == q.b)
                continue;
            (glm::length(glm::vec2(x, y) - centre) <= radius ? near : far) += 1;
        }
    return {near, far};
}

} // namespace

// The inspector draws N, L, R and v at the picked point: the window changes around it and
// nowhere far from it, and the arrows move with the light.
TEST(ViewerGL, InspectedPointsVectorsAreDrawnThereAndFollowTheLight) {
    const fs::path dir = freshDir("viewer-vectors");
    const std::string s = dir.string();
    const RunResult r =
        view(dir,
             "window-screenshot " + s + "/before.png\ninspect 320 240\n" + "window-screenshot " +
                 s + "/picked.png\n" + "light 0 position -2 1 1\nwindow-screenshot " + s +
                 "/moved.png\nquit\n",
             {"--size", "640x480"});
    ASSERT_EQ(r.status, 0) << r.err;
    const llum::Image before = llum::readPng(dir / "before.png");
    const llum::Image picked = llum::readPng(dir / "picked.png");
    const llum::Image moved = llum::readPng(dir / "moved.png");
    const auto [near, far] = changedPixels(before, picked, 640, {320, 240}, 240);
    EXPECT_GT(near, 300) << "the arrows, their values and the marker";
    EXPECT_EQ(far, 0) << "the values' text reaches ~210 px right of the point";
    // The light moved: the scene's shading changes too, so compare the vectors' own pixels:
    // where picked differs from before, moved must differ from picked somewhere.
    int changed = 0;
    for (int y = 24; y < picked.height; ++y)
        for (int x = 0; x < 640; ++x)
            if (picked.at(x, y) != before.at(x, y) && moved.at(x, y) != picked.at(x, y))
                ++changed;
    EXPECT_GT(changed, 100);
}

// The script's edits reach the meshes drawn (lab::settleEdits, then the GPU's copy): the
// screenshot after normals, subdivisions and a material is `llum render` of the scene saved
// with them, and not the scene before them.
TEST(ViewerGL, TheScriptsMeshEditsAreDrawnAsLlumRenderDrawsThem) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run under xvfb-run";
    const fs::path dir = freshDir("viewer-mesh-edits");
    const std::string s = dir.string();
    const RunResult r = view(dir,
                             "save " + s +
                                 "/before.json\nselect 1\nnormals face\nmaterial kd 1 0 0\n"
                                 "select 0\nsubdivisions 8\nweighting area\nscreenshot " +
                                 s + "/edited.png\nsave " + s + "/after.json\nquit\n",
                             {"--size", "200x100"});
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json after = savedScene(dir / "after.json");
    EXPECT_EQ(after["objects"][1]["normals"], "face");
    EXPECT_EQ(after["objects"][0]["subdivisions"], 8);
    for (const char* name : {"before", "after"}) {
        const RunResult rr =
            runLlum({"render", s + "/" + name + ".json", "-o", s + "/" + name + ".png", "--width",
                     "200", "--height", "100"});
        ASSERT_EQ(rr.status, 0) << rr.err;
    }
    const llum::Image edited = llum::readPng(dir / "edited.png");
    EXPECT_LE(overFraction(edited, llum::readPng(dir / "after.png")), IMAGE_MAX_FRACTION);
    // The teapot, red now, covers about 5% of this view (2.1% of the pixels differ here).
    EXPECT_GT(overFraction(edited, llum::readPng(dir / "before.png")), 0.01);
}
