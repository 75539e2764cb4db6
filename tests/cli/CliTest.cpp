// The CLI's paths that need no OpenGL, driven through the binary.
#include "cli/CliRun.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

using namespace llum::test;
namespace fs = std::filesystem;

TEST(Cli, VersionAndHelp) {
    const RunResult v = runLlum({"--version"});
    EXPECT_EQ(v.status, 0);
    EXPECT_NE(v.out.find("llum 0.1.0"), std::string::npos) << v.out;
    const RunResult h = runLlum({"--help"});
    EXPECT_EQ(h.status, 0);
    for (const char* sub : {"render", "compare", "explain", "normals"})
        EXPECT_NE(h.out.find(sub), std::string::npos) << h.out;
#ifdef LLUM_HAS_GL
    for (const char* sub : {"check", "bench", "demo", "figures", "experiment"})
        EXPECT_NE(h.out.find(sub), std::string::npos) << h.out;
#else
    EXPECT_EQ(h.out.find("figures"), std::string::npos) << "a command that needs OpenGL";
#endif
}

TEST(Cli, AMistypedCommandGetsTheNearestOne) {
    expectError(runLlum({"rendr", "scene.json"}), 2,
                {"unknown command \"rendr\"", "(did you mean \"render\"?)", "see llum --help"});
    expectError(runLlum({"nromals"}), 2, {"(did you mean \"normals\"?)"});
    // Nothing near: no guess.
    const RunResult far = runLlum({"xyz"});
    expectError(far, 2, {"unknown command \"xyz\""});
    EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
}

TEST(Cli, HelpShowsNoParserInternals) {
    const RunResult h = runLlum({"normals", "--help"});
    EXPECT_EQ(h.status, 0);
    EXPECT_NE(h.out.find("--weighting uniform|area|angle"), std::string::npos) << h.out;
    for (const char* internal : {"ENUM", "->", "value in {"})
        EXPECT_EQ(h.out.find(internal), std::string::npos) << internal << " in: " << h.out;
}

TEST(Cli, SceneErrorsReadAsSentences) {
    const fs::path dir = freshDir("scene-errors");
    writeText(dir / "v.json", R"({"version": 2})");
    expectError(runLlum({"render", (dir / "v.json").string(), "-o", (dir / "v.png").string(),
                         "--backend", "cpu"}),
                1, {"version: must be 1, got 2"});
    writeText(dir / "t.json",
              R"({"objects": [{"primitive": "quad", "transform": {"translate": [0, 1, 0]}}]})");
    expectError(runLlum({"render", (dir / "t.json").string(), "-o", (dir / "t.png").string(),
                         "--backend", "cpu"}),
                1, {"objects[0].transform: must be a list of steps"});
}

TEST(Cli, NormalsWritesOneNormalPerWeldedVertexOrPerCorner) {
    const fs::path dir = freshDir("normals");
    // A cube with 8 shared positions and 12 triangles, outward counter-clockwise.
    writeText(dir / "cube.obj", "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
                                "v -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                                "f 5 6 7\nf 5 7 8\nf 2 1 4\nf 2 4 3\nf 6 2 3\nf 6 3 7\n"
                                "f 1 5 8\nf 1 8 4\nf 8 7 3\nf 8 3 4\nf 1 2 6\nf 1 6 5\n");
    RunResult r = runLlum({"normals", (dir / "cube.obj").string(), "-o",
                           (dir / "smooth.obj").string(), "--weighting", "angle"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream text(readText(dir / "smooth.obj"));
    int v = 0, vn = 0, f = 0;
    for (std::string line; std::getline(text, line);) {
        std::istringstream in(line);
        std::string tag;
        in >> tag;
        if (tag == "v") {
            ++v;
        } else if (tag == "vn") {
            ++vn;
            // Angle weighting at a cube corner: three faces, 90° each: (±1, ±1, ±1) / sqrt 3.
            float x, y, z;
            in >> x >> y >> z;
            for (float c : {x, y, z})
                EXPECT_NEAR(std::abs(c), 1 / std::sqrt(3.0f), 1e-6f) << line;
        } else if (tag == "f") {
            ++f;
            std::string a;
            for (int k = 0; k < 3; ++k) {
                in >> a;
                const std::size_t s = a.find("//");
                ASSERT_NE(s, std::string::npos) << line;
                EXPECT_EQ(a.substr(0, s), a.substr(s + 2)) << line; // welded: same index
            }
        }
    }
    EXPECT_EQ(v, 8);
    EXPECT_EQ(vn, 8);
    EXPECT_EQ(f, 12);

    r = runLlum({"normals", (dir / "cube.obj").string(), "-o", (dir / "faces.obj").string(),
                 "--normals", "face"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string faces = readText(dir / "faces.obj");
    std::size_t vnFaces = 0;
    for (std::size_t p = 0; (p = faces.find("\nvn ", p)) != std::string::npos; ++p)
        ++vnFaces;
    EXPECT_EQ(vnFaces, 36u); // one per corner
}
