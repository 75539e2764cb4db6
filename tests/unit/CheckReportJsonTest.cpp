// llum check's JSON read back (readJsonReport): what the viewer's background check relies on.
// Each report is built by hand, written by formatJson and read back field by field (no GL).
#include "llum/check/Check.h"
#include "llum/core/Error.h"

#include <gtest/gtest.h>

using namespace llum::check;

namespace {

CheckReport failingReport() {
    CheckReport r;
    r.vertexFile = "alumne 1/student.vert";
    r.fragmentFile = "alumne 1/student.frag";
    r.compiled = true;
    r.lightSpace = LightSpace::Eye;
    r.notes = {"posFocus is fixed in the shader", "k (float) set to 1"};
    r.fixedLight.fitted = true;
    r.fixedLight.directional = true;
    r.fixedLight.world = false;
    r.fixedLight.position = {0.25f, -0.5f, 0.75f};
    r.fixedLight.colorFitted = true;
    r.fixedLight.color = {0.8f, 0.6f, 0.4f};
    r.fixedLight.fitError = 0.0125;
    ProbeResult pass{"plain", "the lecture's model at all", ProbeStatus::Pass, "", 0.5, 2, 0.0};
    ProbeResult fail{"close-light", "per-vertex or per-fragment", ProbeStatus::Fail, "", 12.25, 181,
                     0.375};
    fail.studentImage = "out/close-light.student.png";
    fail.referenceImage = "out/close-light.reference.png";
    fail.diffImage = "out/close-light.diff.png";
    ProbeResult skipped{"moving-light",
                        "light in SCO",
                        ProbeStatus::Skipped,
                        "the light is fixed in the shader",
                        0.0,
                        0,
                        0.0};
    ProbeResult inconclusive{
        "grazing", "N·L gate", ProbeStatus::Inconclusive, "too few pixels", 0.0, 0, 0.0};
    r.probes = {pass, fail, skipped, inconclusive};
    r.nearestVariant = "per-fragment + light-not-in-eye-space";
    r.diagnoses = {{"per-fragment", 0.875, "lit per fragment"},
                   {"light-not-in-eye-space", 0.5, "posFocus must be multiplied by view"}};
    r.passed = false;
    return r;
}

void expectSameProbes(const std::vector<ProbeResult>& a, const std::vector<ProbeResult>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].probe, b[i].probe);
        EXPECT_EQ(a[i].purpose, b[i].purpose);
        EXPECT_EQ(a[i].status, b[i].status) << a[i].probe;
        EXPECT_EQ(a[i].reason, b[i].reason);
        EXPECT_EQ(a[i].meanDiff, b[i].meanDiff);
        EXPECT_EQ(a[i].maxDiff, b[i].maxDiff);
        EXPECT_EQ(a[i].fractionOver, b[i].fractionOver);
        EXPECT_EQ(a[i].studentImage, b[i].studentImage);
        EXPECT_EQ(a[i].referenceImage, b[i].referenceImage);
        EXPECT_EQ(a[i].diffImage, b[i].diffImage);
    }
}

} // namespace

TEST(CheckReportJson, AFailingReportReadsBackFieldByField) {
    const CheckReport r = failingReport();
    const CheckReport back = readJsonReport(formatJson(r), "check.json");
    EXPECT_EQ(back.vertexFile, r.vertexFile);
    EXPECT_EQ(back.fragmentFile, r.fragmentFile);
    EXPECT_TRUE(back.compiled);
    EXPECT_EQ(back.lightSpace, LightSpace::Eye);
    EXPECT_EQ(back.notes, r.notes);
    EXPECT_TRUE(back.fixedLight.fitted);
    EXPECT_TRUE(back.fixedLight.directional);
    EXPECT_FALSE(back.fixedLight.world);
    EXPECT_EQ(back.fixedLight.position, r.fixedLight.position);
    EXPECT_TRUE(back.fixedLight.colorFitted);
    EXPECT_EQ(back.fixedLight.color, r.fixedLight.color);
    EXPECT_EQ(back.fixedLight.fitError, 0.0125);
    expectSameProbes(back.probes, r.probes);
    EXPECT_EQ(back.nearestVariant, r.nearestVariant);
    ASSERT_EQ(back.diagnoses.size(), 2u);
    EXPECT_EQ(back.diagnoses[1].id, "light-not-in-eye-space");
    EXPECT_EQ(back.diagnoses[1].confidence, 0.5);
    EXPECT_EQ(back.diagnoses[1].text, "posFocus must be multiplied by view");
    EXPECT_STREQ(verdict(back), "fail");
    // What is read back writes the same object again (the interface is not read back: empty
    // on both sides here).
    EXPECT_EQ(formatJson(back), formatJson(r));
}

TEST(CheckReportJson, ACompileErrorAndATimedOutProbeAreErrors) {
    CheckReport r;
    r.vertexFile = "a.vert";
    r.fragmentFile = "a.frag";
    r.compiled = false;
    r.compileError = "a.frag:8:19: error: `fcolour' undeclared";
    const CheckReport back = readJsonReport(formatJson(r), "x.json");
    EXPECT_FALSE(back.compiled);
    EXPECT_EQ(back.compileError, r.compileError);
    EXPECT_FALSE(back.fixedLight.fitted);
    EXPECT_STREQ(verdict(back), "error");

    CheckReport t = failingReport();
    t.probes[1].status = ProbeStatus::Timeout;
    t.probes.push_back({"shininess-0", "pow(x, 0)", ProbeStatus::Crashed, "signal 11", 0, 0, 0});
    const CheckReport tb = readJsonReport(formatJson(t), "t.json");
    EXPECT_EQ(tb.probes[1].status, ProbeStatus::Timeout);
    EXPECT_EQ(tb.probes[4].status, ProbeStatus::Crashed);
    EXPECT_EQ(tb.probes[4].reason, "signal 11");
    EXPECT_STREQ(verdict(tb), "error");
}

TEST(CheckReportJson, APassingPointLightInTheWorld) {
    CheckReport r = failingReport();
    r.fixedLight.directional = false;
    r.fixedLight.world = true;
    r.fixedLight.colorFitted = false;
    r.probes.resize(1);
    r.diagnoses = {{"per-fragment", 0.75, "lit per fragment"}};
    r.passed = true;
    const CheckReport back = readJsonReport(formatJson(r), "p.json");
    EXPECT_FALSE(back.fixedLight.directional);
    EXPECT_TRUE(back.fixedLight.world);
    EXPECT_EQ(back.fixedLight.position, r.fixedLight.position);
    EXPECT_FALSE(back.fixedLight.colorFitted);
    EXPECT_STREQ(verdict(back), "pass");
}

TEST(CheckReportJson, WhatIsNoReportIsAnErrorNamingWhere) {
    const std::string good = formatJson(failingReport());
    std::string contradicts = good;
    const std::string from = "\"verdict\": \"fail\"";
    const std::size_t at = contradicts.find(from);
    ASSERT_NE(at, std::string::npos) << good;
    contradicts.replace(at, from.size(), "\"verdict\": \"pass\"");
    std::string badStatus = good;
    const std::size_t s = badStatus.find("\"inconclusive\"");
    ASSERT_NE(s, std::string::npos);
    badStatus.replace(s, 14, "\"maybe\"");
    for (const std::string& text :
         {std::string(""), std::string("llum: error: x.vert: cannot read"), std::string("{}"),
          std::string("[1, 2]"), good.substr(0, good.size() / 2), contradicts, badStatus}) {
        try {
            readJsonReport(text, "/tmp/llum-view-check-1.json");
            ADD_FAILURE() << "read as a report: " << text.substr(0, 80);
        } catch (const llum::ParseError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("/tmp/llum-view-check-1.json: not a report of "
                                                  "llum check --json: ",
                                                  0),
                      0u)
                << e.what();
        }
    }
}
