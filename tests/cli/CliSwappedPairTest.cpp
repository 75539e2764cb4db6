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

TEST(CliSwappedPair, ABatchGivesASwappedSubmissionAnErrorRowThatSaysSo) {
    // Two students: one pair as it should be, one whose .vert holds the fragment shader and
    // whose .frag the vertex shader. The swapped one is an error row with the one line, by the
    // names the teacher knows; the other passes; the batch goes on.
    const fs::path dir = freshDir("swapped-batch");
    const fs::path subs = dir / "submissions";
    fs::create_directories(subs / "ok");
    fs::create_directories(subs / "swapped");
    for (const char* f : {"student.vert", "student.frag"})
        fs::copy_file(pair(f), subs / "ok" / f);
    fs::copy_file(pair("student.frag"), subs / "swapped" / "student.vert");
    fs::copy_file(pair("student.vert"), subs / "swapped" / "student.frag");
    const RunResult r =
        runLlum({"check", "--batch", subs.string(), "--out", (dir / "report").string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("1 of 2 submissions pass"), std::string::npos) << r.out << r.err;
    const std::string csv = readText(dir / "report" / "report.csv");
    EXPECT_NE(csv.find("ok,pass,yes,per-fragment"), std::string::npos) << csv;
    // The error column: after the empty diagnoses, probes and variant, before the images.
    const std::string start = "\nswapped,error,no,,,,", end = ",students/swapped,";
    const std::size_t row = csv.find(start);
    ASSERT_NE(row, std::string::npos) << csv;
    const std::size_t to = csv.find(end, row);
    ASSERT_NE(to, std::string::npos) << csv;
    const std::string line = csv.substr(row + start.size(), to - row - start.size());
    EXPECT_NE(line.find("the files are swapped: "), std::string::npos) << line;
    EXPECT_NE(line.find("student.frag writes gl_Position (a vertex shader) and "),
              std::string::npos)
        << line;
    EXPECT_NE(line.find("student.vert writes FragColor (a fragment shader)"), std::string::npos)
        << line;
    for (const char* noise : {"compile", "undeclared"})
        EXPECT_EQ(line.find(noise), std::string::npos) << noise << " in: " << line;
    // By the names the teacher knows, every time: no path of the scratch copies.
    EXPECT_EQ(line.find(subs.string()), std::string::npos) << line;
}
