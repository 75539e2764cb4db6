// report.html from rows made by hand: the counts, the histogram's bins, the mistakes' counts
// and the rows to look at first (a grade far from the usual one for the same mistakes, a
// diagnosis llum is not sure of, an inconclusive check, llum's own error).
#include "check/BatchHtml.h"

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
