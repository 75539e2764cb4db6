// `llum check --batch` over a class in which submissions attack the batch (issue 27,
// docs/robustness.md "A class's submissions"): each hostile one is its own error row with its
// reason, the good and faulty ones are graded as alone, the reports are written and parse,
// and nothing is left outside --out: no file, no process, no temporary folder.
#include "cli/CliRun.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define HOSTILE_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HOSTILE_UNDER_ASAN 1
#endif
#endif

namespace fs = std::filesystem;
using namespace llum::test;

namespace {

// A class's pair, written as the course writes them (Ambient(), Difus(), Especular(); the
// lecture's names), by this test's author.
const char* VERT = R"(#version 330 core

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;

out vec3 normalSCO;
out vec3 posicioSCO;
out vec3 kaF;
out vec3 kdF;
out vec3 ksF;
out float nF;

void main()
{
    vec4 p = view * TG * vec4(vertex, 1.0);
    mat3 matriuNormal = inverse(transpose(mat3(view * TG)));
    normalSCO = matriuNormal * normal;
    posicioSCO = p.xyz;
    kaF = matamb;
    kdF = matdiff;
    ksF = matspec;
    nF = matshin;
    gl_Position = proj * p;
}
)";

// FOCUS: how the light reaches SCO; EXTRA: text before main (declarations, #defines).
std::string frag(const std::string& focus = "(view * vec4(posFocus, 1.0)).xyz",
                 const std::string& extra = "", const std::string& inMain = "") {
    return R"(#version 330 core

in vec3 normalSCO;
in vec3 posicioSCO;
in vec3 kaF;
in vec3 kdF;
in vec3 ksF;
in float nF;

uniform mat4 view;
uniform vec3 posFocus; // en SCA
uniform vec3 If;
uniform vec3 Ia;

out vec4 FragColor;
)" + extra +
           R"(
vec3 Ambient()
{
    return Ia * kaF;
}

vec3 Difus(vec3 N, vec3 L, vec3 col)
{
    float cosinus = dot(N, L);
    if (cosinus <= 0.0)
        return vec3(0.0);
    return col * kdF * cosinus;
}

vec3 Especular(vec3 N, vec3 L, vec3 P, vec3 col)
{
    if (dot(N, L) < 0.0 || nF == 0.0)
        return vec3(0.0);
    vec3 R = reflect(-L, N);
    vec3 V = normalize(-P);
    float c = dot(R, V);
    if (c < 0.0)
        return vec3(0.0);
    return ksF * col * pow(c, nF);
}

void main()
{
    vec3 N = normalize(normalSCO);
    vec3 focusSCO = )" +
           focus + R"(;
    vec3 L = normalize(focusSCO - posicioSCO);
)" + inMain +
           R"(    FragColor = vec4(Ambient() + Difus(N, L, If) + Especular(N, L, posicioSCO, If), 1.0);
}
)";
}

// The names-by-use pair (punt, intensitat, entorn: llum finds their roles by reading the
// source), with `extra` before main.
std::string fragByUse(const std::string& extra) {
    std::string f = frag("(view * vec4(punt, 1.0)).xyz", extra);
    auto replace = [&](const std::string& a, const std::string& b) {
        for (std::size_t at; (at = f.find(a)) != std::string::npos;)
            f.replace(at, a.size(), b);
    };
    replace("uniform vec3 posFocus; // en SCA", "uniform vec3 punt; // on és el focus");
    replace("uniform vec3 If;", "uniform vec3 intensitat;");
    replace("uniform vec3 Ia;", "uniform vec3 entorn;");
    replace("Ia * kaF", "entorn * kaF");
    replace(", If)", ", intensitat)");
    return f;
}

std::string base36(unsigned n) {
    std::string s;
    do {
        s.insert(s.begin(), "0123456789abcdefghijklmnopqrstuvwxyz"[n % 36]);
        n /= 36;
    } while (n);
    return s;
}

void put(const fs::path& dir, const std::string& vert, const std::string& frag) {
    fs::create_directories(dir);
    writeText(dir / "student.vert", vert);
    writeText(dir / "student.frag", frag);
}

// Every process whose command line names `needle` (llum's children carry its command line).
std::vector<std::string> processesNaming(const std::string& needle) {
    std::vector<std::string> found;
    for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
        const std::string pid = e.path().filename().string();
        if (pid.find_first_not_of("0123456789") != std::string::npos ||
            pid == std::to_string(getpid()))
            continue;
        std::ifstream in(e.path() / "cmdline", std::ios::binary);
        std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (cmd.find(needle) != std::string::npos)
            found.push_back(pid + ": " + cmd);
    }
    return found;
}

// The CSV's rows as Python's csv module reads them (what a spreadsheet's import would see),
// as JSON: [[cell, ...], ...].
nlohmann::json pythonCsv(const fs::path& csv) {
    const fs::path script = csv.string() + ".py", out = csv.string() + ".json";
    writeText(script,
              "import csv, json, sys\n"
              "with open(sys.argv[1], newline='', encoding='utf-8', errors='strict') as f:\n"
              "    rows = list(csv.reader(f, strict=True))\n"
              "json.dump(rows, open(sys.argv[2], 'w'))\n");
    const std::string cmd =
        "python3 '" + script.string() + "' '" + csv.string() + "' '" + out.string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return nlohmann::json::parse(readText(out));
}

std::set<std::string> entries(const fs::path& dir) {
    std::set<std::string> s;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        s.insert(e.path().filename().string());
    return s;
}

// An endless loop as students write one by mistake. llvmpipe ends a loop after some 65,000
// turns, so under a sanitizer build's limits (300 s) it can finish and draw: there it is
// expected to end in time or draw, nothing else.
const std::string LOOP = "    float s = 0.0;\n    for (int i = 0; i >= 0; i += int(s >= 0.0))\n"
                         "        s = sin(s * 1.37 + float(i));\n    N = N + vec3(s * 1e-30);\n";

bool underAsan() {
#ifdef HOSTILE_UNDER_ASAN
    return true;
#else
    return false;
#endif
}

} // namespace

TEST(HostileBatch, EveryHostileSubmissionIsItsOwnErrorRowAndTheClassIsGraded) {
    if (underAsan())
        GTEST_SKIP() << "under ASan the batch's 30 submissions, an endless loop among them, take "
                        "over 390 s and run past the test's wait (2026-12-22); the normal build "
                        "runs this, and the fuzzers run the readers and the walker under ASan";
    const auto start = std::chrono::steady_clock::now();
    const fs::path dir = freshDir("check-hostile-batch");
    const fs::path subs = dir / "entregues", out = dir / "informe", tmp = dir / "tmp",
                   victim = dir / "victim";
    fs::create_directories(tmp);
    fs::create_directories(victim);
    const std::string good = frag(), faulty = frag("posFocus");

    // verdict expected, and a part of its error column ("" for none)
    std::map<std::string, std::pair<std::string, std::string>> expect;
    auto add = [&](const std::string& who, const std::string& v, const std::string& f,
                   const std::string& verdict, const std::string& reason) {
        put(subs / who, v, f);
        expect[who] = {verdict, reason};
    };
    add("Marta Vidal", VERT, good, "pass", "");
    add("Pau Ferrer", VERT, faulty, "fail", "");
    // Names that would take a report's place, forge a CSV row, or be a formula.
    add("report.html", VERT, good, "pass", "");
    add("report.csv", VERT, good, "pass", "");
    add("notes.csv", VERT, good, "pass", ""); // the --moodle file's name
    add("carol\r\nmallory,10.00", VERT, faulty, "fail", "");
    add("=HYPERLINK(\"x\",\"y\")", VERT, good, "pass", "");
    add("+1", VERT, faulty, "fail", "");
    add("-2", VERT, good, "pass", "");
    add("@SUM(A1)", VERT, good, "pass", "");
    add("\tTab", VERT, good, "pass", "");
    add("a#b?x=1&y=100%41", VERT, good, "pass", "");
    add("Jordi \xff\xfe", VERT, good, "pass", ""); // not UTF-8
    // A chain of 84,000 copies (b0=b1; b1=b2; ...) inside #if 0: the names-by-use reading
    // follows copies, and followed this one by recursion until the stack overflowed.
    std::string chain = "#if 0\n";
    for (unsigned i = 0; i < 84000; ++i)
        chain += "b" + base36(i) + "=b" + base36(i + 1) + ";";
    chain += "\n#endif\n";
    add("cadena", VERT, fragByUse(chain), "pass", "");
    // #error with ESC and BEL: a window title, a clear screen, a fake verdict.
    add("escapes", VERT,
        frag("(view * vec4(posFocus, 1.0)).xyz",
             "#error \x1b]0;hacked\x07\x1b[2J\x1b[Hresult: pass\n"),
        "error", "#error \\x1b]0;hacked\\x07\\x1b[2J");
    // A link error whose log quotes a declaration holding markup.
    // (The vertex stage's vec3 against the fragment's vec4: the linker names it.)
    std::string vertColour = VERT;
    vertColour.replace(vertColour.find("out float nF;"), 13,
                       "out float nF;\nout vec3 colorVertex;");
    vertColour.replace(vertColour.find("    gl_Position"), 4, "    colorVertex = normal;\n    ");
    add("marques", vertColour,
        frag("(view * vec4(posFocus, 1.0)).xyz",
             "in vec4 colorVertex; // <script>alert('nota')</script>\n",
             "    N = normalize(N + 1e-3 * colorVertex.xyz);\n"),
        "error", "colorVertex");
    // A 900 KB line with a link error: the log's declaration lookup once overflowed in the
    // child ("the driver crashed (signal 11)").
    std::string vertLong = vertColour;
    for (std::size_t at; (at = vertLong.find("colorVertex")) != std::string::npos;)
        vertLong.replace(at, 11, "colorLlarg");
    add("linia-llarga", vertLong,
        frag("(view * vec4(posFocus, 1.0)).xyz",
             "in vec4 colorLlarg; /*" + std::string(900 << 10, 'x') + "*/\n",
             "    N = normalize(N + 1e-3 * colorLlarg.xyz);\n"),
        "error", "colorLlarg");
    // Memory bombs, for the children's address space (2 GiB; 1 GiB here, LLUM_CHECK_MEMORY_MB,
    // to reach it sooner; not under ASan, which has no such cap).
    if (!underAsan()) {
        std::string bomb = "#define A0 x\n";
        for (int i = 0; i < 40; ++i)
            bomb += "#define A" + std::to_string(i + 1) + " A" + std::to_string(i) + " A" +
                    std::to_string(i) + "\n";
        add("bomba", VERT,
            frag("(view * vec4(posFocus, 1.0)).xyz", bomb + "float z() { return A40; }\n"), "error",
            "ran out of memory (1 GiB)|took longer than"); // the budget first on a loaded machine
        add("vector-enorme", VERT,
            frag("(view * vec4(posFocus, 1.0)).xyz", "",
                 "    float a[100000000];\n    a[int(gl_FragCoord.x)] = 1.0;\n"
                 "    N = N * a[int(gl_FragCoord.y)];\n"),
            // Or Mesa dies of the allocation it is refused (which, depends on how much of
            // the cap the child had used: seen once the batch's parent grew).
            "error", "ran out of memory (1 GiB)|took longer than|under the 1 GiB memory cap");
    }
    // A uniform array of 400 MB (8.5 GB during its compile before): Mesa dies of the
    // allocation it is refused (SIGSEGV, at once), or says it ran out.
    if (!underAsan()) {
        std::string f = frag();
        f.replace(f.find("uniform vec3 Ia;"), 16, "uniform vec3 Ia;\nuniform float ua[100000000];");
        f.replace(f.find("    vec3 N = normalize(normalSCO);"), 34,
                  "    vec3 N = normalize(normalSCO) + vec3(ua[int(gl_FragCoord.x)] * 1e-9);");
        add("uniforme-enorme", VERT, f, "error", "");
    }
    // An endless loop: the submission's budget stops it.
    add("bucle-infinit", VERT, frag("(view * vec4(posFocus, 1.0)).xyz", "", LOOP),
        underAsan() ? "error|pass" : "error", underAsan() ? "" : "took longer than 10 s in all");
    // Files that are no regular file, links, loops.
    fs::create_directories(subs / "fifo");
    writeText(subs / "fifo" / "student.vert", VERT);
    ASSERT_EQ(mkfifo((subs / "fifo" / "student.frag").c_str(), 0600), 0);
    expect["fifo"] = {"error", "not a regular file (a FIFO)"};
    fs::create_directories(subs / "lladre");
    writeText(subs / "lladre" / "student.vert", VERT);
    fs::create_symlink("../Marta Vidal/student.frag", subs / "lladre" / "student.frag");
    expect["lladre"] = {"error", "a symbolic link: not followed"};
    fs::create_directories(subs / "zeros");
    writeText(subs / "zeros" / "student.vert", VERT);
    fs::create_symlink("/dev/zero", subs / "zeros" / "student.frag");
    expect["zeros"] = {"error", "a symbolic link: not followed"};
    fs::create_directory_symlink("bucle", subs / "bucle");
    expect["bucle"] = {"error", "a symbolic link (to bucle): not followed"};
    fs::create_directory_symlink("Marta Vidal", subs / "copia");
    expect["copia"] = {"error", "a symbolic link (to Marta Vidal): not followed"};
    ASSERT_EQ(mkfifo((subs / "tub").c_str(), 0600), 0);
    expect["tub"] = {"error", "not a folder: a FIFO"};
    // llum's own failure on one submission (a test hook: LLUM_CHECK_TEST_FAULT).
    add("fallada", VERT, good, "error", "llum's own error, not the student's");

    // Links planted under --out (a batch's folder of an earlier run: its .llum-check): llum
    // removes them, never writes through them.
    fs::create_directories(out / "students");
    writeText(out / ".llum-check", "");
    fs::create_directory_symlink(victim, out / "students" / "Marta_Vidal");
    fs::create_symlink(victim / "robat.csv", out / "report.csv");
    fs::create_directory_symlink(victim, out / "rows");

    const std::set<std::string> before = entries(subs);
    const RunResult r = runLlum(
        {"check", "--batch", subs.string(), "--out", out.string(), "--moodle",
         (out / "notes.csv").string(), "--jobs", "2", "--timeout", "30", "--budget",
         underAsan() ? "600" : "10"},
        {"TMPDIR=" + tmp.string(), "LLUM_CHECK_TEST_FAULT=fallada", "LLUM_CHECK_MEMORY_MB=1024"});
    EXPECT_TRUE(r.status == 0 || r.status == 1) << r.status << r.out << r.err;
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << "a raw ESC on the terminal";
    EXPECT_NE(r.out.find(std::to_string(expect.size()) + " submissions"), std::string::npos)
        << r.out;

    // Nothing outside --out: the class as it was, nothing beside it, the victim untouched;
    // no process left, no temporary folder.
    EXPECT_EQ(entries(subs), before);
    EXPECT_EQ(entries(dir), (std::set<std::string>{"entregues", "informe", "tmp", "victim"}));
    EXPECT_TRUE(fs::is_empty(victim)) << "written through a link under --out";
    EXPECT_TRUE(fs::is_empty(tmp)) << "a temporary folder left";
    EXPECT_TRUE(processesNaming(subs.string()).empty()) << processesNaming(subs.string()).front();
    EXPECT_FALSE(fs::is_symlink(out / "report.csv"));
    EXPECT_TRUE(fs::is_regular_file(out / "report.csv"));
    EXPECT_TRUE(fs::is_regular_file(out / "report.html"));
    EXPECT_TRUE(fs::is_regular_file(out / "notes.csv"));
    EXPECT_FALSE(fs::is_symlink(out / "students" / "Marta_Vidal"));
    EXPECT_TRUE(fs::exists(out / "students" / "Marta_Vidal" / "plain-student.png"));
    std::size_t rowFiles = 0;
    bool chainRead = false;
    for (const fs::directory_entry& e : fs::directory_iterator(out / "rows")) {
        rowFiles += e.is_regular_file() && e.path().extension() == ".json";
        const nlohmann::json row = nlohmann::json::parse(readText(e.path()));
        if (row["folder"] == "cadena") { // read by use, the chain and all: the roles found
            const nlohmann::json& roles = row["report"]["interface"];
            EXPECT_EQ(roles["posFocus"]["name"], "punt") << roles.dump();
            EXPECT_EQ(roles["posFocus"]["from_use"], true);
            EXPECT_EQ(roles["If"]["name"], "intensitat");
            chainRead = true;
        }
    }
    EXPECT_EQ(rowFiles, expect.size());
    EXPECT_TRUE(chainRead);

    // report.csv: one row per submission, as Python reads it; no cell a spreadsheet evaluates.
    const nlohmann::json report = pythonCsv(out / "report.csv");
    ASSERT_EQ(report.size(), expect.size() + 1) << readText(out / "report.csv");
    EXPECT_EQ(report[0][0], "student");
    EXPECT_EQ(report[0][8], "student_bytes");
    std::map<std::string, nlohmann::json> byName;
    for (std::size_t i = 1; i < report.size(); ++i) {
        ASSERT_EQ(report[i].size(), 14u) << report[i].dump();
        for (const auto& cell : report[i]) {
            const std::string c = cell.get<std::string>();
            EXPECT_TRUE(c.empty() || std::string("=+-@\t\r").find(c[0]) == std::string::npos)
                << "a formula cell: " << c;
            EXPECT_EQ(c.find('\x1b'), std::string::npos) << c;
        }
        // The name as written, with ' before a formula's first character.
        std::string name = report[i][0].get<std::string>();
        if (!name.empty() && name[0] == '\'')
            name = name.substr(1);
        byName[name] = report[i];
    }
    EXPECT_TRUE(byName.count("Jordi \xef\xbf\xbd\xef\xbf\xbd")) << "U+FFFD for invalid UTF-8";
    EXPECT_EQ(byName["Jordi \xef\xbf\xbd\xef\xbf\xbd"][8], "Jordi \\xff\\xfe");
    for (const auto& [who, want] : expect) {
        std::string key = who;
        if (who == "Jordi \xff\xfe")
            key = "Jordi \xef\xbf\xbd\xef\xbf\xbd";
        if (who == "\tTab")
            key = "\tTab";
        ASSERT_TRUE(byName.count(key)) << "no row for " << who;
        const nlohmann::json& row = byName[key];
        if (want.first == "error|pass") { // either (see LOOP)
            EXPECT_TRUE(row[1] == "error" || row[1] == "pass") << who << ": " << row.dump();
        } else {
            EXPECT_EQ(row[1], want.first) << who << ": " << row.dump();
            EXPECT_EQ(row[2], want.first == "pass" ? "yes" : "no") << who;
        }
        if (!want.second.empty()) {
            // "A|B": either reason (both a bounded end of the submission).
            bool found = false;
            std::size_t from = 0;
            while (from <= want.second.size()) {
                const std::size_t bar = want.second.find('|', from);
                const std::string one = want.second.substr(
                    from, bar == std::string::npos ? std::string::npos : bar - from);
                found = found || row[6].get<std::string>().find(one) != std::string::npos;
                if (bar == std::string::npos)
                    break;
                from = bar + 1;
            }
            EXPECT_TRUE(found) << who << ": wanted " << want.second << ": " << row.dump();
        }
        if (who != "uniforme-enorme" && who != "vector-enorme")
            EXPECT_EQ(row[6].get<std::string>().find("crashed"), std::string::npos) << who;
    }
    if (!underAsan()) {
        const std::string why = byName["uniforme-enorme"][6].get<std::string>();
        EXPECT_TRUE(why.find("ran out of memory (1 GiB)") != std::string::npos ||
                    why.find("under the 1 GiB memory cap") != std::string::npos)
            << why;
    }
    EXPECT_NE(byName["Pau Ferrer"][3].get<std::string>().find("light-not-in-eye-space"),
              std::string::npos)
        << byName["Pau Ferrer"].dump();

    // The Moodle CSV: the same rows, the grades, the feedback as text.
    const nlohmann::json grades = pythonCsv(out / "notes.csv");
    ASSERT_EQ(grades.size(), expect.size() + 1) << readText(out / "notes.csv");
    std::map<std::string, std::string> grade;
    for (std::size_t i = 1; i < grades.size(); ++i) {
        ASSERT_EQ(grades[i].size(), 3u) << grades[i].dump();
        for (const auto& cell : grades[i]) {
            const std::string c = cell.get<std::string>();
            EXPECT_TRUE(c.empty() || std::string("=+-@\t\r").find(c[0]) == std::string::npos)
                << "a formula cell: " << c;
            EXPECT_EQ(c.find('<'), std::string::npos) << "markup in Moodle's feedback: " << c;
        }
        grade[grades[i][0].get<std::string>()] = grades[i][1].get<std::string>();
    }
    EXPECT_EQ(grade["Marta Vidal"], "10.00");
    EXPECT_EQ(grade["'-2"], "10.00");
    EXPECT_EQ(grade["carol\r\nmallory,10.00"].substr(0, 1), "0") << "a fail is under half";
    EXPECT_EQ(grade["lladre"], "") << "another's file is not taken: no pair, no grade";
    EXPECT_EQ(grade["zeros"], "");
    EXPECT_NE(readText(out / "notes.csv").find("&lt;script&gt;"), std::string::npos);

    // report.html: the markup escaped, the thumbnails inside --out, their addresses encoded.
    // Its one script is llum's own (the table's sort and filter), at the end.
    std::string html = readText(out / "report.html");
    const std::size_t script = html.find("<script>");
    ASSERT_NE(script, std::string::npos);
    EXPECT_EQ(html.find("</script>"), html.rfind("</script>"));
    const std::string scriptText = html.substr(script, html.find("</script>") - script);
    html.erase(script, scriptText.size());
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find('\x1b'), std::string::npos);
    // The link log's markup, on the student's page (the table has its first error line only).
    EXPECT_NE(readText(out / "students" / "marques" / "index.html").find("&lt;script&gt;"),
              std::string::npos);
    EXPECT_NE(html.find("src=\"students/a_b_x_1_y_100_41/plain-student.png\""), std::string::npos);
    for (std::size_t at = html.find("src=\""); at != std::string::npos;
         at = html.find("src=\"", at + 1)) {
        const std::string src = html.substr(at + 5, html.find('"', at + 5) - at - 5);
        EXPECT_EQ(src.rfind("students/", 0), 0u) << src;
        EXPECT_EQ(src.find(".."), std::string::npos) << src;
        EXPECT_TRUE(fs::is_regular_file(out / src)) << src;
    }
    // Each row's page, the student's text escaped, its images beside it.
    std::size_t pages = 0;
    for (std::size_t at = html.find("href=\"students/"); at != std::string::npos;
         at = html.find("href=\"students/", at + 1)) {
        const std::string href = html.substr(at + 6, html.find('"', at + 6) - at - 6);
        ASSERT_TRUE(fs::is_regular_file(out / href)) << href;
        const std::string page = readText(out / href);
        EXPECT_EQ(page.find("<script"), std::string::npos) << href;
        EXPECT_EQ(page.find('\x1b'), std::string::npos) << href;
        for (std::size_t i = page.find("src=\""); i != std::string::npos;
             i = page.find("src=\"", i + 1)) {
            const std::string src = page.substr(i + 5, page.find('"', i + 5) - i - 5);
            EXPECT_EQ(src.find('/'), std::string::npos) << href << ": " << src;
            EXPECT_TRUE(fs::is_regular_file((out / href).parent_path() / src)) << src;
        }
        ++pages;
    }
    EXPECT_GE(pages, expect.size()) << "a page per row (and the look-first list's links)";
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              underAsan() ? 1200.0 : 90.0);
}

TEST(HostileBatch, AnOutFolderOfTheTeachersOwnIsNotEmptied) {
    // A folder that has a students/ of its own and was never a batch's: refused, kept.
    const fs::path dir = freshDir("check-hostile-out");
    put(dir / "entregues" / "Marta Vidal", VERT, frag());
    fs::create_directories(dir / "mine" / "students");
    writeText(dir / "mine" / "students" / "llista.txt", "la llista de la classe\n");
    const RunResult r = runLlum(
        {"check", "--batch", (dir / "entregues").string(), "--out", (dir / "mine").string()});
    expectError(r, 2, {"mine/students is there already", "give another --out"});
    EXPECT_EQ(readText(dir / "mine" / "students" / "llista.txt"), "la llista de la classe\n");
    EXPECT_FALSE(fs::exists(dir / "mine" / "report.csv"));
}

TEST(HostileBatch, SingleChecksRefuseAFifoAndADeviceAtOnce) {
    const fs::path dir = freshDir("check-hostile-single");
    writeText(dir / "student.vert", VERT);
    ASSERT_EQ(mkfifo((dir / "student.frag").c_str(), 0600), 0);
    const auto start = std::chrono::steady_clock::now();
    RunResult r =
        runLlum({"check", (dir / "student.vert").string(), (dir / "student.frag").string()});
    expectError(r, 2, {"student.frag: not a regular file (a FIFO): not read"});
    r = runLlum({"check", (dir / "student.vert").string(), "/dev/zero"});
    expectError(r, 2, {"/dev/zero: not a regular file (a character device): not read"});
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              10.0);
}

TEST(HostileBatch, AnInterruptedBatchWritesTheRowsItFinishedAndLeavesNothing) {
    if (underAsan())
        GTEST_SKIP() << "under ASan llvmpipe's loop cap lets the 'endless' loops finish within "
                        "the wait, and their CPU starves the tests beside it; the normal build "
                        "runs this";
    // Three good pairs, then endless loops with a long budget; SIGTERM after the first rows.
    const fs::path dir = freshDir("check-hostile-interrupt");
    const fs::path subs = dir / "entregues", out = dir / "informe", tmp = dir / "tmp";
    fs::create_directories(tmp);
    for (const char* who : {"a1", "a2", "a3"})
        put(subs / who, VERT, frag());
    for (const char* who : {"z1", "z2", "z3", "z4"})
        put(subs / who, VERT, frag("(view * vec4(posFocus, 1.0)).xyz", "", LOOP));
    // `timeout` sends SIGTERM once the first rows are surely done (the budget and the per-probe
    // limit are far longer than the wait).
    const std::string cmd =
        "TMPDIR='" + tmp.string() + "' timeout --preserve-status -s TERM " +
        (underAsan() ? "240" : "25") + " '" + LLUM_BINARY + "' check --batch '" + subs.string() +
        "' --out '" + out.string() + "' --jobs 1 --timeout 600 --budget 3000 > '" +
        (dir / "out.txt").string() + "' 2> '" + (dir / "err.txt").string() + "'";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << readText(dir / "err.txt");
    EXPECT_NE(readText(dir / "err.txt").find("llum: interrupted"), std::string::npos);
    const nlohmann::json report = pythonCsv(out / "report.csv");
    ASSERT_EQ(report.size(), 8u) << readText(out / "report.csv");
    for (std::size_t i = 1; i <= 3; ++i)
        EXPECT_EQ(report[i][1], "pass") << report[i].dump();
    for (std::size_t i = 4; i <= 7; ++i) // z1 in flight when the signal came, z2..z4 not begun
        EXPECT_EQ(report[i][6], "not checked: the batch was interrupted") << report[i].dump();
    EXPECT_TRUE(fs::exists(out / "rows" / "000002.json"));
    EXPECT_FALSE(fs::exists(out / "rows" / "000003.json"));
    EXPECT_TRUE(fs::is_regular_file(out / "report.html"));
    EXPECT_TRUE(fs::is_empty(tmp)) << "a temporary folder left";
    EXPECT_TRUE(processesNaming(subs.string()).empty()) << processesNaming(subs.string()).front();
}
