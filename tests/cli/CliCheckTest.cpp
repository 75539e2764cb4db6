// `llum check` driven through the binary: exit status, text and JSON, timeout, batch.
#include "cli/CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>

using namespace llum::test;
namespace fs = std::filesystem;

namespace {

std::string pair(const std::string& name, const char* file) {
    return (fs::path(LLUM_TEST_DATA_DIR) / "check" / name / file).string();
}

std::vector<std::string> checkArgs(const std::string& name) {
    return {"check", pair(name, "student.vert"), pair(name, "student.frag")};
}

} // namespace

TEST(CliCheck, CorrectPairExitsZero) {
    const RunResult r = runLlum(checkArgs("phong"));
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("posFocus     <- posFocus (vec3)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("per-fragment"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("result: pass"), std::string::npos) << r.out;
}

TEST(CliCheck, JsonNamesTheMistake) {
    const fs::path out = freshDir("check-json");
    std::vector<std::string> args = checkArgs("gouraud-light-not-in-eye-space");
    args.insert(args.end(), {"--json", "--out", out.string()});
    const RunResult r = runLlum(args);
    EXPECT_EQ(r.status, 1) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["passed"].get<bool>());
    ASSERT_GE(j["diagnoses"].size(), 2u) << r.out;
    EXPECT_EQ(j["diagnoses"][0]["id"], "per-vertex");
    EXPECT_EQ(j["diagnoses"][1]["id"], "light-not-in-eye-space");
    EXPECT_GT(j["diagnoses"][1]["confidence"].get<double>(), 0.2);
    bool failed = false;
    for (const auto& p : j["probes"]) {
        failed |= p["status"] == "fail";
        if (p.contains("diff_image"))
            EXPECT_TRUE(fs::exists(p["diff_image"].get<std::string>()));
    }
    EXPECT_TRUE(failed);
}

TEST(CliCheck, CompileErrorNamesTheStudentsFileAndLine) {
    const RunResult r = runLlum(checkArgs("compile-error"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.out.find("student.frag:13"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("compile-error"), std::string::npos) << r.out;
}

TEST(CliCheck, InfiniteLoopTimesOut) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::string> args = checkArgs("infinite-loop");
    args.insert(args.end(), {"--timeout", "1", "--json"});
    const RunResult r = runLlum(args);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              60.0);
    EXPECT_EQ(r.status, 1) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["probes"][0]["status"], "timeout");
    bool timeout = false;
    for (const auto& d : j["diagnoses"])
        timeout |= d["id"] == "timeout";
    EXPECT_TRUE(timeout) << r.out;
}

TEST(CliCheck, UsageAndUnreadableFilesExitTwo) {
    RunResult r = runLlum({"check"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("llum: error:", 0), 0u) << r.err;
    r = runLlum({"check", "/nonexistent.vert", pair("phong", "student.frag")});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("llum: error: cannot read /nonexistent.vert", 0), 0u) << r.err;
    r = runLlum({"check", pair("phong", "student.vert"), pair("phong", "student.frag"), "--names",
                 "/nonexistent.json"});
    EXPECT_EQ(r.status, 2) << r.err;
    r = runLlum({"check", "--batch", "/nonexistent-dir"});
    EXPECT_EQ(r.status, 2) << r.err;
}

TEST(CliCheck, BatchWritesCsvAndHtml) {
    const fs::path dir = freshDir("check-batch");
    for (const char* name : {"phong", "normal-matrix", "compile-error"}) {
        fs::create_directories(dir / "submissions" / name);
        for (const char* f : {"student.vert", "student.frag"})
            fs::copy_file(pair(name, f), dir / "submissions" / name / f);
    }
    fs::create_directories(dir / "submissions" / "empty");
    const RunResult r = runLlum(
        {"check", "--batch", (dir / "submissions").string(), "--out", (dir / "report").string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("1 of 4 submissions pass"), std::string::npos) << r.out;
    const std::string csv = readText(dir / "report" / "report.csv");
    EXPECT_NE(csv.find("phong,pass,yes,per-fragment"), std::string::npos) << csv;
    EXPECT_NE(csv.find("normal-matrix,fail,no,per-vertex"), std::string::npos) << csv;
    EXPECT_NE(csv.find("compile-error,error,no,compile-error"), std::string::npos) << csv;
    EXPECT_NE(csv.find("empty,error,no,"), std::string::npos) << csv;
    const std::string html = readText(dir / "report" / "report.html");
    EXPECT_NE(html.find("<img class=\"t pass\" loading=\"lazy\" "
                        "src=\"students/phong/plain-student.png\""),
              std::string::npos)
        << html;
    // The counts at the top: 1 pass, 1 fail, 1 error (compile-error), 1 without a pair.
    for (const char* count :
         {"data-category=\"pass\"><b>1</b>", "data-category=\"fail\"><b>1</b>",
          "data-category=\"error\"><b>1</b>", "data-category=\"no-pair\"><b>1</b>"})
        EXPECT_NE(html.find(count), std::string::npos) << count;
    const std::string page = readText(dir / "report" / "students" / "phong" / "index.html");
    for (const char* image : {"src=\"plain-student.png\"", "src=\"plain-reference.png\"",
                              "src=\"plain-diff.png\"", "href=\"../../report.html\""})
        EXPECT_NE(page.find(image), std::string::npos) << image;
    EXPECT_TRUE(fs::exists(dir / "report" / "students" / "empty" / "index.html"));
    EXPECT_TRUE(fs::exists(dir / "report" / "students" / "phong" / "plain-student.png"));
}

TEST(CliCheck, BatchInCatalanAndSpanish) {
    // --lang: the pages' words and the feedback from the catalogue; ids and CSV as they are.
    const fs::path dir = freshDir("check-batch-lang");
    for (const char* name : {"phong", "normal-matrix"}) {
        fs::create_directories(dir / "submissions" / name);
        for (const char* f : {"student.vert", "student.frag"})
            fs::copy_file(pair(name, f), dir / "submissions" / name / f);
    }
    RunResult r =
        runLlum({"check", "--batch", (dir / "submissions").string(), "--out", (dir / "ca").string(),
                 "--lang", "ca", "--moodle", (dir / "ca.csv").string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    const std::string html = readText(dir / "ca" / "report.html");
    for (const char* words :
         {"<html lang=\"ca\">", "<h2>Estudiants</h2>", "2 trameses", "Errors més freqüents",
          "data-template=\"{1} de {2} mostrats\"", ">correcte</td>", ">incorrecte</td>",
          "<th data-type=\"number\">nota"})
        EXPECT_NE(html.find(words), std::string::npos) << words;
    EXPECT_EQ(html.find("<h2>Students</h2>"), std::string::npos);
    const std::string page = readText(dir / "ca" / "students" / "normal-matrix" / "index.html");
    for (const char* words : {"<h2>Proves</h2>", "<figcaption>referència</figcaption>",
                              "<figcaption>diferència</figcaption>", "la classe</a>"})
        EXPECT_NE(page.find(words), std::string::npos) << words;
    // report.csv keeps the ids; the feedback is Catalan, the mistake's id and line kept.
    const std::string csv = readText(dir / "ca" / "report.csv");
    EXPECT_NE(csv.find("normal-matrix,fail,no,per-vertex"), std::string::npos) << csv;
    const std::string grades = readText(dir / "ca.csv");
    EXPECT_NE(grades.find("phong,10.00,\"llum check: correcte; qualificat segons sense exercici, "
                          "la rúbrica per defecte (màxim 10:"),
              std::string::npos)
        << grades;
    EXPECT_NE(grades.find("llum check: incorrecte; normal-matrix (a student.vert:"),
              std::string::npos)
        << grades;
    EXPECT_NE(grades.find("les normals no es transformen amb la NormalMatrix; proves que fallen: "
                          "non-uniform-scale"),
              std::string::npos)
        << grades;

    r = runLlum({"check", "--batch", (dir / "submissions").string(), "--out", (dir / "es").string(),
                 "--lang", "es", "--moodle", (dir / "es.csv").string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(readText(dir / "es" / "report.html").find("<h2>Estudiantes</h2>"), std::string::npos);
    EXPECT_NE(
        readText(dir / "es.csv").find("llum check: incorrecto; normal-matrix (en student.vert:"),
        std::string::npos)
        << readText(dir / "es.csv");
    r = runLlum({"check", "--batch", (dir / "submissions").string(), "--lang", "fr"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("--lang"), std::string::npos) << r.err;
}

TEST(CliCheck, BatchBadSubmissionsEachGetAnErrorRowAndMoodleGrades) {
    // A class as it comes: a good pair in a folder with spaces, a missing file, an empty
    // shader, a binary one, one of 10 MB, and a good pair with a comment in Latin-1 (read as
    // such: it passes). One row each; the batch goes on, and nothing is written outside --out.
    const fs::path dir = freshDir("check-batch-bad");
    const fs::path subs = dir / "submissions";
    auto put = [&](const std::string& who, const std::string& vert, const std::string& frag) {
        fs::create_directories(subs / who);
        if (!vert.empty())
            std::ofstream(subs / who / "student.vert", std::ios::binary) << vert;
        if (!frag.empty())
            std::ofstream(subs / who / "student.frag", std::ios::binary) << frag;
    };
    fs::create_directories(subs / "Anna Puig_1001");
    for (const char* f : {"student.vert", "student.frag"})
        fs::copy_file(pair("phong", f), subs / "Anna Puig_1001" / f);
    const std::string frag = readText(pair("phong", "student.frag"));
    const std::string vert = readText(pair("phong", "student.vert"));
    put("no-frag", vert, "");
    put("empty", vert, "\n  \n");
    put("binary", vert,
        std::string("\x7f"
                    "ELF\0\0\x01",
                    7));
    put("latin1", vert, "// il\xb7lumincaci\xf3\n" + frag);
    put("huge", vert, std::string(10 << 20, ' ') + frag);
    const RunResult r =
        runLlum({"check", "--batch", subs.string(), "--out", (dir / "report").string(), "--moodle",
                 (dir / "report" / "grades.csv").string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("2 of 6 submissions pass"), std::string::npos) << r.out << r.err;
    const std::string csv = readText(dir / "report" / "report.csv");
    EXPECT_NE(csv.find("Anna Puig_1001,pass,yes,per-fragment"), std::string::npos) << csv;
    EXPECT_NE(csv.find("no-frag,error,no,,,,\"expected one .vert and one .frag, found 1 and 0\""),
              std::string::npos)
        << csv;
    EXPECT_NE(csv.find("empty: no shader in it"), std::string::npos) << csv;
    EXPECT_NE(csv.find("is 0: a binary file"), std::string::npos) << csv;
    EXPECT_NE(csv.find("latin1,pass,yes,per-fragment"), std::string::npos) << csv;
    EXPECT_NE(csv.find("too big for a shader"), std::string::npos) << csv;
    std::size_t rows = 0;
    for (char c : csv)
        rows += c == '\n';
    EXPECT_EQ(rows, 7u) << csv;
    const std::string grades = readText(dir / "report" / "grades.csv");
    EXPECT_EQ(grades.rfind("Identifier,Grade,Feedback comments\n", 0), 0u) << grades;
    EXPECT_NE(grades.find("Anna Puig_1001,10.00,\"llum check: pass; graded by no exercise"),
              std::string::npos)
        << grades;
    // No pair: no grade (blank, not 0), the teacher's to give.
    EXPECT_NE(grades.find("no-frag,,\"llum check: error: expected one .vert"), std::string::npos)
        << grades;
    // Nothing beside the submissions and the report.
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        EXPECT_TRUE(e.path().filename() == "submissions" || e.path().filename() == "report")
            << e.path();
    for (const fs::directory_entry& e : fs::directory_iterator(subs))
        EXPECT_TRUE(e.is_directory()) << e.path();
}

TEST(CliCheck, TheProbesTakeViewAndUpAsRenderDoes) {
    // A correct pair passes seen from elsewhere too (--view moves every probe's camera around
    // its target, from its own camera, as render moves a scene file's), and the probes are
    // drawn from there: every reference image differs from the default view's. A bad --view
    // is refused as render refuses it.
    const fs::path dir = freshDir("check-view");
    const RunResult plain = runLlum({"check", pair("phong", "student.vert"),
                                     pair("phong", "student.frag"), "--out", (dir / "a").string()});
    ASSERT_EQ(plain.status, 0) << plain.out << plain.err;
    const RunResult moved =
        runLlum({"check", pair("phong", "student.vert"), pair("phong", "student.frag"), "--view",
                 "40,25", "--out", (dir / "b").string()});
    ASSERT_EQ(moved.status, 0) << moved.out << moved.err;
    std::size_t references = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(dir / "a")) {
        const std::string name = e.path().filename().string();
        if (name.find("-reference.png") == std::string::npos)
            continue;
        ++references;
        ASSERT_TRUE(fs::exists(dir / "b" / name)) << name;
        EXPECT_NE(readText(e.path()), readText(dir / "b" / name)) << name << " did not move";
    }
    EXPECT_GE(references, 8u);
    const RunResult upZ = runLlum({"check", pair("phong", "student.vert"),
                                   pair("phong", "student.frag"), "--up", "z", "--view", "30,20"});
    EXPECT_EQ(upZ.status, 0) << upZ.out << upZ.err;
    const RunResult bad = runLlum(
        {"check", pair("phong", "student.vert"), pair("phong", "student.frag"), "--view", "40,95"});
    EXPECT_EQ(bad.status, 2) << bad.out << bad.err;
    EXPECT_NE(bad.err.find("--view: the elevation must lie between -90 and 90 degrees"),
              std::string::npos)
        << bad.err;
}
