// `llum view --shaders`: the student's own pair in the "yours" view beside llum's reference,
// in a real window (run under xvfb-run by ctest). Every expectation is measured: the views'
// pixels against each other and against what `llum check` says of the same pair.
#include "cli/CliRun.h"

#include "llum/core/BitmapFont.h"
#include "llum/core/Image.h"
#include "llum/core/ImageCompare.h"
#include "llum/io/Png.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <optional>
#include <regex>
#include <thread>
#include <vector>

#include <signal.h>

using namespace llum::test;
namespace fs = std::filesystem;

namespace {

// llum check's own tolerance (docs/check.md: --max-diff 3, --max-fraction 0.01): a correct pair
// is one within it of the reference.
constexpr int CHECK_MAX_DIFF = 3;
constexpr double CHECK_MAX_FRACTION = 0.01;
// The view is 3 x 160 wide (yours | reference | heat map) and 160 high; the labels lie in the
// top rows, which the comparisons leave out.
constexpr int VIEW = 160, LABEL_ROWS = 48;

// A sphere under one white light in world space, the course's pair's interface (one light).
constexpr const char* SCENE = R"({
  "camera": { "eye": [0, 0.5, 3], "target": [0, 0, 0] },
  "ambient": [0.2, 0.2, 0.2],
  "lights": [ { "position": [1.5, 1.0, 1.0], "color": [1, 1, 1] } ],
  "objects": [ { "primitive": "sphere", "material": {
      "ambient": [0.2, 0.1, 0.1], "diffuse": [0.7, 0.3, 0.2], "specular": [0.8, 0.8, 0.8], "shininess": 30 } } ]
})";

std::string pair(const std::string& name, const char* stage) {
    return std::string(LLUM_TEST_DATA_DIR) + "/check/" + name + "/student." + stage;
}

// Views v and w of a screenshot: the fraction of pixels (below the labels) whose largest
// channel difference exceeds `maxDiff`, and the largest difference.
struct Difference {
    double fractionOver = 0.0;
    int maxDiff = 0;
};
Difference compareViews(const llum::Image& shot, int v, int w, int maxDiff) {
    Difference d;
    std::size_t over = 0, n = 0;
    for (int y = LABEL_ROWS; y < shot.height; ++y)
        for (int x = 0; x < VIEW; ++x) {
            const glm::u8vec4 p = shot.at(v * VIEW + x, y), q = shot.at(w * VIEW + x, y);
            int m = 0;
            for (int c = 0; c < 3; ++c)
                m = std::max(m, std::abs(int(p[c]) - int(q[c])));
            d.maxDiff = std::max(d.maxDiff, m);
            over += m > maxDiff;
            ++n;
        }
    d.fractionOver = double(over) / double(n);
    return d;
}

struct Viewed {
    RunResult run;
    fs::path dir;
};

// Runs the viewer on SCENE in a 480x160 view with `script` (quit appended).
RunResult view(const fs::path& dir, const std::string& script,
               const std::vector<std::string>& extra = {}) {
    writeText(dir / "scene.json", SCENE);
    writeText(dir / "script.txt", script + "quit\n");
    std::vector<std::string> args = {"view",     (dir / "scene.json").string(), "--size", "480x160",
                                     "--script", (dir / "script.txt").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return runLlum(args);
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

} // namespace

TEST(ViewerYoursGL, ACorrectPairMatchesTheReferenceWithinTheCheckTolerance) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run under xvfb-run";
    const fs::path dir = freshDir("yours-correct");
    const RunResult r = view(dir, "screenshot " + (dir / "shot.png").string() + "\n",
                             {"--shaders", pair("phong", "vert"), pair("phong", "frag")});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(has(r.out, "compiled")) << r.out;
    const llum::Image shot = llum::readPng(dir / "shot.png");
    ASSERT_EQ(shot.width, 3 * VIEW);
    const Difference d = compareViews(shot, 0, 1, CHECK_MAX_DIFF);
    EXPECT_LE(d.fractionOver, CHECK_MAX_FRACTION) << "largest difference " << d.maxDiff;
    // The sphere is there (not two empty backgrounds): a tenth of the view at least is lit.
    std::size_t lit = 0;
    const glm::u8vec4 background = shot.at(0, shot.height - 1);
    for (int y = LABEL_ROWS; y < shot.height; ++y)
        for (int x = 0; x < VIEW; ++x)
            lit += shot.at(x, y) != background;
    EXPECT_GT(double(lit) / double(VIEW * (shot.height - LABEL_ROWS)), 0.1);
    // The heat map is dark where they agree (above its legend).
    std::size_t bright = 0;
    for (int y = LABEL_ROWS; y < shot.height - llum::HEAT_MAP_LEGEND_HEIGHT; ++y)
        for (int x = 0; x < VIEW; ++x)
            bright += shot.at(2 * VIEW + x, y).r > 128;
    EXPECT_LE(double(bright) /
                  double(VIEW * (shot.height - LABEL_ROWS - llum::HEAT_MAP_LEGEND_HEIGHT)),
              CHECK_MAX_FRACTION);
}

TEST(ViewerYoursGL, ABuggyPairShowsTheDifferenceWhereTheMistakeIs) {
    const fs::path dir = freshDir("yours-buggy");
    const RunResult r = view(dir, "screenshot " + (dir / "shot.png").string() + "\n",
                             {"--shaders", pair("light-not-in-eye-space", "vert"),
                              pair("light-not-in-eye-space", "frag")});
    ASSERT_EQ(r.status, 0) << r.err;
    const llum::Image shot = llum::readPng(dir / "shot.png");
    // The light used in SCO as if it were in SCA: the sphere is lit from elsewhere.
    EXPECT_GT(compareViews(shot, 0, 1, 15).fractionOver, 0.05);
    // The heat map is bright exactly where the two views differ by more than its red (15/255)
    // and black where they are equal (the background).
    std::size_t agree = 0, n = 0;
    for (int y = LABEL_ROWS; y < shot.height - llum::HEAT_MAP_LEGEND_HEIGHT; ++y)
        for (int x = 0; x < VIEW; ++x) {
            const glm::u8vec4 p = shot.at(x, y), q = shot.at(VIEW + x, y),
                              h = shot.at(2 * VIEW + x, y);
            int m = 0;
            for (int c = 0; c < 3; ++c)
                m = std::max(m, std::abs(int(p[c]) - int(q[c])));
            if (m == 0 || m > 30) {
                agree += (m == 0) == (h.r == 0 && h.g == 0);
                ++n;
            }
        }
    EXPECT_GE(double(agree) / double(n), 0.99);
}

TEST(ViewerYoursGL, ACompileErrorIsReportedWithItsLineAndTheLastProgramKeepsDrawing) {
    const fs::path dir = freshDir("yours-compile-error");
    const std::string s = dir.string();
    const RunResult r =
        view(dir, "shaders " + pair("phong", "vert") + " " + pair("phong", "frag") +
                      "\nscreenshot " + s + "/good.png\nshaders " + pair("compile-error", "vert") +
                      " " + pair("compile-error", "frag") + "\nscreenshot " + s + "/kept.png\n");
    ASSERT_EQ(r.status, 0) << r.err;
    // The line the driver names, and that line of the source beside it.
    const std::regex where("compile-error/student\\.frag:(\\d+)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, where)) << r.out;
    EXPECT_TRUE(has(r.out, "| uniform vec3")) << r.out;
    EXPECT_TRUE(has(r.out, "the last good program keeps drawing")) << r.out;
    const llum::Image good = llum::readPng(dir / "good.png"),
                      kept = llum::readPng(dir / "kept.png");
    EXPECT_EQ(good.pixels, kept.pixels);
}

TEST(ViewerYoursGL, AnEndlessLoopIsSurvivedAndTheLastProgramKeepsDrawing) {
    const fs::path dir = freshDir("yours-endless-loop");
    const std::string s = dir.string();
    const auto start = std::chrono::steady_clock::now();
    const RunResult r =
        view(dir, "shaders " + pair("phong", "vert") + " " + pair("phong", "frag") +
                      "\nscreenshot " + s + "/good.png\nshaders " + pair("infinite-loop", "vert") +
                      " " + pair("infinite-loop", "frag") + "\nscreenshot " + s +
                      "/kept.png\ncamera orbit 10 0\nscreenshot " + s + "/moved.png\n");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(has(r.out, "timed out")) << r.out;
    EXPECT_LT(seconds, 30.0);
    const llum::Image good = llum::readPng(dir / "good.png"),
                      kept = llum::readPng(dir / "kept.png"),
                      moved = llum::readPng(dir / "moved.png");
    EXPECT_EQ(good.pixels, kept.pixels);
    // The window goes on: the orbit redraws both views with the last good program.
    EXPECT_NE(moved.pixels, kept.pixels);
    EXPECT_LE(compareViews(moved, 0, 1, CHECK_MAX_DIFF).fractionOver, CHECK_MAX_FRACTION);
}

TEST(ViewerYoursGL, BadFilesGiveOneLineAndKeepTheLastProgram) {
    const fs::path dir = freshDir("yours-bad-files");
    const std::string s = dir.string();
    writeText(dir / "empty.frag", "\n\n");
    writeText(dir / "binary.frag", std::string("\x7f"
                                               "ELF\0\0\0",
                                               7));
    const std::string good = pair("phong", "vert") + " " + pair("phong", "frag") + "\n";
    const RunResult r = view(dir, "shaders " + good + "screenshot " + s + "/good.png\nshaders " +
                                      pair("phong", "vert") + " " + s + "/empty.frag\nshaders " +
                                      pair("phong", "vert") + " " + s + "/binary.frag\nshaders " +
                                      pair("phong", "vert") + " " + pair("phong", "vert") +
                                      "\nshaders " + pair("phong", "frag") + " " +
                                      pair("phong", "vert") + "\nshaders " + pair("phong", "vert") +
                                      " " + s + "/missing.frag\nscreenshot " + s + "/kept.png\n");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const std::string& line : std::vector<std::string>{
             "empty.frag: empty: no shader in it", "binary.frag: byte 4 is 0",
             "a vertex shader given as the fragment shader",
             "the files are swapped: " + pair("phong", "vert") + " writes gl_Position",
             "cannot read " /* missing.frag */})
        EXPECT_TRUE(has(r.out, line)) << line << " not in:\n" << r.out;
    EXPECT_EQ(llum::readPng(dir / "good.png").pixels, llum::readPng(dir / "kept.png").pixels);
}

// The file edited on disk while the script waits (`wait-reload`): the view changes to the new
// program, and a deleted file keeps it.
TEST(ViewerYoursGL, EditingTheFileOnDiskChangesTheView) {
    const fs::path dir = freshDir("yours-hot-reload");
    const std::string s = dir.string();
    fs::copy_file(pair("phong", "vert"), dir / "mine.vert");
    fs::copy_file(pair("phong", "frag"), dir / "mine.frag");
    auto viewer = std::async(std::launch::async, [&] {
        return view(dir, "shaders " + s + "/mine.vert " + s + "/mine.frag\nscreenshot " + s +
                             "/before.png\nwait-reload\nscreenshot " + s +
                             "/after.png\nwait-reload\nscreenshot " + s + "/deleted.png\n");
    });
    auto waitFor = [&](const fs::path& p) {
        for (int i = 0; i < 600 && !fs::exists(p); ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        std::this_thread::sleep_for(std::chrono::milliseconds(100)); // written whole
        return fs::exists(p);
    };
    ASSERT_TRUE(waitFor(dir / "before.png"));
    writeText(dir / "mine.frag", readText(pair("light-not-in-eye-space", "frag")));
    ASSERT_TRUE(waitFor(dir / "after.png"));
    fs::remove(dir / "mine.frag");
    const RunResult r = viewer.get();
    ASSERT_EQ(r.status, 0) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex("([0-9.]+) s after the change on disk")))
        << r.out;
    const double latency = std::stod(m[1].str());
    std::printf("hot reload: %.3f s from the change on disk to the new program drawing\n", latency);
    // Within wait-reload's own 10 s. The 1 s target (docs/viewer.md) is a speed target:
    // bench/viewer-reload.sh measures it, since a wall-clock bound here fails under load.
    EXPECT_GT(latency, 0.0);
    EXPECT_LT(latency, 10.0);
    EXPECT_TRUE(has(r.out, "mine.frag")) << r.out;

    // The same pair opened directly draws what the edited file drew.
    const fs::path direct = dir / "direct";
    fs::create_directories(direct);
    const RunResult d = view(direct, "screenshot " + (direct / "shot.png").string() + "\n",
                             {"--shaders", pair("light-not-in-eye-space", "vert"),
                              pair("light-not-in-eye-space", "frag")});
    ASSERT_EQ(d.status, 0) << d.err;
    const llum::Image before = llum::readPng(dir / "before.png"),
                      after = llum::readPng(dir / "after.png"),
                      deleted = llum::readPng(dir / "deleted.png"),
                      shot = llum::readPng(direct / "shot.png");
    EXPECT_LE(compareViews(before, 0, 1, CHECK_MAX_DIFF).fractionOver, CHECK_MAX_FRACTION);
    EXPECT_GT(compareViews(after, 0, 1, 15).fractionOver, 0.05);
    // Labels aside (the file names differ), the edited view is the direct one.
    std::size_t same = 0, n = 0;
    for (int y = LABEL_ROWS; y < after.height; ++y)
        for (int x = 0; x < after.width; ++x, ++n)
            same += after.at(x, y) == shot.at(x, y);
    EXPECT_EQ(same, n);
    EXPECT_EQ(after.pixels, deleted.pixels);
    EXPECT_TRUE(has(r.out, "cannot read " + s + "/mine.frag")) << r.out;
}

// An editor's save that truncates the file and writes it a moment later (here 300 ms
// apart): the empty file in between is no version (no "empty: no shader in it"), the last
// good program draws until the new one is whole, and then the new one draws.
TEST(ViewerYoursGL, AnEditorsTruncateThenWriteIsJudgedOnceWhole) {
    const fs::path dir = freshDir("yours-truncate-then-write");
    const std::string s = dir.string();
    fs::copy_file(pair("phong", "vert"), dir / "mine.vert");
    fs::copy_file(pair("phong", "frag"), dir / "mine.frag");
    auto viewer = std::async(std::launch::async, [&] {
        return view(dir, "shaders " + s + "/mine.vert " + s + "/mine.frag\nscreenshot " + s +
                             "/before.png\nwait-reload\nscreenshot " + s + "/after.png\n");
    });
    auto waitFor = [&](const fs::path& p) {
        for (int i = 0; i < 600 && !fs::exists(p); ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        std::this_thread::sleep_for(std::chrono::milliseconds(100)); // written whole
        return fs::exists(p);
    };
    ASSERT_TRUE(waitFor(dir / "before.png"));
    std::ofstream(dir / "mine.frag", std::ios::trunc).close();
    ASSERT_EQ(fs::file_size(dir / "mine.frag"), 0u);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    writeText(dir / "mine.frag", readText(pair("light-not-in-eye-space", "frag")));
    const RunResult r = viewer.get();
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(has(r.out, "empty")) << r.out;
    EXPECT_TRUE(has(r.out, "after the change on disk")) << r.out;
    // The new program drew: the light outside eye space moves the highlight.
    EXPECT_NE(llum::readPng(dir / "before.png").pixels, llum::readPng(dir / "after.png").pixels);
}

TEST(ViewerYoursGL, TheScriptsCheckPrintsWhatLlumCheckJsonPrints) {
    const fs::path dir = freshDir("yours-check");
    const std::string vert = pair("light-not-in-eye-space", "vert"),
                      frag = pair("light-not-in-eye-space", "frag");
    const RunResult r = view(dir, "shaders " + vert + " " + frag + "\ncheck\n");
    ASSERT_EQ(r.status, 0) << r.err;
    std::string line;
    for (std::size_t at = 0, next; at < r.out.size(); at = next + 1) {
        next = r.out.find('\n', at);
        if (next == std::string::npos)
            next = r.out.size();
        if (r.out[at] == '{')
            line = r.out.substr(at, next - at);
    }
    ASSERT_FALSE(line.empty()) << r.out;
    const nlohmann::json viewed = nlohmann::json::parse(line);
    const RunResult c = runLlum({"check", "--json", vert, frag});
    ASSERT_EQ(c.status, 1) << c.err; // a failing pair
    const nlohmann::json checked = nlohmann::json::parse(c.out);
    EXPECT_EQ(viewed, checked);
    EXPECT_EQ(viewed["verdict"], "fail");
    bool named = false;
    for (const nlohmann::json& d : viewed["diagnoses"])
        named = named || d["id"] == "light-not-in-eye-space";
    EXPECT_TRUE(named) << viewed["diagnoses"].dump();
}

TEST(ViewerYoursGL, TheInspectorOnYoursGivesTheStudentsColourBesideTheReference) {
    const fs::path dir = freshDir("yours-inspect");
    const RunResult r =
        view(dir, "screenshot " + (dir / "shot.png").string() + "\ninspect 80 100 0\n",
             {"--shaders", pair("light-not-in-eye-space", "vert"),
              pair("light-not-in-eye-space", "frag")});
    ASSERT_EQ(r.status, 0) << r.err;
    const llum::Image shot = llum::readPng(dir / "shot.png");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        r.out, m,
        std::regex("yours \\(the student's program\\): (\\d+) (\\d+) (\\d+)\\nreference \\(phong, "
                   "explained below\\): (\\d+) (\\d+) (\\d+)\\ndifference yours - reference: "
                   "([-+]\\d+) ([-+]\\d+) ([-+]\\d+)")))
        << r.out;
    const glm::u8vec4 yours = shot.at(80, 100), reference = shot.at(VIEW + 80, 100);
    for (int c = 0; c < 3; ++c) {
        const int s = std::stoi(m[1 + c].str()), ref = std::stoi(m[4 + c].str());
        EXPECT_EQ(s, yours[c]) << "channel " << c; // the pixel the window shows
        // The reference explained on the CPU is the GPU's reference view within the tests'
        // tolerance.
        EXPECT_LE(std::abs(ref - int(reference[c])), 2) << "channel " << c;
        EXPECT_EQ(std::stoi(m[7 + c].str()), s - ref) << "channel " << c;
    }
    // The mistake shows at this pixel, and the explanation of the reference follows.
    EXPECT_GT(std::abs(int(yours.r) - int(reference.r)) + std::abs(int(yours.g) - int(reference.g)),
              10);
    EXPECT_TRUE(has(r.out, "triangle")) << r.out;
}

TEST(ViewerYoursGL, AFailedProbeOpensAsTheScene) {
    const fs::path dir = freshDir("yours-probe");
    const std::string s = dir.string();
    const RunResult r = view(dir,
                             "probe moving-camera\nsave " + s + "/probe.json\nscreenshot " + s +
                                 "/shot.png\nprobe no-such-probe\n",
                             {"--shaders", pair("light-not-in-eye-space", "vert"),
                              pair("light-not-in-eye-space", "frag")});
    // The last line names the probes there are, and ends the run.
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(has(r.err, "script.txt:4: probe no-such-probe: no such probe")) << r.err;
    EXPECT_TRUE(has(r.err, "moving-camera")) << r.err;
    std::ifstream in(dir / "probe.json");
    const nlohmann::json scene = nlohmann::json::parse(in);
    // docs/check.md's moving-camera probe: the camera moved, the light in the world.
    EXPECT_NEAR(scene["camera"]["eye"][0].get<double>(), 2.4, 1e-5);
    EXPECT_NEAR(scene["camera"]["eye"][2].get<double>(), 1.3, 1e-5);
    // The probe shows the mistake: the light not multiplied by view lights it elsewhere.
    EXPECT_GT(compareViews(llum::readPng(dir / "shot.png"), 0, 1, 15).fractionOver, 0.05);
}

// A light position fixed in the shader (const vec3 posFocus): once llum check has read it
// back, the reference is lit by it, and the two views agree.
TEST(ViewerYoursGL, TheReferenceIsLitByTheLightReadBackFromTheShader) {
    const fs::path dir = freshDir("yours-fixed-light");
    const std::string s = dir.string();
    const RunResult r =
        view(dir, "screenshot " + s + "/before.png\ncheck\nscreenshot " + s + "/after.png\n",
             {"--shaders", pair("const-light", "vert"), pair("const-light", "frag")});
    ASSERT_EQ(r.status, 0) << r.err;
    const Difference before = compareViews(llum::readPng(dir / "before.png"), 0, 1, CHECK_MAX_DIFF),
                     after = compareViews(llum::readPng(dir / "after.png"), 0, 1, CHECK_MAX_DIFF);
    std::printf("fixed light: %.4f of the pixels over %d/255 before the check, %.4f after (largest "
                "%d, then %d)\n",
                before.fractionOver, CHECK_MAX_DIFF, after.fractionOver, before.maxDiff,
                after.maxDiff);
    EXPECT_GT(before.fractionOver, 0.05); // the scene's light is elsewhere than the shader's
    EXPECT_LE(after.fractionOver, CHECK_MAX_FRACTION);
}

// A loop that only a far light triggers (tests/data/check/loop-at-light: posFocus.x > 10)
// passes the trial, whose probe has its light near, and is drawn; the script then moves the
// light there. The student's program runs in a process of its own: that frame waits its limit
// (FRAME_SECONDS, 2 s of CPU time), the process is killed, and the window goes on with the reference.
TEST(ViewerYoursGL, ALoopOnlyAFarLightTriggersTimesOutAndTheWindowGoesOn) {
    const std::string script = "screenshot @/good.png\nlight 0 position 20 1 1\nwait 2\n"
                               "screenshot @/far.png\ncamera orbit 10 0\nwait 1\n"
                               "screenshot @/orbit.png\n";
    auto run = [&](const fs::path& dir, const std::string& name) {
        const std::string lines = std::regex_replace(script, std::regex("@"), dir.string());
        return view(dir, lines, {"--shaders", pair(name, "vert"), pair(name, "frag")});
    };
    const fs::path dir = freshDir("yours-loop-at-light");
    const auto start = std::chrono::steady_clock::now();
    const RunResult r = run(dir, "loop-at-light");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(has(r.out, "compiled")) << r.out; // the trial drew
    EXPECT_TRUE(has(r.out, "llum view: yours: timed out: no image after 2 s")) << r.out;
    std::printf("a loop at a far light: the whole run took %.1f s\n", seconds);
    EXPECT_LT(seconds, 30.0);

    // The same lines with the correct pair: the reference sides are the same, pixel for pixel.
    const fs::path good = freshDir("yours-loop-at-light-phong");
    const RunResult g = run(good, "phong");
    ASSERT_EQ(g.status, 0) << g.err;
    EXPECT_FALSE(has(g.out, "timed out")) << g.out;
    auto img = [](const fs::path& d, const char* name) { return llum::readPng(d / name); };
    auto sameView = [](const llum::Image& a, int v, const llum::Image& b, int w) {
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < VIEW; ++x)
                if (a.at(v * VIEW + x, y) != b.at(w * VIEW + x, y))
                    return false;
        return true;
    };
    // Before the light moves, the looping pair draws as the correct one does.
    EXPECT_TRUE(sameView(img(dir, "good.png"), 0, img(good, "good.png"), 0));
    for (const char* shot : {"good.png", "far.png", "orbit.png"})
        EXPECT_TRUE(sameView(img(dir, shot), 1, img(good, shot), 1)) << shot << ": the reference";
    // The reference follows the light and the camera; yours keeps its last good image.
    EXPECT_FALSE(sameView(img(dir, "far.png"), 1, img(dir, "good.png"), 1));
    EXPECT_FALSE(sameView(img(dir, "orbit.png"), 1, img(dir, "far.png"), 1));
    EXPECT_TRUE(sameView(img(dir, "far.png"), 0, img(dir, "good.png"), 0));
    EXPECT_TRUE(sameView(img(dir, "orbit.png"), 0, img(dir, "good.png"), 0));
    // And the correct pair's yours follows both, as its reference does.
    EXPECT_FALSE(sameView(img(good, "far.png"), 0, img(good, "good.png"), 0));
    EXPECT_LE(compareViews(img(good, "orbit.png"), 0, 1, CHECK_MAX_DIFF).fractionOver,
              CHECK_MAX_FRACTION);

    // A reload starts a new process: it draws again where the light is near once more.
    const fs::path again = freshDir("yours-loop-at-light-reload");
    const RunResult a =
        view(again,
             "light 0 position 20 1 1\nwait 2\nlight 0 position 1.5 1 1\nreload\n"
             "screenshot " +
                 (again / "back.png").string() + "\n",
             {"--shaders", pair("loop-at-light", "vert"), pair("loop-at-light", "frag")});
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_TRUE(has(a.out, "timed out")) << a.out;
    EXPECT_TRUE(sameView(img(again, "back.png"), 0, img(good, "good.png"), 0));
}

namespace {

// A process's command line, its words joined by spaces (empty when it has gone).
std::string commandLine(const fs::path& proc) {
    std::string text = readText(proc / "cmdline");
    for (char& c : text)
        if (c == '\0')
            c = ' ';
    return text;
}

// The `llum-student --serve` processes whose parent's command line has `mark` in it.
std::vector<int> serversOf(const std::string& mark) {
    std::vector<int> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator("/proc", ec)) {
        const std::string name = e.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos)
            continue;
        try {
            if (!has(commandLine(e.path()), "--serve"))
                continue;
            const std::string stat = readText(e.path() / "stat"); // pid (comm) state ppid ...
            const std::size_t close = stat.rfind(')');
            const int ppid = std::stoi(stat.substr(close + 4));
            if (has(commandLine(fs::path("/proc") / std::to_string(ppid)), mark))
                out.push_back(std::stoi(name));
        } catch (const std::exception&) { // gone meanwhile
        }
    }
    return out;
}

} // namespace

// No shader crashes llvmpipe reliably, so the test kills the student's process as a crash
// would (SIGILL, which AddressSanitizer does not catch: CheckServerGL's crash test): the panel
// says so, the window goes on, and a save starts a new process.
TEST(ViewerYoursGL, ACrashOfTheStudentsProcessIsReportedAndASaveStartsANewOne) {
    const fs::path dir = freshDir("yours-crash");
    const std::string s = dir.string();
    fs::copy_file(pair("phong", "vert"), dir / "mine.vert");
    fs::copy_file(pair("phong", "frag"), dir / "mine.frag");
    auto viewer = std::async(std::launch::async, [&] {
        return view(dir, "shaders " + s + "/mine.vert " + s + "/mine.frag\nscreenshot " + s +
                             "/before.png\nwait-reload\nscreenshot " + s + "/after.png\n");
    });
    for (int i = 0; i < 600 && !fs::exists(dir / "before.png"); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::vector<int> servers = serversOf(s + "/scene.json");
    ASSERT_EQ(servers.size(), 1u);
    ASSERT_EQ(::kill(servers[0], SIGILL), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));          // a few frames notice it
    writeText(dir / "mine.frag", readText(pair("phong", "frag")) + "\n"); // a save
    const RunResult r = viewer.get();
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(has(r.out, "llum view: yours: the driver crashed (signal 4)")) << r.out;
    EXPECT_TRUE(has(r.out, "after the change on disk")) << r.out; // the save drew again
    const llum::Image before = llum::readPng(dir / "before.png"),
                      after = llum::readPng(dir / "after.png");
    EXPECT_EQ(before.pixels, after.pixels); // the new process draws what the old one drew
}

// ---- The trace in the viewer (issue 21 §4), the stage and a model alone (issue 25 item 1),
// ---- an inspection kept up to date (issue 25 item 2).

namespace {

// The traces in a viewer's (or llum explain's) stdout, in order: each from "trace of pixel" to
// its "the reference's colour there" line, included.
std::vector<std::string> traces(const std::string& out) {
    std::vector<std::string> found;
    for (std::size_t at = out.find("trace of pixel"); at != std::string::npos;
         at = out.find("trace of pixel", at + 1)) {
        const std::size_t end = out.find("the reference's colour there", at);
        if (end == std::string::npos)
            break;
        found.push_back(out.substr(at, out.find('\n', end) - at + 1));
    }
    return found;
}

// The value line of `name` in a trace ("  L = (0.92979, 0.350677, 0.111875)   = L (SCO)").
std::string valueLine(const std::string& trace, const std::string& name) {
    std::smatch m;
    const std::regex line("\\n      \\|   " + name + " = ([^\\n]*)");
    return std::regex_search(trace, m, line) ? m[1].str() : "";
}

// The 8-bit pixel the trace says the program drew.
std::optional<glm::ivec3> drawnBytes(const std::string& trace) {
    std::smatch m;
    if (!std::regex_search(trace, m,
                           std::regex("matches the drawn pixel: bit for bit in float, byte for "
                                      "byte in the image \\((\\d+), (\\d+), (\\d+)\\)")))
        return std::nullopt;
    return glm::ivec3(std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]));
}

// `llum explain` on the tests' scene at one view's size, the pair traced: the CLI's own trace.
std::string cliTrace(const fs::path& scene, const std::string& name, int x, int y) {
    const RunResult r =
        runLlum({"explain", scene.string(), "--width", std::to_string(VIEW), "--height",
                 std::to_string(VIEW), "--pixel", std::to_string(x) + "," + std::to_string(y),
                 "--no-gpu", "--shaders", pair(name, "vert"), pair(name, "frag")});
    EXPECT_EQ(r.status, 0) << r.err;
    const std::vector<std::string> t = traces(r.out);
    return t.empty() ? "" : t[0];
}

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// "llum view: the trace took 0.85 s (0.31 s of CPU)" lines, in order: (seconds, CPU seconds).
std::vector<std::pair<double, double>> traceTimes(const std::string& out) {
    std::vector<std::pair<double, double>> s;
    const std::regex took("llum view: the trace took ([0-9.]+) s \\(([0-9.]+) s of CPU\\)");
    for (auto it = std::sregex_iterator(out.begin(), out.end(), took); it != std::sregex_iterator();
         ++it)
        s.emplace_back(std::stod((*it)[1].str()), std::stod((*it)[2].str()));
    return s;
}

} // namespace

// A click on the yours view traces the student's own program at that pixel, in a process of
// its own: the inspector's text (a script's stdout) has the student's source with its values,
// each named by the reference quantity it equals, and says the traced colour is the drawn
// pixel; that pixel is the one the window shows, and the trace is `llum explain --shaders`'s.
TEST(ViewerYoursGL, AnInspectionOfYoursTracesTheStudentsProgramAtThatPixel) {
    const fs::path dir = freshDir("yours-trace");
    const RunResult r =
        view(dir, "screenshot " + (dir / "shot.png").string() + "\ninspect 100 70 0\n",
             {"--shaders", pair("phong", "vert"), pair("phong", "frag")});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<std::string> t = traces(r.out);
    ASSERT_EQ(t.size(), 1u) << r.out;
    EXPECT_TRUE(has(t[0], "trace of pixel 100,70 (row 0 at the top): object 0")) << t[0];
    EXPECT_TRUE(has(t[0], "fragment stage, " + pair("phong", "frag"))) << t[0]; // its own name
    EXPECT_TRUE(has(valueLine(t[0], "L"), "= L (SCO)")) << t[0];
    EXPECT_TRUE(has(valueLine(t[0], "NSCO_norm"), "= N (SCO)")) << t[0];
    const std::optional<glm::ivec3> drawn = drawnBytes(t[0]);
    ASSERT_TRUE(drawn) << t[0];
    // The trace comes first, then the student's colour beside the reference's, explained.
    EXPECT_LT(r.out.find("trace of pixel"), r.out.find("yours (the student's program)"));
    EXPECT_TRUE(has(r.out, "yours (the student's program): " + std::to_string(drawn->x) + " " +
                               std::to_string(drawn->y) + " " + std::to_string(drawn->z)))
        << r.out;
    const llum::Image shot = llum::readPng(dir / "shot.png");
    const glm::u8vec4 shown = shot.at(100, 70);
    EXPECT_EQ(glm::ivec3(shown.r, shown.g, shown.b), *drawn);
    EXPECT_GT(drawn->x, 40); // a lit pixel, not the background
    // Bit for bit what `llum explain --shaders` traces on the same scene at the view's size.
    EXPECT_EQ(t[0], cliTrace(dir / "scene.json", "phong", 100, 70));
    const auto took = traceTimes(r.out);
    ASSERT_EQ(took.size(), 1u) << r.out;
    std::printf("the trace of one pixel in the viewer: %.2f s, %.2f s of CPU (a process of llum "
                "explain)\n",
                took[0].first, took[0].second);
    EXPECT_LT(took[0].second, 3.0);
}

// Whatever an inspected pixel depends on recomputes it (issue 25 item 2): the explanation
// after `shading phong` is what a fresh inspection gives (ViewerTest checks the lights, the
// material, the camera, the normals and the program the same way, without a window).
TEST(ViewerYoursGL, AnInspectionFollowsTheShading) {
    const fs::path dir = freshDir("yours-inspect-again");
    const RunResult ref = view(
        dir,
        "split off\nshading gouraud\ninspect 240 70\nshading phong\ninspector\ninspect 240 70\n");
    ASSERT_EQ(ref.status, 0) << ref.err;
    std::vector<std::string> e;
    for (std::size_t at = ref.out.find("pixel 240,70 (row 0 at the top), shading");
         at != std::string::npos;) {
        const std::size_t next = ref.out.find("pixel 240,70 (row 0 at the top), shading", at + 1);
        e.push_back(ref.out.substr(at, next == std::string::npos ? next : next - at));
        at = next;
    }
    ASSERT_EQ(e.size(), 3u) << ref.out;
    EXPECT_TRUE(has(e[0], "shading gouraud")) << e[0];
    EXPECT_TRUE(has(e[1], "shading phong")) << e[1];
    EXPECT_EQ(e[1], e[2]); // the inspector after the change is a fresh inspection
    EXPECT_TRUE(has(e[1], "interpolated N")) << e[1];
    EXPECT_FALSE(has(e[0], "interpolated N")) << e[0];
}

// A yours view's trace is run again after a light moved and after another program was opened,
// each what a fresh trace gives.
TEST(ViewerYoursGL, ATraceOfYoursFollowsTheLightsAndTheProgram) {
    const fs::path yours = freshDir("yours-trace-again");
    const RunResult r = view(yours,
                             "inspect 100 70 0\nlight 0 position -1.5 1 1\ninspector\n"
                             "shaders " +
                                 pair("light-not-in-eye-space", "vert") + " " +
                                 pair("light-not-in-eye-space", "frag") + "\ninspector\n",
                             {"--shaders", pair("phong", "vert"), pair("phong", "frag")});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<std::string> t = traces(r.out);
    ASSERT_EQ(t.size(), 3u) << r.out;
    // The light moved: L is another, still the reference's; the trace is the CLI's of the
    // scene with the light there.
    const std::string before = valueLine(t[0], "L"), after = valueLine(t[1], "L");
    EXPECT_TRUE(has(after, "= L (SCO)")) << t[1];
    EXPECT_NE(before, after);
    std::string moved = readText(yours / "scene.json");
    moved.replace(moved.find("[1.5, 1.0, 1.0]"), 15, "[-1.5, 1, 1]");
    writeText(yours / "moved.json", moved);
    EXPECT_EQ(t[1], cliTrace(yours / "moved.json", "phong", 100, 70));
    // Another program: its trace, its own files; the light not multiplied by view departs.
    EXPECT_TRUE(has(t[2], "fragment stage, " + pair("light-not-in-eye-space", "frag"))) << t[2];
    EXPECT_EQ(t[2], cliTrace(yours / "moved.json", "light-not-in-eye-space", 100, 70));
    EXPECT_TRUE(has(t[2], ">>>")) << t[2];
}

// `watch L`: the yours view is the variable's false-colour image, byte for byte what `llum
// render --shaders --watch L` gives for the same scene at the view's size; `watch off` brings
// the program's own image back.
TEST(ViewerYoursGL, WatchShowsTheVariableAsLlumRenderDrawsIt) {
    const fs::path dir = freshDir("yours-watch");
    const std::string s = dir.string();
    const RunResult r = view(dir,
                             "screenshot " + s + "/before.png\nwatch L\nscreenshot " + s +
                                 "/watch.png\nwatch shine@39\nscreenshot " + s +
                                 "/shine.png\nwatch off\nscreenshot " + s + "/after.png\n",
                             {"--shaders", pair("phong", "vert"), pair("phong", "frag")});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(has(r.out, "llum view: watching L (vec3)")) << r.out;
    EXPECT_TRUE(has(r.out, "llum view: watching shine (float)")) << r.out;
    auto cli = [&](const std::string& spec, const std::string& name) {
        const RunResult c =
            runLlum({"render", (dir / "scene.json").string(), "--width", std::to_string(VIEW),
                     "--height", std::to_string(VIEW), "--shaders", pair("phong", "vert"),
                     pair("phong", "frag"), "--watch", spec, "-o", (dir / name).string()});
        EXPECT_EQ(c.status, 0) << c.err;
        return llum::readPng(dir / name);
    };
    for (const auto& [shot, spec] : {std::pair{"watch.png", "L"}, {"shine.png", "shine@39"}}) {
        const llum::Image viewed = llum::readPng(dir / shot),
                          rendered = cli(spec, std::string(spec) + ".png");
        // The CLI's image, and the reference's quantity beside it when one matches (L: L (SCO)).
        ASSERT_TRUE(rendered.width == VIEW || rendered.width == 2 * VIEW + 4) << rendered.width;
        std::size_t same = 0, n = 0, coloured = 0;
        for (int y = LABEL_ROWS; y < VIEW; ++y)
            for (int x = 0; x < VIEW; ++x, ++n) {
                same += viewed.at(x, y) == rendered.at(x, y);
                coloured += viewed.at(x, y) != viewed.at(0, VIEW - 1);
            }
        EXPECT_EQ(same, n) << shot << ": the yours side below its label is llum render's image";
        EXPECT_GT(coloured, n / 10) << shot;
        // The reference side is the reference still.
        EXPECT_NE(viewed.pixels, llum::readPng(dir / "before.png").pixels);
    }
    EXPECT_EQ(llum::readPng(dir / "before.png").pixels, llum::readPng(dir / "after.png").pixels);
}

// A loop that only a far light triggers, at the inspected pixel: the trace is killed at its
// deadline and says so, within a few seconds, and the window goes on.
TEST(ViewerYoursGL, ATraceThatLoopsTimesOutAndTheWindowGoesOn) {
    const fs::path dir = freshDir("yours-trace-loop");
    const std::string s = dir.string();
    const auto start = std::chrono::steady_clock::now();
    const RunResult r =
        view(dir,
             "light 0 position 20 1 1\nwait 2\nscreenshot " + s +
                 "/far.png\ninspect 80 60 0\ncamera orbit 10 0\nscreenshot " + s + "/orbit.png\n",
             {"--shaders", pair("loop-at-light", "vert"), pair("loop-at-light", "frag")});
    const double seconds = secondsSince(start);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(has(r.out, "yours: the trace timed out: no answer after 3 s of computing"))
        << r.out;
    const auto took = traceTimes(r.out);
    ASSERT_EQ(took.size(), 1u) << r.out;
    std::printf("a trace that loops: killed after %.2f s (%.2f s of CPU); the whole run took %.1f "
                "s\n",
                took[0].first, took[0].second, seconds);
    EXPECT_GE(took[0].second, 3.0);
    EXPECT_LT(took[0].second, 3.5); // killed within a poll or two of its limit
    EXPECT_LT(took[0].first, 20.0);
    // The reference's explanation follows it, and the window goes on: the orbit redraws.
    EXPECT_TRUE(has(r.out, "reference (phong, explained below)")) << r.out;
    const llum::Image far = llum::readPng(dir / "far.png"),
                      orbit = llum::readPng(dir / "orbit.png");
    std::size_t moved = 0;
    for (int y = LABEL_ROWS; y < VIEW; ++y)
        for (int x = 0; x < VIEW; ++x)
            moved += far.at(VIEW + x, y) != orbit.at(VIEW + x, y);
    EXPECT_GT(moved, 100u);
    EXPECT_LT(seconds, 30.0);
}

namespace {

// A view's label as the viewer draws it into a screenshot (docs/viewer.md): a black box at
// (4, 24) with 2 pixels around white BitmapFont text, scale 1 in views < 480 wide, clipped.
bool hasLabel(const llum::Image& shot, int v, const std::string& label) {
    llum::Image box(VIEW, LABEL_ROWS);
    for (int y = 0; y < box.height; ++y)
        for (int x = 0; x < box.width; ++x)
            box.set(x, y, shot.at(v * VIEW + x, y));
    llum::Image expected = box;
    const llum::BitmapFont font(1);
    for (int y = 24; y < 24 + font.height(label) + 4 && y < box.height; ++y)
        for (int x = 4; x < 4 + font.width(label) + 4 && x < box.width; ++x)
            expected.set(x, y, {0, 0, 0, 255});
    font.draw(expected, 6, 26, label, glm::vec3(1.0f));
    return expected.pixels == box.pixels;
}

// The viewer on a model alone (framed and lit from the eye, as `llum render MODEL`).
RunResult viewModel(const fs::path& dir, const std::string& model, const std::string& script,
                    const std::string& name) {
    writeText(dir / "script.txt", script + "quit\n");
    return runLlum({"view", model, "--size", "480x160", "--script", (dir / "script.txt").string(),
                    "--shaders", pair(name, "vert"), pair(name, "frag")});
}

} // namespace

// Issue 25 item 1, a scene file: a correct Gouraud pair is drawn beside a gouraud reference
// once llum check has read its stage, the label says so, and the two agree within llum
// check's tolerance (beside phong they did not).
TEST(ViewerYoursGL, TheReferenceFollowsTheStudentsStageOnASceneFile) {
    const fs::path dir = freshDir("yours-stage-scene");
    const std::string s = dir.string();
    const RunResult r =
        view(dir, "screenshot " + s + "/before.png\ncheck\nscreenshot " + s + "/after.png\n",
             {"--shaders", pair("gouraud", "vert"), pair("gouraud", "frag")});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(
        has(r.out, "llum view: the reference follows your program's stage: per-vertex, so gouraud"))
        << r.out;
    EXPECT_TRUE(has(r.out, "\"stage\":\"per-vertex\"")) << r.out;
    const llum::Image before = llum::readPng(dir / "before.png"),
                      after = llum::readPng(dir / "after.png");
    const Difference b = compareViews(before, 0, 1, CHECK_MAX_DIFF),
                     a = compareViews(after, 0, 1, CHECK_MAX_DIFF);
    std::printf("a gouraud pair beside phong: %.4f of the pixels over %d/255 (largest %d); beside "
                "gouraud: %.4f (largest %d)\n",
                b.fractionOver, CHECK_MAX_DIFF, b.maxDiff, a.fractionOver, a.maxDiff);
    EXPECT_GT(b.fractionOver, CHECK_MAX_FRACTION);
    EXPECT_LE(a.fractionOver, CHECK_MAX_FRACTION);
    EXPECT_TRUE(hasLabel(after, 1, "1: gouraud (your stage), vertex normals, phong R.v"));
    EXPECT_TRUE(hasLabel(before, 1, "1: phong, vertex normals, phong R.v"));
}

// Issue 25 item 1, a model alone, lit from the eye: the student's light uniform gets the
// position the reference's light has, in the space the pair expects: a pair that takes it in
// the world (posFocus, times view in the shader), one that takes it in SCO (posFocusSCO), and
// a Gouraud pair once its stage is read, each look like their reference.
TEST(ViewerYoursGL, ACorrectPairLooksLikeItsReferenceOnAModelAlone) {
    const std::string model = std::string(LLUM_TEST_DATA_DIR) + "/teapot-patches.obj";
    for (const auto& [name, script] :
         {std::pair{"phong", ""}, {"names-sco", ""}, {"gouraud", "check\n"}}) {
        const fs::path dir = freshDir(std::string("yours-model-") + name);
        const RunResult r = viewModel(
            dir, model, std::string(script) + "screenshot " + (dir / "shot.png").string() + "\n",
            name);
        ASSERT_EQ(r.status, 0) << name << ": " << r.err;
        const llum::Image shot = llum::readPng(dir / "shot.png");
        const Difference d = compareViews(shot, 0, 1, CHECK_MAX_DIFF);
        std::size_t lit = 0;
        for (int y = LABEL_ROWS; y < shot.height; ++y)
            for (int x = 0; x < VIEW; ++x)
                lit += shot.at(x, y).r > 60;
        std::printf("%s on a model alone: %.4f of the pixels over %d/255 (largest %d), %zu lit\n",
                    name, d.fractionOver, CHECK_MAX_DIFF, d.maxDiff, lit);
        EXPECT_LE(d.fractionOver, CHECK_MAX_FRACTION) << name << ", largest " << d.maxDiff;
        EXPECT_GT(lit, 1000u) << name << ": the teapot is lit, not black";
    }
}
