// A batch's checks in `llum-student --check` (src/check/CheckWorker.h): the report the worker
// answers is the one checkShaders gives in this process, byte for byte; what checkShaders
// throws comes back as its kind; a worker that dies costs one answer, and the next check gets
// a fresh one.
#include "CheckTestUtil.h"
#include "check/CheckInternal.h"
#include "check/CheckWorker.h"
#include "check/StudentHelper.h"

#include "llum/check/Check.h"

#include <gtest/gtest.h>

#include <signal.h>

using namespace llum;
using namespace llum::check;
using Answer = CheckWorker::Answer;

namespace {

std::filesystem::path vert(const std::string& c) {
    return test::caseDir(c) / "student.vert";
}
std::filesystem::path frag(const std::string& c) {
    return test::caseDir(c) / "student.frag";
}

} // namespace

TEST(CheckWorker, EveryOptionCrossesToTheWorker) {
    CheckOptions o;
    o.lightSpace = LightSpace::Eye;
    o.lightSpaceGiven = true;
    o.names = {{"posFocus", "elMeuFocus"}};
    o.set = {{"k[2]", {0.1f, 1.0f / 3.0f}}};
    o.timeoutSeconds = 7.25;
    o.size = 80;
    o.maxDiff = 5;
    o.maxFraction = 0.02;
    o.followSymlinks = false;
    o.exercise.given = true;
    o.exercise.stage = "per-fragment";
    o.exercise.lights = {"scene", "camera"};
    o.exercise.specular = "blinn";
    o.exercise.rubric.given = true;
    o.exercise.rubric.max = 7.5;
    o.exercise.rubric.maxGiven = true;
    o.exercise.rubric.failFraction = 0.3;
    o.exercise.rubric.errorBlank = true;
    o.exercise.rubric.probes = {{"plain", 2.5}};
    o.exercise.rubric.mistakes = {{"light-not-in-eye-space", -3.0}};
    const CheckOptions r = studentOptionsFromJson(studentOptionsJson(o), "a test");
    EXPECT_EQ(r.lightSpace, LightSpace::Eye);
    EXPECT_TRUE(r.lightSpaceGiven);
    EXPECT_EQ(r.names, o.names);
    EXPECT_EQ(r.set, o.set); // floats exact both ways
    EXPECT_EQ(r.timeoutSeconds, 7.25);
    EXPECT_EQ(r.size, 80);
    EXPECT_EQ(r.maxDiff, 5);
    EXPECT_EQ(r.maxFraction, 0.02);
    EXPECT_FALSE(r.followSymlinks);
    EXPECT_TRUE(r.exercise.given);
    EXPECT_EQ(r.exercise.stage, "per-fragment");
    EXPECT_EQ(r.exercise.lights, o.exercise.lights);
    EXPECT_EQ(r.exercise.specular, "blinn");
    EXPECT_TRUE(r.exercise.rubric.given);
    EXPECT_EQ(r.exercise.rubric.max, 7.5);
    EXPECT_TRUE(r.exercise.rubric.maxGiven);
    EXPECT_EQ(r.exercise.rubric.failFraction, 0.3);
    EXPECT_TRUE(r.exercise.rubric.errorBlank);
    EXPECT_EQ(r.exercise.rubric.probes, o.exercise.rubric.probes);
    EXPECT_EQ(r.exercise.rubric.mistakes, o.exercise.rubric.mistakes);
    EXPECT_THROW(studentOptionsFromJson("{\"lightSpace\": 3}", "a test"), Error);
}

TEST(CheckWorker, TheWorkersReportIsTheOneCheckedHereAndErrorsComeBackByKind) {
    CheckOptions o;
    o.size = 64;
    CheckWorker worker;
    EXPECT_EQ(worker.pid(), -1); // started at the first check
    const Answer a = worker.check(vert("two-mistakes"), frag("two-mistakes"), o, 300.0);
    ASSERT_EQ(a.kind, Answer::Report) << a.message;
    EXPECT_EQ(a.report, formatJson(checkShaders(vert("two-mistakes"), frag("two-mistakes"), o)));
    const int pid = worker.pid();
    EXPECT_GT(pid, 0);

    // A file that is not there: checkShaders' IoError, by the path given.
    const Answer missing =
        worker.check(vert("phong"), test::caseDir("phong") / "absent.frag", o, 300);
    EXPECT_EQ(missing.kind, Answer::Io);
    EXPECT_NE(missing.message.find("absent.frag"), std::string::npos) << missing.message;
    EXPECT_EQ(worker.pid(), pid); // the same worker goes on

    // Its process killed between two checks: that answer says so, the next gets a new one.
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    const Answer dead = worker.check(vert("phong"), frag("phong"), o, 300);
    EXPECT_EQ(dead.kind, Answer::Ended);
    EXPECT_NE(dead.message.find("the check's process ended without an answer"), std::string::npos)
        << dead.message;
    const Answer again = worker.check(vert("phong"), frag("phong"), o, 300);
    ASSERT_EQ(again.kind, Answer::Report) << again.message;
    EXPECT_NE(worker.pid(), pid);
    EXPECT_EQ(readJsonReport(again.report, "a test").passed, true);
}

TEST(CheckWorker, TheBudgetStopsASubmissionInTheWorker) {
    CheckWorker worker;
    const Answer a = worker.check(vert("infinite-loop"), frag("infinite-loop"), {}, 1.0);
    ASSERT_EQ(a.kind, Answer::Budget) << a.message;
    EXPECT_EQ(a.message, BudgetExceeded(1.0).what());
}
