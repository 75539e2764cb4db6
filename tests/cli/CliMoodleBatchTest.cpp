// `llum check --batch` on a class as Moodle hands it over: each folder layout Moodle writes,
// the flat one, the download zip itself, archives and subfolders inside a submission, the
// skeleton left beside the student's files, the bad cases (zip slip, a link in an archive, a
// zip bomb, no pair); and the grading worksheet written back for Moodle's upload.
#include "cli/CliRun.h"

#include "check/Submissions.h"
#include "llum/io/Png.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace llum::test;

namespace {

fs::path pairFile(const std::string& name, const char* file) {
    return fs::path(LLUM_TEST_DATA_DIR) / "check" / name / file;
}

void copyPair(const std::string& name, const fs::path& dir, const std::string& stem) {
    fs::create_directories(dir);
    fs::copy_file(pairFile(name, "student.vert"), dir / (stem + ".vert"));
    fs::copy_file(pairFile(name, "student.frag"), dir / (stem + ".frag"));
}

void python(const fs::path& dir, const std::string& code) {
    const fs::path script = dir / "make.py";
    writeText(script, "import sys, os, zipfile, warnings\nwarnings.simplefilter('ignore')\n"
                      "d = sys.argv[1]\n"
                      "def addPair(z, name, prefix):\n"
                      "    data = os.path.join('" +
                          (fs::path(LLUM_TEST_DATA_DIR) / "check").string() +
                          "', name)\n"
                          "    for f in ('student.vert', 'student.frag'):\n"
                          "        z.write(os.path.join(data, f), prefix + f)\n" +
                          code);
    const std::string cmd = "python3 '" + script.string() + "' '" + dir.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// report.csv (or any CSV) as Python's csv module reads it: rows of fields.
// The script and its output go to the build's test folder, never beside a file of the source
// tree.
nlohmann::json csvRows(const fs::path& csv) {
    static int n = 0;
    const fs::path work = freshDir("moodle-batch-csv-" + std::to_string(n++));
    const fs::path script = work / "read.py", out = work / "rows.json";
    writeText(script, "import csv, json, sys\n"
                      "with open(sys.argv[1], newline='', encoding='utf-8-sig') as f:\n"
                      "    rows = list(csv.reader(f, strict=True))\n"
                      "json.dump(rows, open(sys.argv[2], 'w'))\n");
    const std::string cmd =
        "python3 '" + script.string() + "' '" + csv.string() + "' '" + out.string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return nlohmann::json::parse(readText(out));
}

// The rows of report.csv by the submission's name (its first column).
std::map<std::string, nlohmann::json> byStudent(const fs::path& csv) {
    const nlohmann::json rows = csvRows(csv);
    std::map<std::string, nlohmann::json> m;
    EXPECT_EQ(rows[0][12], "pair") << rows[0].dump();
    for (std::size_t i = 1; i < rows.size(); ++i)
        m[rows[i][0].get<std::string>()] = rows[i];
    return m;
}

std::string field(const nlohmann::json& row, int column) {
    return row.is_array() && int(row.size()) > column ? row[column].get<std::string>() : "(none)";
}

constexpr int VERDICT = 1, ERROR = 6, FULL_NAME = 9, PARTICIPANT = 10, GRADE = 11, PAIR = 12;

const std::string SKELETON_FRAG = "#version 330 core\n"
                                  "// Esquelet de la pràctica: implementeu Ambient(), Difus() i "
                                  "Especular()\n"
                                  "in vec3 N;\nout vec4 fragColor;\n"
                                  "void main() {\n    fragColor = vec4(normalize(N), 1.0);\n}\n";

} // namespace

TEST(MoodleBatch, EveryFolderLayoutArchivesAndTheSkeletonAndTheWorksheet) {
    if (!llum::check::canUnpackArchives())
        GTEST_SKIP() << "built without libarchive (LLUM_WITH_LIBARCHIVE): its archives are rows";
    const fs::path dir = freshDir("moodle-batch-folders");
    const fs::path subs = dir / "submissions", skeleton = dir / "esquelet";
    // The skeleton: the vertex shader the students keep, a fragment shader to fill in.
    fs::create_directories(skeleton);
    fs::copy_file(pairFile("phong", "student.vert"), skeleton / "esquelet.vert");
    writeText(skeleton / "esquelet.frag", SKELETON_FRAG);

    // Moodle 4.1+: the pair in a subfolder.
    copyPair("phong", subs / "Laia Serra_100001_assignsubmission_file" / "entrega", "phong");
    // Moodle 3.1-4.0 (a trailing _): an editor's backup and an old copy beside the pair.
    const fs::path pau = subs / "Pau Ferrer_100002_assignsubmission_file_";
    copyPair("light-not-in-eye-space", pau, "llum");
    fs::copy_file(pairFile("phong", "student.frag"), pau / "llum_old.frag");
    fs::copy_file(pairFile("phong", "student.frag"), pau / "llum.frag~");
    // Blind marking: the pair in a zip, in a folder of it.
    fs::create_directories(subs / "Participant_100003_assignsubmission_file_");
    // A group: the skeleton's vertex shader kept, its fragment shader left beside the group's.
    const fs::path grup = subs / "Grup 4_100004_assignsubmission_file";
    fs::create_directories(grup);
    fs::copy_file(skeleton / "esquelet.vert", grup / "esquelet.vert");
    fs::copy_file(skeleton / "esquelet.frag", grup / "esquelet.frag");
    fs::copy_file(pairFile("phong", "student.frag"), grup / "phong.frag");
    // No pair at all; the skeleton alone, unchanged.
    fs::create_directories(subs / "Marc Soler_100005_assignsubmission_file");
    writeText(subs / "Marc Soler_100005_assignsubmission_file" / "notes.txt", "no he acabat\n");
    const fs::path nora = subs / "Nora Vila_100006_assignsubmission_file";
    fs::create_directories(nora);
    fs::copy_file(skeleton / "esquelet.vert", nora / "esquelet.vert");
    fs::copy_file(skeleton / "esquelet.frag", nora / "esquelet.frag");
    // A zip that reaches out (zip slip, a link to /etc/passwd) beside its pair; a zip bomb.
    fs::create_directories(subs / "Oriol Roca_100007_assignsubmission_file");
    fs::create_directories(subs / "Quim Mas_100008_assignsubmission_file");
    python(dir, R"(
s = os.path.join(d, 'submissions')
z = zipfile.ZipFile(os.path.join(s, 'Participant_100003_assignsubmission_file_', 'entrega.zip'), 'w', zipfile.ZIP_DEFLATED)
addPair(z, 'normal-matrix', 'practica/shaders/')
z.close()
z = zipfile.ZipFile(os.path.join(s, 'Oriol Roca_100007_assignsubmission_file', 'p.zip'), 'w')
addPair(z, 'phong', '')
z.writestr('../../../../escapat.frag', 'void main() {}\n')
link = zipfile.ZipInfo('passwd.vert')
link.create_system = 3
link.external_attr = 0o120777 << 16
z.writestr(link, '/etc/passwd')
z.close()
z = zipfile.ZipFile(os.path.join(s, 'Quim Mas_100008_assignsubmission_file', 'b.zip'), 'w', zipfile.ZIP_DEFLATED)
z.writestr('bomba.frag', b' ' * (8 << 20))
z.writestr('bomba.vert', b' ' * (8 << 20))
z.close()
)");
    // A plain folder (no Moodle name) still works.
    copyPair("phong", subs / "convidat", "student");

    const fs::path out = dir / "out";
    const RunResult r = runLlum(
        {"check", "--batch", subs.string(), "--out", out.string(), "--skeleton", skeleton.string(),
         "--moodle-worksheet", (fs::path(LLUM_TEST_DATA_DIR) / "moodle" / "worksheet.csv").string(),
         "--moodle", (dir / "upload.csv").string()},
        {"LLUM_CHECK_UNPACK_MB=4"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("4 of 9 submissions pass"), std::string::npos) << r.out << r.err;
    auto rows = byStudent(out / "report.csv");
    ASSERT_EQ(rows.size(), 9u);
    const auto& laia = rows["Laia Serra_100001_assignsubmission_file"];
    EXPECT_EQ(field(laia, 13), "no exercise, the default rubric (max 10: a pass 10, a fail up to "
                               "5 by the probes that pass, a compile error 0)");
    EXPECT_EQ(field(laia, VERDICT), "pass") << laia.dump();
    EXPECT_EQ(field(laia, FULL_NAME), "Laia Serra");
    EXPECT_EQ(field(laia, PARTICIPANT), "100001");
    EXPECT_EQ(field(laia, GRADE), "10.00");
    // The skeleton's vertex shader is the one the students keep: said, and taken.
    EXPECT_EQ(field(laia, PAIR), "took entrega/phong.vert and entrega/phong.frag (of 1 .vert and "
                                 "1 .frag); entrega/phong.vert is the skeleton's, unchanged (the "
                                 "only one)");

    const auto& pauRow = rows["Pau Ferrer_100002_assignsubmission_file_"];
    EXPECT_EQ(field(pauRow, VERDICT), "fail") << pauRow.dump();
    EXPECT_NE(field(pauRow, 3).find("light-not-in-eye-space"), std::string::npos) << pauRow.dump();
    EXPECT_EQ(field(pauRow, PARTICIPANT), "100002");
    EXPECT_NE(
        field(pauRow, PAIR).find("llum_old.frag left aside: its name says it is a copy (old)"),
        std::string::npos)
        << pauRow.dump();
    const double pauGrade = std::stod(field(pauRow, GRADE));
    EXPECT_GE(pauGrade, 0.0);
    EXPECT_LT(pauGrade, 5.0) << "a fail is under half";

    const auto& blind = rows["Participant_100003_assignsubmission_file_"];
    EXPECT_EQ(field(blind, VERDICT), "fail") << blind.dump();
    EXPECT_EQ(field(blind, FULL_NAME), "Participant");
    EXPECT_NE(field(blind, PAIR)
                  .find("took entrega.zip:practica/shaders/student.vert and "
                        "entrega.zip:practica/shaders/student.frag"),
              std::string::npos)
        << blind.dump();

    const auto& grupRow = rows["Grup 4_100004_assignsubmission_file"];
    EXPECT_EQ(field(grupRow, VERDICT), "pass") << grupRow.dump();
    EXPECT_EQ(field(grupRow, FULL_NAME), "Grup 4");
    EXPECT_NE(field(grupRow, PAIR).find("esquelet.frag left aside: the skeleton's, unchanged"),
              std::string::npos)
        << grupRow.dump();

    const auto& marc = rows["Marc Soler_100005_assignsubmission_file"];
    EXPECT_EQ(field(marc, VERDICT), "error");
    EXPECT_EQ(field(marc, ERROR), "expected one .vert and one .frag, found 0 and 0");
    EXPECT_EQ(field(marc, GRADE), "") << "no pair: no grade, not 0";

    const auto& noraRow = rows["Nora Vila_100006_assignsubmission_file"];
    EXPECT_EQ(field(noraRow, ERROR),
              "both shaders are the skeleton's, unchanged: nothing of the student's to check");
    EXPECT_EQ(field(noraRow, GRADE), "");

    const auto& oriol = rows["Oriol Roca_100007_assignsubmission_file"];
    EXPECT_EQ(field(oriol, VERDICT), "pass") << oriol.dump();
    EXPECT_NE(field(oriol, PAIR)
                  .find("p.zip: ../../../../escapat.frag: a path out of the "
                        "archive's folder (..): not unpacked"),
              std::string::npos)
        << oriol.dump();
    EXPECT_NE(field(oriol, PAIR).find("p.zip: passwd.vert: a symbolic link: not followed"),
              std::string::npos)
        << oriol.dump();

    const auto& quim = rows["Quim Mas_100008_assignsubmission_file"];
    EXPECT_EQ(field(quim, VERDICT), "error");
    EXPECT_NE(field(quim, PAIR).find("b.zip: unpacks to more than 4 MiB"), std::string::npos)
        << quim.dump();
    EXPECT_EQ(field(quim, GRADE), "");

    EXPECT_EQ(field(rows["convidat"], VERDICT), "pass");
    EXPECT_EQ(field(rows["convidat"], PAIR), "took student.vert and student.frag (of 1 .vert and 1 "
                                             ".frag); student.vert is the skeleton's, unchanged "
                                             "(the only one)");

    // Nothing escaped, nothing left in the temporary folder's place: only what the test made.
    for (const auto& e : fs::recursive_directory_iterator(dir))
        EXPECT_NE(e.path().filename(), "escapat.frag") << e.path();
    EXPECT_FALSE(fs::exists(dir.parent_path() / "escapat.frag"));

    // The worksheet written back: Grade and Feedback comments of the graded rows, the rest as
    // downloaded, byte for byte.
    const std::string original =
        readText(fs::path(LLUM_TEST_DATA_DIR) / "moodle" / "worksheet.csv");
    const std::string upload = readText(dir / "upload.csv");
    EXPECT_EQ(upload.rfind("\xEF\xBB\xBF"
                           "Identifier,\"Full name\",\"Email address\"",
                           0),
              0u);
    std::vector<std::string> a, b;
    for (const std::string* text : {&original, &upload}) {
        std::istringstream in(*text);
        std::vector<std::string>& lines = text == &original ? a : b;
        for (std::string l; std::getline(in, l);)
            lines.push_back(l);
    }
    ASSERT_EQ(a.size(), b.size()) << upload;
    EXPECT_EQ(a[0], b[0]);
    EXPECT_EQ(a[4], b[4]) << "Berta Camps has no submission: her row as read";
    const nlohmann::json in = csvRows(fs::path(LLUM_TEST_DATA_DIR) / "moodle" / "worksheet.csv");
    const nlohmann::json outRows = csvRows(dir / "upload.csv");
    ASSERT_EQ(in.size(), outRows.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        ASSERT_EQ(in[i].size(), outRows[i].size()) << outRows[i].dump();
        for (std::size_t c = 0; c < in[i].size(); ++c)
            if (i == 0 || (c != 4 && c != 9))
                EXPECT_EQ(in[i][c], outRows[i][c]) << i << "," << c;
    }
    // The prefix of each graded line, up to the Grade field, is the download's bytes.
    for (int i : {1, 2, 3}) {
        const std::string prefix = a[i].substr(0, a[i].find(",\"Tram"));
        EXPECT_EQ(b[i].rfind(prefix, 0), 0u) << b[i];
    }
    EXPECT_EQ(outRows[1][4], "10.00");
    const std::string by = "; graded by no exercise, the default rubric (max 10: a pass 10, a "
                           "fail up to 5 by the probes that pass, a compile error 0)";
    EXPECT_EQ(outRows[1][9], "llum check: pass" + by);
    char pauText[16];
    std::snprintf(pauText, sizeof pauText, "%.2f", pauGrade);
    EXPECT_EQ(outRows[2][4], pauText) << "the grade of report.csv";
    EXPECT_NE(outRows[2][9].get<std::string>().find("light-not-in-eye-space"), std::string::npos);
    EXPECT_EQ(outRows[3][4], "") << "no pair: the grade as downloaded (none)";
    EXPECT_EQ(outRows[3][9],
              "llum check: error: expected one .vert and one .frag, found 0 and 0" + by);
    EXPECT_EQ(outRows[4][9], "");

    // Similar submissions: the four that checked the phong pair byte for byte, each pair
    // (the skeleton's vertex shader excluded from the shares, never from identity).
    const nlohmann::json sim = csvRows(out / "similar.csv");
    ASSERT_GE(sim.size(), 1u);
    EXPECT_EQ(sim[0], nlohmann::json::parse(R"(["a","b","share","identical","regions"])"));
    std::set<std::string> identical;
    for (std::size_t i = 1; i < sim.size(); ++i)
        if (sim[i][3] == "yes")
            identical.insert(sim[i][0].get<std::string>() + " + " + sim[i][1].get<std::string>());
    EXPECT_EQ(identical,
              (std::set<std::string>{"Grup 4_100004_assignsubmission_file + Laia "
                                     "Serra_100001_assignsubmission_file",
                                     "Grup 4_100004_assignsubmission_file + Oriol "
                                     "Roca_100007_assignsubmission_file",
                                     "Grup 4_100004_assignsubmission_file + convidat",
                                     "Laia Serra_100001_assignsubmission_file + Oriol "
                                     "Roca_100007_assignsubmission_file",
                                     "Laia Serra_100001_assignsubmission_file + convidat",
                                     "Oriol Roca_100007_assignsubmission_file + convidat"}))
        << readText(out / "similar.csv");
    const std::string html = readText(out / "report.html");
    EXPECT_NE(html.find("these two are byte-identical"), std::string::npos);
}

TEST(MoodleBatch, TheFlatLayoutAndTheDownloadZipItself) {
    if (!llum::check::canUnpackArchives())
        GTEST_SKIP() << "built without libarchive (LLUM_WITH_LIBARCHIVE): its archives are rows";
    const fs::path dir = freshDir("moodle-batch-flat");
    const fs::path flat = dir / "flat";
    fs::create_directories(flat);
    fs::copy_file(pairFile("phong", "student.vert"),
                  flat / "Laia Serra_100001_assignsubmission_file_phong.vert");
    fs::copy_file(pairFile("phong", "student.frag"),
                  flat / "Laia Serra_100001_assignsubmission_file_phong.frag");
    writeText(flat / "Pau Ferrer_100002_assignsubmission_onlinetext_onlinetext.html",
              "<p>Adjunto la pràctica</p>\n");
    python(dir, R"(
z = zipfile.ZipFile(os.path.join(d, 'flat', 'Pau Ferrer_100002_assignsubmission_file_entrega.zip'), 'w')
addPair(z, 'light-not-in-eye-space', 'entrega/')
z.close()
# Moodle's download itself: the same files, and a 4.1 folder beside them.
z = zipfile.ZipFile(os.path.join(d, 'curs-2026-p2.zip'), 'w', zipfile.ZIP_DEFLATED)
for f in sorted(os.listdir(os.path.join(d, 'flat'))):
    z.write(os.path.join(d, 'flat', f), f)
addPair(z, 'normal-matrix', 'Anna Puig_100009_assignsubmission_file/')
z.writestr('../fora-del-zip.txt', 'zip slip')
z.close()
)");
    const RunResult r =
        runLlum({"check", "--batch", flat.string(), "--out", (dir / "out-flat").string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    auto rows = byStudent(dir / "out-flat" / "report.csv");
    ASSERT_EQ(rows.size(), 2u) << readText(dir / "out-flat" / "report.csv");
    EXPECT_EQ(field(rows["Laia Serra_100001"], VERDICT), "pass");
    EXPECT_EQ(field(rows["Laia Serra_100001"], PARTICIPANT), "100001");
    EXPECT_EQ(field(rows["Pau Ferrer_100002"], VERDICT), "fail");
    EXPECT_EQ(field(rows["Pau Ferrer_100002"], FULL_NAME), "Pau Ferrer");
    EXPECT_NE(field(rows["Pau Ferrer_100002"], PAIR).find("took entrega.zip:entrega/student.vert"),
              std::string::npos)
        << rows["Pau Ferrer_100002"].dump();

    // The zip: its default --out beside it, named without .zip.
    const RunResult z = runLlum({"check", "--batch", (dir / "curs-2026-p2.zip").string()});
    EXPECT_EQ(z.status, 1) << z.out << z.err;
    EXPECT_NE(z.out.find("1 of 3 submissions pass"), std::string::npos) << z.out << z.err;
    rows = byStudent(dir / "curs-2026-p2-llum-check" / "report.csv");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(field(rows["Laia Serra_100001"], VERDICT), "pass");
    EXPECT_EQ(field(rows["Pau Ferrer_100002"], VERDICT), "fail");
    EXPECT_EQ(field(rows["Anna Puig_100009_assignsubmission_file"], VERDICT), "fail");
    EXPECT_FALSE(fs::exists(dir / "fora-del-zip.txt"));
    EXPECT_NE(readText(dir / "curs-2026-p2-llum-check" / "report.html")
                  .find("../fora-del-zip.txt: a path out of the archive"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(dir.parent_path() / "fora-del-zip.txt"));

    // A worksheet that is not one: one error line, exit 2, no report.
    writeText(dir / "bad.csv", "Identifier,Grade\n\"Participant 1,\n");
    const RunResult bad = runLlum(
        {"check", "--batch", flat.string(), "--out", (dir / "out-bad").string(),
         "--moodle-worksheet", (dir / "bad.csv").string(), "--moodle", (dir / "up.csv").string()});
    expectError(bad, 2, {"bad.csv:2: a quoted field is never closed"});
    EXPECT_FALSE(fs::exists(dir / "out-bad" / "report.csv"));
    EXPECT_FALSE(fs::exists(dir / "up.csv"));
    const RunResult noOut = runLlum(
        {"check", "--batch", flat.string(), "--moodle-worksheet", (dir / "bad.csv").string()});
    expectError(noOut, 2, {"--moodle-worksheet needs --moodle"});
}

TEST(MoodleBatch, GradescopeResultsForOnePairUnderTheRubric) {
    const fs::path dir = freshDir("gradescope");
    auto results = [&](const std::string& pair, const std::vector<std::string>& more) {
        std::vector<std::string> args = {"check", pairFile(pair, "student.vert").string(),
                                         pairFile(pair, "student.frag").string(), "--gradescope",
                                         (dir / (pair + ".json")).string()};
        args.insert(args.end(), more.begin(), more.end());
        const RunResult r = runLlum(args);
        EXPECT_TRUE(r.status == 0 || r.status == 1) << r.err;
        return nlohmann::json::parse(readText(dir / (pair + ".json")));
    };
    const nlohmann::json pass = results("phong", {});
    EXPECT_EQ(pass["score"], 10.0);
    ASSERT_FALSE(pass["tests"].empty());
    for (const auto& t : pass["tests"]) {
        EXPECT_EQ(t["status"], "passed") << t.dump();
        EXPECT_EQ(t["visibility"], "visible");
        EXPECT_EQ(t["max_score"], 0.0);
    }
    // The default rubric: 10 x 0.5 x (probes passed / probes that ran), from the tests.
    const nlohmann::json fail = results("light-not-in-eye-space", {});
    int ran = 0, passed = 0;
    for (const auto& t : fail["tests"]) {
        ++ran;
        passed += t["status"] == "passed";
    }
    ASSERT_GT(ran, 0);
    EXPECT_NEAR(fail["score"].get<double>(), 10.0 * 0.5 * passed / ran, 1e-9);
    EXPECT_NE(fail["output"].get<std::string>().find("light-not-in-eye-space: "),
              std::string::npos);
    // The exercise's rubric: light-not-in-eye-space costs 3.
    writeText(dir / "exercise.json", R"({"rubric": {"max": 10, "mistakes":
        {"light-not-in-eye-space": -3}, "probes": {}}})");
    const nlohmann::json weighed =
        results("light-not-in-eye-space", {"--exercise", (dir / "exercise.json").string()});
    EXPECT_EQ(weighed["score"], 7.0) << weighed.dump();
    EXPECT_NE(weighed["output"].get<std::string>().find("light-not-in-eye-space -3"),
              std::string::npos);
    const RunResult batch = runLlum({"check", "--batch", dir.string(), "--gradescope", "x.json"});
    expectError(batch, 2, {"--gradescope is for one pair"});
}

// Built without libarchive (-DLLUM_WITH_LIBARCHIVE=OFF): the download zip itself is one clear
// error naming the missing support, exit 2 and no report; a zip inside a submission is a row
// that says it was not unpacked; the folders are checked as ever.
TEST(MoodleBatch, WithoutLibarchiveAZipIsAClearErrorAndFoldersStillWork) {
    if (llum::check::canUnpackArchives())
        GTEST_SKIP() << "built with libarchive: the no-libarchive build runs this one";
    const fs::path dir = freshDir("moodle-batch-no-libarchive");
    const fs::path subs = dir / "submissions";
    copyPair("phong", subs / "Laia Serra_100001_assignsubmission_file", "student");
    copyPair("normal-matrix", subs / "Marta Vidal_100003_assignsubmission_file", "student");
    fs::create_directories(subs / "Pau Ferrer_100002_assignsubmission_file");
    python(dir, R"(
z = zipfile.ZipFile(os.path.join(d, 'submissions', 'Pau Ferrer_100002_assignsubmission_file', 'entrega.zip'), 'w')
addPair(z, 'phong', 'entrega/')
z.close()
z = zipfile.ZipFile(os.path.join(d, 'curs.zip'), 'w')
addPair(z, 'phong', 'Laia Serra_100001_assignsubmission_file/')
z.close()
)");
    const RunResult zip = runLlum(
        {"check", "--batch", (dir / "curs.zip").string(), "--out", (dir / "out-zip").string()});
    EXPECT_EQ(zip.status, 2) << zip.out << zip.err;
    EXPECT_NE(zip.err.find("curs.zip: an archive; this llum was built without libarchive "
                           "(LLUM_WITH_LIBARCHIVE): unpack it first"),
              std::string::npos)
        << zip.err;
    EXPECT_FALSE(fs::exists(dir / "out-zip" / "report.csv"));
    EXPECT_FALSE(fs::exists(dir / "out-zip" / "report.html"));

    const RunResult r =
        runLlum({"check", "--batch", subs.string(), "--out", (dir / "out").string()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    auto rows = byStudent(dir / "out" / "report.csv");
    ASSERT_EQ(rows.size(), 3u) << readText(dir / "out" / "report.csv");
    EXPECT_EQ(field(rows["Laia Serra_100001_assignsubmission_file"], VERDICT), "pass");
    EXPECT_EQ(field(rows["Laia Serra_100001_assignsubmission_file"], GRADE), "10.00");
    EXPECT_EQ(field(rows["Marta Vidal_100003_assignsubmission_file"], VERDICT), "fail");
    EXPECT_EQ(field(rows["Pau Ferrer_100002_assignsubmission_file"], GRADE), "");
    const std::string pau = field(rows["Pau Ferrer_100002_assignsubmission_file"], ERROR);
    EXPECT_NE(pau.find("entrega.zip: an archive; this llum was built without libarchive: not "
                       "unpacked"),
              std::string::npos)
        << rows["Pau Ferrer_100002_assignsubmission_file"].dump();
}

namespace {

// The text a reader sees of an HTML page: tags gone, entities decoded (the few llum writes),
// and what is marked lang="en" (llum's English-only details), <pre> (code, the driver's log)
// and <code> left out.
std::string visibleText(std::string h) {
    for (const char* tag : {"pre", "code", "script", "style", "details", "span", "p"}) {
        const std::string open = std::string("<") + tag, close = std::string("</") + tag + ">";
        for (std::size_t at = 0; (at = h.find(open, at)) != std::string::npos;) {
            const std::size_t end = h.find('>', at);
            const std::string head = h.substr(at, end - at);
            const bool drop = std::string(tag) == "pre" || std::string(tag) == "code" ||
                              std::string(tag) == "script" || std::string(tag) == "style" ||
                              head.find("lang=\"en\"") != std::string::npos;
            if (!drop || (head.size() > open.size() && head[open.size()] != ' ' &&
                          head[open.size()] != '>')) {
                at = end;
                continue;
            }
            const std::size_t stop = h.find(close, end);
            h.erase(at, (stop == std::string::npos ? h.size() : stop + close.size()) - at);
        }
    }
    std::string out;
    bool inTag = false;
    for (const char c : h) {
        if (c == '<')
            inTag = true;
        else if (c == '>') {
            inTag = false;
            out += ' ';
        } else if (!inTag)
            out += c;
    }
    for (const auto& [entity, c] : std::vector<std::pair<std::string, std::string>>{
             {"&#39;", "'"}, {"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}})
        for (std::size_t at; (at = out.find(entity)) != std::string::npos;)
            out.replace(at, entity.size(), c);
    return out;
}

// English sentences of `text`: its pieces between . ; : ( ) [ ] and line ends with three
// words or more made of letters alone (ids, file names, numbers and names are not).
std::set<std::string> sentences(const std::string& text) {
    std::set<std::string> out;
    std::string piece;
    auto flush = [&] {
        std::istringstream words(piece);
        std::string w, kept;
        int letters = 0;
        while (words >> w) {
            kept += (kept.empty() ? "" : " ") + w;
            letters += std::all_of(w.begin(), w.end(), [](char c) {
                return std::isalpha(static_cast<unsigned char>(c)) || c == '\'';
            });
        }
        if (letters >= 3)
            out.insert(kept);
        piece.clear();
    };
    for (const char c : text) {
        if (std::string(".;:()[]\n,").find(c) != std::string::npos)
            flush();
        else
            piece += c;
    }
    flush();
    return out;
}

} // namespace

// --lang ca: the same class in English and in Catalan; no English sentence of the English
// report, student pages or worksheet feedback is left in the Catalan ones (the driver's
// compile log and what llum marks lang="en" aside).
TEST(MoodleBatch, UnderLangCaNoEnglishSentenceIsLeft) {
    const fs::path dir = freshDir("moodle-batch-lang-ca");
    const fs::path subs = dir / "submissions";
    copyPair("phong", subs / "Laia Serra_100001_assignsubmission_file", "student");
    copyPair("three-mistakes", subs / "Jordi Puig_100004_assignsubmission_file", "student");
    copyPair("two-mistakes", subs / "Marta Vidal_100003_assignsubmission_file", "student");
    copyPair("compile-error", subs / "Anna Soler_100005_assignsubmission_file", "student");
    fs::create_directories(subs / "Joan Riba_100006_assignsubmission_file");
    copyPair("phong", subs / "Pere Mas_100007_assignsubmission_file", "a");
    copyPair("gouraud", subs / "Pere Mas_100007_assignsubmission_file", "b");
    writeText(dir / "worksheet.csv",
              "\xEF\xBB\xBFIdentificador,Nom complet,Qualificació,Comentaris de retroacció\n");
    std::string sheet = readText(dir / "worksheet.csv");
    for (const char* who : {"100001,Laia Serra", "100004,Jordi Puig", "100003,Marta Vidal",
                            "100005,Anna Soler", "100006,Joan Riba", "100007,Pere Mas"})
        sheet += std::string("Participant ") + who + ",,\n";
    writeText(dir / "worksheet.csv", sheet);
    std::map<std::string, std::string> pages, moodle;
    for (const char* lang : {"en", "ca"}) {
        const fs::path out = dir / (std::string("out-") + lang);
        const RunResult r =
            runLlum({"check", "--batch", subs.string(), "--out", out.string(), "--lang", lang,
                     "--moodle-worksheet", (dir / "worksheet.csv").string(), "--moodle",
                     (out.string() + "-moodle.csv")});
        ASSERT_EQ(r.status, 1) << r.out << r.err;
        std::string all = visibleText(readText(out / "report.html"));
        for (const auto& e : fs::recursive_directory_iterator(out / "students"))
            if (e.path().filename() == "index.html")
                all += "\n" + visibleText(readText(e.path()));
        pages[lang] = all;
        moodle[lang] = readText(out.string() + "-moodle.csv");
    }
    // The driver's log is the driver's: its lines (report.csv's error column) set aside.
    const auto rows = byStudent(dir / "out-en" / "report.csv");
    const std::string log = field(rows.at("Anna Soler_100005_assignsubmission_file"), ERROR);
    ASSERT_FALSE(log.empty());
    auto withoutLog = [&](std::string s) {
        for (std::size_t at; (at = s.find(log)) != std::string::npos;)
            s.replace(at, log.size(), " ");
        return s;
    };
    std::set<std::string> english = sentences(pages["en"]);
    for (const std::string& s : sentences(withoutLog(moodle["en"])))
        english.insert(s);
    EXPECT_GT(english.size(), 20u);
    // The English is there to be found: the scan finds it in the English outputs.
    EXPECT_NE(pages["en"].find("the interpolated normal is not normalised again"),
              std::string::npos);
    const std::string ca = pages["ca"] + "\n" + withoutLog(moodle["ca"]);
    for (const std::string& s : english)
        EXPECT_EQ(ca.find(s), std::string::npos) << "English left under --lang ca: \"" << s << "\"";
    EXPECT_NE(ca.find("la normal interpolada no es torna a normalitzar"), std::string::npos);
    EXPECT_NE(ca.find("s'esperava un .vert i un .frag"), std::string::npos);
    EXPECT_NE(ca.find("la rúbrica per defecte"), std::string::npos);
}

// The student's page shows, for each probe that fails, the trace at its worst pixel: the pixel
// of largest channel difference between the probe's student and reference images (found here
// from the PNGs), traced by the student's own program, which drew the image's own bytes there,
// with the first value off the reference marked at its line.
TEST(MoodleBatch, TheStudentsPageHasTheTraceAtEachFailingProbesWorstPixel) {
    const fs::path dir = freshDir("moodle-batch-trace");
    copyPair("three-mistakes", dir / "class" / "Jordi Puig_100004_assignsubmission_file",
             "student");
    const RunResult r =
        runLlum({"check", "--batch", (dir / "class").string(), "--out", (dir / "out").string()});
    ASSERT_EQ(r.status, 1) << r.out << r.err;
    const auto rows = byStudent(dir / "out" / "report.csv");
    const nlohmann::json& row = rows.at("Jordi Puig_100004_assignsubmission_file");
    std::istringstream failed(field(row, 4));
    const fs::path student = dir / "out" / field(row, 7);
    const std::string page = readText(student / "index.html");
    int traced = 0;
    for (std::string probe; failed >> probe;) {
        const fs::path file = student / (probe + "-trace.json");
        ASSERT_TRUE(fs::exists(file)) << file;
        const nlohmann::json t = nlohmann::json::parse(readText(file));
        const llum::Image s = llum::readPng(student / (probe + "-student.png"));
        const llum::Image ref = llum::readPng(student / (probe + "-reference.png"));
        int worst = -1, wx = 0, wy = 0;
        for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x)
                for (int ch = 0; ch < 3; ++ch) {
                    const int d = std::abs(int(s.pixels[std::size_t(y * s.width + x) * 4 + ch]) -
                                           int(ref.pixels[std::size_t(y * s.width + x) * 4 + ch]));
                    if (d > worst) {
                        worst = d;
                        wx = x;
                        wy = y;
                    }
                }
        EXPECT_GT(worst, 3) << probe; // it fails: over the threshold somewhere
        EXPECT_EQ(t["pixel"], nlohmann::json::array({wx, wy})) << probe;
        ASSERT_FALSE(t.contains("error")) << t.dump();
        EXPECT_TRUE(t["same_pixel"].get<bool>()) << probe;
        const std::size_t at = std::size_t(wy * s.width + wx) * 4;
        EXPECT_EQ(t["trace"]["drawn_bytes"][0].get<int>(), int(s.pixels[at])) << probe;
        EXPECT_EQ(t["trace"]["drawn_bytes"][1].get<int>(), int(s.pixels[at + 1])) << probe;
        EXPECT_EQ(t["trace"]["drawn_bytes"][2].get<int>(), int(s.pixels[at + 2])) << probe;
        // The page's section for it: the pixel, and the departure marked at its line.
        const std::size_t from = page.find("<section class=\"trace\" id=\"trace-" + probe + "\">");
        ASSERT_NE(from, std::string::npos) << probe;
        const std::string section = page.substr(from, page.find("</section>", from) - from);
        EXPECT_NE(section.find("Pixel (" + std::to_string(wx) + ", " + std::to_string(wy) + ")."),
                  std::string::npos)
            << section;
        ASSERT_TRUE(t["trace"].contains("departure")) << probe;
        const nlohmann::json& dep = t["trace"]["departure"];
        const std::string where =
            (dep["file"] == "vertex" ? "vert:" : "frag:") + std::to_string(dep["line"].get<int>());
        EXPECT_NE(section.find("leaves the reference: " + dep["name"].get<std::string>() + " at " +
                               where + "."),
                  std::string::npos)
            << section;
        const std::size_t mark =
            section.find("<span class=\"dep\">    " + dep["name"].get<std::string>() + " ");
        ASSERT_NE(mark, std::string::npos) << section;
        // The statement line above the marked value is the departure's line.
        const std::size_t stmt = section.rfind("<span class=\"n\">", mark);
        EXPECT_EQ(
            section.compare(stmt, 16 + where.size() + 7, "<span class=\"n\">" + where + "</span>"),
            0)
            << section.substr(stmt, 80);
        EXPECT_NE(page.find("<a href=\"#trace-" + probe + "\">"), std::string::npos) << probe;
        ++traced;
    }
    EXPECT_GE(traced, 3) << field(row, 4);
    // A probe that passes has no trace.
    EXPECT_FALSE(fs::exists(student / "close-light-trace.json") &&
                 field(row, 4).find("close-light") == std::string::npos);
}
