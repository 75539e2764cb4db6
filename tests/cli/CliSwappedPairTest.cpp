// A pair given the wrong way round on the command line: check and render say the files are
// swapped, in one line naming both and the order to give them in, before any compiling (no
// driver log about the other stage's built-ins), and write nothing.
#include "cli/CliRun.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace llum::test;
namespace fs = std::filesystem;

namespace {

std::string pair(const char* file) {
    return (fs::path(LLUM_TEST_DATA_DIR) / "check" / "phong" / file).string();
}

// `status`: check's for a file it cannot take (2), render's for any bad input (1).
void expectSwapped(const RunResult& r, int status) {
    const std::string vert = pair("student.vert"), frag = pair("student.frag");
    expectError(r, status,
                {"the files are swapped: " + vert + " writes gl_Position (a vertex shader) and " +
                 frag + " writes FragColor (a fragment shader): give the vertex shader first (" +
                 vert + " " + frag + ")"});
    // The noise words are looked for outside the two paths, which may hold any of them (a
    // checkout under /work/main/ does).
    std::string words = r.err;
    for (const std::string& path : {vert, frag})
        for (std::size_t at; (at = words.find(path)) != std::string::npos;)
            words.erase(at, path.size());
    for (const char* noise : {"compile", "undeclared", "main"})
        EXPECT_EQ(words.find(noise), std::string::npos) << noise << " in: " << r.err;
}

} // namespace

TEST(CliSwappedPair, CheckSaysTheFilesAreSwapped) {
    const RunResult r = runLlum({"check", pair("student.frag"), pair("student.vert")});
    expectSwapped(r, 2);
    EXPECT_EQ(r.out, "");
}

TEST(CliSwappedPair, RenderSaysTheFilesAreSwappedAndWritesNothing) {
    const fs::path dir = freshDir("swapped-render");
    const RunResult r = runLlum({"render", "default", "--shaders", pair("student.frag"),
                                 pair("student.vert"), "-o", (dir / "out.png").string()});
    expectSwapped(r, 1);
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(CliSwappedPair, TheRightOrderStillChecks) {
    const RunResult r = runLlum({"check", pair("student.vert"), pair("student.frag")});
    EXPECT_EQ(r.status, 0) << r.err;
}
