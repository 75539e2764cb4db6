// The command line on model files from the wild (issue 11): notes, --normals, --two-sided,
// output extensions, materials kept by `llum normals`.
#include "CliRun.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using namespace llum::test;

namespace {

fs::path data(const std::string& name) {
    return fs::path(LLUM_TEST_DATA_DIR) / name;
}

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

TEST(CliModels, InsideOutModelAloneSaysSoOnce) {
    const fs::path dir = freshDir("models-inside-out");
    const RunResult r =
        runLlum({"render", data("tetra-inside-out.off").string(), "-o", (dir / "t.png").string(),
                 "--width", "32", "--height", "32", "--backend", "cpu"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(count(r.err, "llum: note:"), 1) << r.err;
    EXPECT_EQ(count(r.err, "inside out"), 1) << r.err;
    // stderr is a pipe here, not a terminal: no progress (SPEC §4).
    EXPECT_EQ(r.err.find("loading"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(dir / "t.png"));
}

TEST(CliModels, WrongOutputExtensionIsAUsageErrorAndWritesNothing) {
    const fs::path dir = freshDir("models-extensions");
    for (const char* out : {"t.bmp", "t", "t.png.txt"}) {
        const RunResult r = runLlum(
            {"render", data("tetra.off").string(), "-o", (dir / out).string(), "--backend", "cpu"});
        EXPECT_EQ(r.status, 2) << out << ": " << r.err;
        EXPECT_EQ(r.err.rfind("llum: error:", 0), 0u) << r.err;
    }
    const RunResult n =
        runLlum({"normals", data("tetra.off").string(), "-o", (dir / "t.stl").string()});
    EXPECT_EQ(n.status, 2) << n.err;
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(CliModels, NormalsWritesPlyAsPly) {
    const fs::path dir = freshDir("models-ply");
    const RunResult r =
        runLlum({"normals", data("pyramid.ply").string(), "-o", (dir / "p.ply").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string bytes = readText(dir / "p.ply");
    EXPECT_EQ(bytes.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
    // And llum reads it back (its normals as the file's).
    const RunResult again =
        runLlum({"render", (dir / "p.ply").string(), "-o", (dir / "p.png").string(), "--normals",
                 "file", "--width", "16", "--height", "16", "--backend", "cpu"});
    EXPECT_EQ(again.status, 0) << again.err;
}

TEST(CliModels, NormalsKeepsMaterials) {
    const fs::path dir = freshDir("models-materials");
    const RunResult r =
        runLlum({"normals", data("seam.obj").string(), "-o", (dir / "s.obj").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string obj = readText(dir / "s.obj");
    EXPECT_NE(obj.find("mtllib s.mtl\n"), std::string::npos) << obj;
    EXPECT_EQ(count(obj, "usemtl "), 2) << obj;
    const std::string mtl = readText(dir / "s.mtl");
    EXPECT_NE(mtl.find("Kd 0.800000012 0 0\n"), std::string::npos) << mtl;
    EXPECT_NE(mtl.find("Kd 0 0 0.800000012\n"), std::string::npos) << mtl;
    // The file's own names (seam.obj: usemtl red, then blue), each with its values.
    EXPECT_NE(obj.find("usemtl red\n"), std::string::npos) << obj;
    EXPECT_LT(obj.find("usemtl red\n"), obj.find("usemtl blue\n")) << obj;
    EXPECT_EQ(obj.find("material_"), std::string::npos) << obj;
    EXPECT_NE(mtl.find("newmtl red\nKa 0.100000001 0 0\nKd 0.800000012 0 0\n"), std::string::npos)
        << mtl;
    EXPECT_NE(mtl.find("newmtl blue\nKa 0 0 0.100000001\nKd 0 0 0.800000012\n"), std::string::npos)
        << mtl;
    EXPECT_EQ(mtl.rfind("# written by llum ", 0), 0u) << mtl;
}

TEST(CliModels, NormalsNeverOverwritesAnMtlItDidNotWrite) {
    const fs::path dir = freshDir("models-foreign-mtl");
    // The model's own pair, copied: writing over seam.obj would replace its seam.mtl.
    fs::copy_file(data("seam.obj"), dir / "seam.obj");
    fs::copy_file(data("seam.mtl"), dir / "seam.mtl");
    const std::string before = readText(dir / "seam.mtl"), obj = readText(dir / "seam.obj");
    const RunResult r =
        runLlum({"normals", (dir / "seam.obj").string(), "-o", (dir / "seam.obj").string()});
    expectError(r, 1, {(dir / "seam.mtl").string() + ": exists and was not written by llum"});
    EXPECT_EQ(readText(dir / "seam.mtl"), before);
    EXPECT_EQ(readText(dir / "seam.obj"), obj);
    // One that llum wrote is replaced: the second run writes it again.
    for (int run = 0; run < 2; ++run) {
        const RunResult again =
            runLlum({"normals", (dir / "seam.obj").string(), "-o", (dir / "out.obj").string()});
        EXPECT_EQ(again.status, 0) << again.err;
    }
    EXPECT_NE(readText(dir / "out.mtl").find("newmtl blue\n"), std::string::npos);
}

TEST(CliModels, NormalsOptionAndTwoSidedAreTaken) {
    const fs::path dir = freshDir("models-options");
    RunResult r = runLlum({"render", data("tetra.off").string(), "-o", (dir / "t.png").string(),
                           "--normals", "file", "--backend", "cpu"});
    EXPECT_EQ(r.status, 1) << r.err; // the file has none
    EXPECT_NE(r.err.find("no normals"), std::string::npos) << r.err;
    r = runLlum({"render", data("tetra.off").string(), "-o", (dir / "t.png").string(), "--normals",
                 "sideways", "--backend", "cpu"});
    EXPECT_EQ(r.status, 2) << r.err;
    r = runLlum({"render", data("tetra.off").string(), "-o", (dir / "t.png").string(),
                 "--two-sided", "--normals", "face", "--width", "16", "--height", "16", "--backend",
                 "cpu"});
    EXPECT_EQ(r.status, 0) << r.err;
}

} // namespace

namespace {

TEST(CliModels, AnOutputFolderThatCannotBeWrittenIsOneError) {
    const fs::path dir = freshDir("models-unwritable");
    for (const char* out : {"missing/p.ply", "missing/p.obj"}) {
        const RunResult r =
            runLlum({"normals", data("seam.obj").string(), "-o", (dir / out).string()});
        EXPECT_EQ(r.status, 1) << r.err;
        EXPECT_EQ(r.err.rfind("llum: error:", 0), 0u) << r.err;
        EXPECT_EQ(count(r.err, "\n"), 1) << r.err;
        EXPECT_NE(r.err.find((dir / "missing").string()), std::string::npos) << r.err;
    }
    EXPECT_TRUE(fs::is_empty(dir));
}

} // namespace

namespace {

TEST(CliModels, AnObjThatCannotBeWrittenLeavesNoMtl) {
    const fs::path dir = freshDir("models-no-stray-mtl");
    fs::create_directories(dir / "s.obj"); // the output is a folder: the .obj cannot be written
    const RunResult r =
        runLlum({"normals", data("seam.obj").string(), "-o", (dir / "s.obj").string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "s.mtl"));
}

} // namespace
