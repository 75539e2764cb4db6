// Grades under a rubric, each computed here by hand from the rubric's rule, and the exercise
// file's `rubric` read (and refused when wrong).
#include "llum/check/Check.h"

#include "llum/core/Error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace llum::check;

namespace {

// A compiled report: `pass` probes that pass, `fail` that fail, one skipped, and mistakes.
BatchEntry entry(int pass, int fail, const std::vector<std::string>& mistakes) {
    BatchEntry b;
    b.report.compiled = true;
    const char* ids[] = {"plain",        "close-light", "moving-camera", "non-uniform-scale",
                         "light-behind", "grazing",     "shininess-0",   "shininess-high"};
    int k = 0;
    for (int i = 0; i < pass; ++i)
        b.report.probes.push_back({ids[k++], "", ProbeStatus::Pass});
    for (int i = 0; i < fail; ++i)
        b.report.probes.push_back({ids[k++], "", ProbeStatus::Fail});
    b.report.probes.push_back({"two-lights", "", ProbeStatus::Skipped});
    b.report.diagnoses.push_back({"per-fragment", 1.0, ""});
    for (const std::string& m : mistakes)
        b.report.diagnoses.push_back({m, 0.9, ""});
    b.report.passed = fail == 0 && mistakes.empty();
    return b;
}

fs::path writeExercise(const std::string& name, const std::string& json) {
    const fs::path p = fs::path(LLUM_TEST_OUT_DIR) / "rubric" / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << json;
    return p;
}

} // namespace

TEST(Rubric, TheDefaultRubricIsTodaysScale) {
    Rubric r; // max 10, a fail up to half by the probes that pass
    EXPECT_DOUBLE_EQ(rubricGrade(entry(8, 0, {}), r), 10.0);
    // 6 of 8 probes that ran pass: 10 x 0.5 x 6/8 = 3.75 (the skipped one does not count).
    EXPECT_DOUBLE_EQ(rubricGrade(entry(6, 2, {"light-not-in-eye-space"}), r), 3.75);
    EXPECT_DOUBLE_EQ(rubricGrade(entry(6, 2, {"light-not-in-eye-space"}), r),
                     moodleGrade(entry(6, 2, {"light-not-in-eye-space"}), 10.0));
    r.max = 4.0; // --points 4: 4 x 0.5 x 1/8 = 0.25
    EXPECT_DOUBLE_EQ(rubricGrade(entry(1, 7, {}), r), 0.25);
    BatchEntry compile;
    compile.report.compiled = false;
    EXPECT_DOUBLE_EQ(rubricGrade(compile, r), 0.0);
    r.errorBlank = true;
    EXPECT_DOUBLE_EQ(rubricGrade(compile, r), -1.0);
    BatchEntry noPair;
    noPair.error = "expected one .vert and one .frag, found 1 and 0";
    EXPECT_DOUBLE_EQ(rubricGrade(noPair, Rubric{}), -1.0);
    EXPECT_DOUBLE_EQ(moodleGrade(noPair, 10.0), -1.0);
    BatchEntry nothingRan;
    nothingRan.report.compiled = true;
    nothingRan.report.probes.push_back({"plain", "", ProbeStatus::Inconclusive});
    EXPECT_DOUBLE_EQ(rubricGrade(nothingRan, Rubric{}), -1.0);
    EXPECT_EQ(gradingLine(Exercise{}, Rubric{}),
              "no exercise, the default rubric (max 10: a pass 10, a fail up to 5 by the probes "
              "that pass, a compile error 0)");
}

TEST(Rubric, MistakesAndProbesWeighAsTheExerciseSays) {
    const fs::path file = writeExercise("phong.json", R"({
  "stage": "per-fragment",
  "lights": [{"kind": "scene"}],
  "rubric": {
    "max": 10,
    "compile_error": "blank",
    "mistakes": {"light-not-in-eye-space": -3, "normal-not-renormalized": -1, "wrong-stage": -5}
  }
})");
    const Exercise x = readExerciseFile(file);
    const Rubric& r = x.rubric;
    EXPECT_TRUE(r.given);
    EXPECT_TRUE(r.errorBlank);
    // One mistake: 10 - 3 = 7; two: 10 - 3 - 1 = 6; the probes do not count then.
    EXPECT_DOUBLE_EQ(rubricGrade(entry(2, 6, {"light-not-in-eye-space"}), r), 7.0);
    EXPECT_DOUBLE_EQ(
        rubricGrade(entry(2, 6, {"light-not-in-eye-space", "normal-not-renormalized"}), r), 6.0);
    // Three: 10 - 3 - 1 - 5 = 1; a mistake named twice counts once.
    EXPECT_DOUBLE_EQ(rubricGrade(entry(0, 8,
                                       {"light-not-in-eye-space", "normal-not-renormalized",
                                        "wrong-stage", "wrong-stage"}),
                                 r),
                     1.0);
    // A fail with none of them named: the default's share, 10 x 0.5 x 4/8 = 2.5.
    EXPECT_DOUBLE_EQ(rubricGrade(entry(4, 4, {"normal-matrix"}), r), 2.5);
    EXPECT_EQ(gradingLine(x, r),
              "exercise " + file.string() +
                  ", its rubric (max 10: a pass 10; a fail: 10 less its mistakes' points (with "
                  "none of them named: up to 5 by the probes that pass); each mistake named, "
                  "light-not-in-eye-space -3, normal-not-renormalized -1, wrong-stage -5, a "
                  "compile error no grade)");

    // Points per probe: a fail gets its passing probes' points, less its mistakes, within
    // [0, max]: plain 2 + close-light 3 = 5, less light-not-in-eye-space 3 = 2.
    const Exercise p = readExerciseFile(writeExercise("probes.json", R"({"rubric": {
        "max": 8, "probes": {"plain": 2, "close-light": 3, "moving-camera": 3},
        "mistakes": {"light-not-in-eye-space": -3}}})"));
    EXPECT_DOUBLE_EQ(rubricGrade(entry(2, 6, {}), p.rubric), 5.0);
    EXPECT_DOUBLE_EQ(rubricGrade(entry(2, 6, {"light-not-in-eye-space"}), p.rubric), 2.0);
    EXPECT_DOUBLE_EQ(rubricGrade(entry(1, 7, {"light-not-in-eye-space"}), p.rubric), 0.0);
    EXPECT_DOUBLE_EQ(rubricGrade(entry(8, 0, {}), p.rubric), 8.0) << "a pass: max";
}

TEST(Rubric, ABadRubricIsOneErrorNamingTheKey) {
    auto refused = [](const std::string& json, const std::string& part) {
        const fs::path f = writeExercise("bad.json", json);
        try {
            readExerciseFile(f);
            ADD_FAILURE() << "read: " << json;
        } catch (const llum::UsageError& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    refused(R"({"rubric": {"max": -1}})", "bad.json: rubric.max: expected a number from 0.01");
    refused(R"({"rubric": {"compile_error": 3}})", "rubric.compile_error: expected 0 or \"blank\"");
    refused(R"({"rubric": {"probes": {"sphere": 2}}})", "rubric.probes.sphere: no such probe");
    refused(R"({"rubric": {"mistakes": {"Light Space": -2}}})",
            "rubric.mistakes.Light Space: not a mistake's id");
    refused(R"({"rubric": {"points": 3}})", "rubric.points: unknown key");
    refused(R"({"rubric": [1]})", "rubric: expected an object");
}
