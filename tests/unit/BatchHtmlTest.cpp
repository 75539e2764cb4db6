// report.html from rows made by hand: the counts, the histogram's bins, the mistakes' counts
// and the rows to look at first (a grade far from the usual one for the same mistakes, a
// diagnosis llum is not sure of, an inconclusive check, llum's own error).
#include "check/BatchHtml.h"
#include "check/BatchTrace.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace llum::check;

namespace {

BatchEntry row(const std::string& name, std::vector<Diagnosis> diagnoses, bool passed = false) {
    BatchEntry b;
    b.student = name;
    b.folder = name;
    b.report.compiled = true;
    b.report.passed = passed;
    b.report.diagnoses = std::move(diagnoses);
    ProbeResult p;
    p.probe = "plain";
    p.status = passed ? ProbeStatus::Pass : ProbeStatus::Fail;
    b.report.probes.push_back(p);
    return b;
}

Diagnosis mistake(const std::string& id, double confidence = 1.0) {
    return {id, confidence, "text of " + id, "", 0};
}

// The text between `from` and the next `to` after it.
std::string between(const std::string& s, const std::string& from, const std::string& to) {
    const std::size_t a = s.find(from);
    if (a == std::string::npos)
        return "";
    return s.substr(a + from.size(), s.find(to, a + from.size()) - a - from.size());
}

} // namespace

TEST(BatchHtml, TheGlanceCountsBinsAndTheRowsToLookAtFirst) {
    std::vector<BatchEntry> rows = {
        row("a", {mistake("per-fragment")}, true),
        row("b", {mistake("normal-matrix")}),
        row("c", {mistake("normal-matrix")}),
        row("d", {mistake("normal-matrix")}),
        row("e", {mistake("normal-matrix")}), // graded far from b, c, d
        row("f", {mistake("wrong-formula", 0.5), mistake("normal-matrix")}),
    };
    BatchEntry noPair;
    noPair.student = noPair.folder = "g";
    noPair.noPair = true;
    noPair.error = "expected one .vert and one .frag, found 0 and 0";
    rows.push_back(noPair);
    BatchEntry own = row("h", {});
    own.error = "llum's own error, not the student's (please report it): a test";
    rows.push_back(own);
    ClassReport c;
    c.input = "classe";
    c.outDir = "/tmp/out";
    c.grading = "the default rubric";
    c.max = 10.0;
    c.grades = {10.0, 4.0, 4.0, 4.5, 9.5, 2.0, -1.0, -1.0};
    const std::string html = classReportHtml(rows, c);

    EXPECT_NE(html.find("<b>8 submissions</b>"), std::string::npos);
    EXPECT_NE(html.find("data-category=\"pass\"><b>1</b>"), std::string::npos);
    EXPECT_NE(html.find("data-category=\"fail\"><b>5</b>"), std::string::npos) << "b to f";
    EXPECT_NE(html.find("data-category=\"error\"><b>1</b>"), std::string::npos) << "h";
    EXPECT_NE(html.find("data-category=\"no-pair\"><b>1</b>"), std::string::npos) << "g";
    // Bins of 1 on the scale of 10: 2.0 -> [2,3), 4.0 4.0 4.5 -> [4,5), 9.5 and 10 -> [9,10].
    EXPECT_NE(html.find("data-range=\"2-3\" data-count=\"1\""), std::string::npos);
    EXPECT_NE(html.find("data-range=\"4-5\" data-count=\"3\""), std::string::npos);
    EXPECT_NE(html.find("data-range=\"9-10\" data-count=\"2\""), std::string::npos);
    EXPECT_NE(html.find("data-range=\"none\" data-count=\"2\""), std::string::npos);
    // normal-matrix: 5 students (b to f), wrong-formula 1; the stage is not a mistake.
    EXPECT_NE(html.find("data-mistake=\"normal-matrix\">normal-matrix</a>: 5"), std::string::npos);
    EXPECT_NE(html.find("data-mistake=\"wrong-formula\">wrong-formula</a>: 1"), std::string::npos);
    EXPECT_EQ(html.find("data-mistake=\"per-fragment\""), std::string::npos);

    const std::string first = between(html, "<ul class=\"mist\" id=\"first\">", "</ul>");
    // e: 9.50 against the usual 4.25 (the median of b, c, d, e); f: not sure of wrong-formula;
    // h: llum's own error. Not b, c, d (at the usual grade), nor a, nor g.
    EXPECT_NE(first.find(">e</a>: grade 9.50, the usual grade with these mistakes 4.25"),
              std::string::npos)
        << first;
    EXPECT_NE(first.find(">f</a>: llum is not sure of wrong-formula (0.50)"), std::string::npos)
        << first;
    EXPECT_NE(first.find(">h</a>: llum&#39;s own error: check it by hand"), std::string::npos)
        << first;
    for (const char* calm : {">a</a>", ">b</a>", ">c</a>", ">d</a>", ">g</a>"})
        EXPECT_EQ(first.find(calm), std::string::npos) << calm << " in " << first;
    // One table row per student, each linking its page.
    for (const char* name : {"a", "b", "g", "h"})
        EXPECT_NE(html.find("<a href=\"students/" + std::string(name) + "/index.html\">"),
                  std::string::npos)
            << name;
}

// The worst pixel: the largest difference of one channel, the first in row order on a tie;
// alpha does not count.
TEST(BatchTrace, TheWorstPixelIsTheLargestChannelDifference) {
    llum::Image s(4, 3), r(4, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) {
            s.set(x, y, {100, 100, 100, 255});
            r.set(x, y, {100, 100, 100, 255});
        }
    s.set(1, 0, {110, 100, 100, 255}); // 10 in red
    s.set(3, 1, {100, 100, 60, 255});  // 40 in blue: the worst
    s.set(0, 2, {100, 140, 100, 255}); // 40 in green, later in row order
    r.set(2, 2, {100, 100, 100, 0});   // 255 in alpha: not a colour difference
    EXPECT_EQ(worstPixel(s, r), std::make_pair(3, 1));
    EXPECT_EQ(worstPixel(s, llum::Image(3, 3)), std::make_pair(-1, -1));
    EXPECT_EQ(worstPixel(llum::Image(), llum::Image()), std::make_pair(-1, -1));
    ProbeResult p;
    p.diffImage = "/out/students/a/close-light-diff.png";
    EXPECT_EQ(tracePath(p), "/out/students/a/close-light-trace.json");
    p.diffImage = "";
    EXPECT_EQ(tracePath(p), "");
}

// A trace file as the worker writes it (traceJson's object inside): the page shows each
// statement that ran once, with its source line and values, the inputs left out, and the
// departure's value marked; in Catalan under --lang ca.
TEST(BatchTrace, TheTraceShowsTheStatementsAndMarksTheDeparture) {
    const std::string frag = "#version 330 core\n"                  // 1
                             "uniform vec3 posFocus;\n"             // 2
                             "in vec3 N;\n"                         // 3
                             "void main() {\n"                      // 4
                             "    vec3 L = normalize(posFocus);\n"  // 5
                             "    float d = max(dot(N, L), 0.0);\n" // 6
                             "}\n";
    const std::string file = R"({"probe": "close-light", "pixel": [40, 51],
      "student_pixel": [200, 10, 10, 255], "reference_pixel": [120, 10, 10, 255],
      "same_pixel": true,
      "trace": {"pixel": [40, 51], "covered": true,
        "fragment": {"file": "student.frag", "values": [
          {"line": 2, "name": "posFocus", "type": "vec3", "iteration": 0, "input": true,
           "value": [1, 2, 3]},
          {"line": 5, "name": "L", "type": "vec3", "iteration": 0, "input": false,
           "value": [0.5, 0.25, 0.125]},
          {"line": 6, "name": "d", "type": "float", "iteration": 0, "input": false,
           "value": [0.75], "matches": "N.L", "match_error": 0.0}]},
        "vertex": [{"file": "student.vert", "values": []}],
        "departure": {"file": "fragment", "line": 5, "name": "L"}}})";
    const std::string h = traceHtml(file, "", frag, llum::Language::English);
    EXPECT_NE(h.find("Pixel (40, 51)."), std::string::npos) << h;
    EXPECT_NE(h.find("Student (200, 10, 10), reference (120, 10, 10)."), std::string::npos) << h;
    EXPECT_NE(h.find("The first value that leaves the reference: L at frag:5."), std::string::npos)
        << h;
    // The statements that ran, each line's text once; the uniform (an input) not among them.
    EXPECT_NE(h.find("<span class=\"n\">frag:5</span> vec3 L = normalize(posFocus);"),
              std::string::npos)
        << h;
    EXPECT_NE(h.find("<span class=\"n\">frag:6</span> float d = max(dot(N, L), 0.0);"),
              std::string::npos)
        << h;
    EXPECT_EQ(h.find("frag:2"), std::string::npos) << h;
    // The departure's value marked, the one that equals N.L not.
    EXPECT_NE(h.find("<span class=\"dep\">    L = (0.5, 0.25, 0.125) &larr; leaves the reference "
                     "here</span>"),
              std::string::npos)
        << h;
    EXPECT_NE(h.find("<span>    d = 0.75 <i>= N.L</i></span>"), std::string::npos) << h;
    EXPECT_EQ(h.find("class=\"dep\""), h.rfind("class=\"dep\"")) << h;

    const std::string ca = traceHtml(file, "", frag, llum::Language::Catalan);
    EXPECT_NE(ca.find("El primer valor que s&#39;allunya de la referència: L a frag:5."),
              std::string::npos)
        << ca;
    EXPECT_NE(ca.find("Estudiant (200, 10, 10), referència (120, 10, 10)."), std::string::npos)
        << ca;

    // A trace that drew another colour than the probe's image: no values shown as the probe's.
    std::string other = file;
    other.replace(other.find("\"same_pixel\": true"), 18, "\"same_pixel\": false");
    const std::string o = traceHtml(other, "", frag, llum::Language::English);
    EXPECT_EQ(o.find("frag:5"), std::string::npos) << o;
    EXPECT_NE(o.find("its values are not shown"), std::string::npos) << o;
    // An error says so; a file that is not a trace gives nothing.
    EXPECT_NE(traceHtml(R"({"probe": "p", "pixel": [1, 2], "error": "the trace timed out"})", "",
                        frag, llum::Language::English)
                  .find("the trace timed out"),
              std::string::npos);
    EXPECT_EQ(traceHtml("not json", "", frag, llum::Language::English), "");
}
