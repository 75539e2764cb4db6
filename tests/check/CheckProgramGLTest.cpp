// llum check reads the program: the stage from the data flow and each mistake from the traced
// values, named at its line. Pairs written as the course's students write them (Catalan names,
// Ambient()/Difus()/Especular()), one mistake alone, two and three at once.
#include "check/CheckTestUtil.h"

#include "llum/Check.h"
#include "llum/Error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace llum;
using namespace llum::check;
namespace fs = std::filesystem;

namespace {

fs::path dir(const std::string& name) {
    return fs::path(LLUM_TEST_DATA_DIR) / "check-program" / name;
}

// The 1-based line of the first line of `file` containing `text`.
int lineOf(const fs::path& file, const std::string& text) {
    std::ifstream in(file);
    std::string l;
    for (int n = 1; std::getline(in, l); ++n)
        if (l.find(text) != std::string::npos)
            return n;
    ADD_FAILURE() << text << " not in " << file;
    return -1;
}

struct Expected {
    std::string id, file, marker; ///< the mistake, "vertex"/"fragment", a text on its line
};

void expectProgram(const std::string& name, const std::string& stage,
                   const std::vector<Expected>& mistakes) {
    SCOPED_TRACE(name);
    const CheckReport r =
        checkShaders(dir(name) / "student.vert", dir(name) / "student.frag", CheckOptions{});
    ASSERT_TRUE(r.compiled) << r.compileError;
    EXPECT_TRUE(r.program.read) << (r.program.notes.empty() ? "" : r.program.notes[0]);
    EXPECT_EQ(r.program.stage, stage);
    EXPECT_EQ(std::string(verdict(r)), mistakes.empty() ? "pass" : "fail") << formatText(r);
    std::vector<std::string> named;
    for (const Diagnosis& d : r.program.diagnoses)
        named.push_back(d.id + "@" + d.file + ":" + std::to_string(d.line));
    std::vector<std::string> want;
    for (const Expected& e : mistakes)
        want.push_back(
            e.id + "@" + e.file + ":" +
            std::to_string(lineOf(
                dir(name) / (e.file == "vertex" ? "student.vert" : "student.frag"), e.marker)));
    std::sort(named.begin(), named.end());
    std::sort(want.begin(), want.end());
    EXPECT_EQ(named, want) << formatText(r);
    for (const Diagnosis& d : r.program.diagnoses) {
        EXPECT_GE(d.confidence, 0.9) << d.id;
        // Each is in the report's diagnoses, its line in its text.
        EXPECT_TRUE(std::any_of(r.diagnoses.begin(), r.diagnoses.end(), [&](const Diagnosis& x) {
            return x.id == d.id && x.line == d.line &&
                   x.text.find(":" + std::to_string(d.line) + ": ") != std::string::npos;
        })) << d.id;
    }
}

} // namespace

TEST(CheckProgramGL, ACorrectPairPassesAndItsStageIsRead) {
    expectProgram("correcte", "per-fragment", {});
}

TEST(CheckProgramGL, OneMistakeEachIsNamedAtItsLine) {
    expectProgram("llum-direccio", "per-fragment",
                  {{"light-as-direction", "fragment", "vec3 L = normalize(focusSCO.xyz);"}});
    expectProgram("sense-especular", "per-fragment",
                  {{"no-specular", "fragment", "FragColor = vec4("}});
    expectProgram("sense-ambient", "per-fragment",
                  {{"no-ambient", "fragment", "FragColor = vec4("}});
    expectProgram("normal-sense-matriu", "per-fragment",
                  {{"normal-not-transformed", "vertex", "NormSCO = normal;"}});
}

TEST(CheckProgramGL, TwoAndThreeMistakesAreAllNamed) {
    expectProgram("reflect-i-vista", "per-fragment",
                  {{"reflect-wrong-sign", "fragment", "vec3 R = reflect(L, N);"},
                   {"view-wrong-sign", "fragment", "vec3 V = normalize(vertSCO);"}});
    expectProgram("tres-errors", "per-fragment",
                  {{"light-w-zero", "fragment", "vec3 L = normalize(focusSCO.xyz - vertSCO);"},
                   {"view-wrong-sign", "fragment", "vec3 V = normalize(vertSCO);"},
                   {"ambient-without-ka", "fragment", "return llumAmbient;"}});
}

TEST(CheckProgramGL, AnExerciseDecidesTheStage) {
    const fs::path docs = fs::path(LLUM_TEST_DATA_DIR) / ".." / ".." / "docs" / "exercises";
    CheckOptions phongExercise;
    phongExercise.exercise = readExerciseFile(docs / "scene-light.json");
    EXPECT_EQ(phongExercise.exercise.stage, "per-fragment");
    ASSERT_EQ(phongExercise.exercise.lights, std::vector<std::string>{"scene"});
    const fs::path gouraud = fs::path(LLUM_TEST_DATA_DIR) / "check" / "gouraud";
    // A correct Gouraud pair on a Phong exercise: wrong-stage, read from the program.
    const CheckReport onPhong =
        checkShaders(gouraud / "student.vert", gouraud / "student.frag", phongExercise);
    EXPECT_EQ(std::string(verdict(onPhong)), "fail") << formatText(onPhong);
    const auto wrong = std::find_if(onPhong.diagnoses.begin(), onPhong.diagnoses.end(),
                                    [](const Diagnosis& d) { return d.id == "wrong-stage"; });
    ASSERT_NE(wrong, onPhong.diagnoses.end()) << formatText(onPhong);
    EXPECT_GE(wrong->confidence, 0.9);
    EXPECT_NE(wrong->text.find("per-vertex (read from the program); the exercise asks "
                               "per-fragment"),
              std::string::npos);
    // The same pair on a Gouraud exercise passes.
    CheckOptions gouraudExercise;
    gouraudExercise.exercise = readExerciseFile(docs / "gouraud-scene-light.json");
    const CheckReport onGouraud =
        checkShaders(gouraud / "student.vert", gouraud / "student.frag", gouraudExercise);
    EXPECT_EQ(std::string(verdict(onGouraud)), "pass") << formatText(onGouraud);
    // A bad exercise file names its key.
    const fs::path bad = fs::temp_directory_path() / "llum-bad-exercise.json";
    std::ofstream(bad) << R"({"stage": "per-pixel"})";
    try {
        readExerciseFile(bad);
        ADD_FAILURE() << "no error";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("stage: expected one of per-vertex, per-fragment, "
                                             "either"),
                  std::string::npos)
            << e.what();
    }
    fs::remove(bad);
}

TEST(CheckProgramGL, ASwitchUniformIsSetToTheBranchThatReadsTheLight) {
    // modeLlum: 0 the scene's light (posFocus * view), 1 a light at the camera. The neutral 1
    // would judge the camera light against the scene light's reference; the reading sets 0.
    const fs::path d = fs::path(LLUM_TEST_DATA_DIR) / "trace" / "phong-interruptor";
    const CheckReport r = checkShaders(d / "student.vert", d / "student.frag", CheckOptions{});
    EXPECT_EQ(std::string(verdict(r)), "pass") << formatText(r);
    EXPECT_TRUE(std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
        return n.rfind("modeLlum = 0: the value under which the light posFocus is read "
                       "(frag:44: posF = (view * vec4(posFocus, 1.0)).xyz;)",
                       0) == 0;
    })) << formatText(r);
    EXPECT_EQ(r.program.stage, "per-fragment");
    // --set wins: the camera light's branch is judged, and fails against a scene light.
    CheckOptions camera;
    camera.set["modeLlum"] = {1};
    const CheckReport c = checkShaders(d / "student.vert", d / "student.frag", camera);
    EXPECT_EQ(std::string(verdict(c)), "fail") << formatText(c);
}

TEST(CheckProgramGL, ASecondLightsColourIsSwitchedOffAndTheFirstJudged) {
    // A camera light (colFocusCam) beside the scene light: with the neutral 1 it would light
    // every probe; the reading sets it to 0 and the pair, right for its scene light, passes.
    const fs::path d = dir("dos-focus-uniformes");
    const CheckReport r = checkShaders(d / "student.vert", d / "student.frag", CheckOptions{});
    EXPECT_EQ(std::string(verdict(r)), "pass") << formatText(r);
    EXPECT_TRUE(std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
        return n.rfind("colFocusCam = (0, 0, 0): a second light's colour beside colFocus", 0) == 0;
    })) << formatText(r);
    // Turned on by --set: judged with both on, it fails against one light.
    CheckOptions on;
    on.set["colFocusCam"] = {0.3f, 0.3f, 0.3f};
    const CheckReport both = checkShaders(d / "student.vert", d / "student.frag", on);
    EXPECT_EQ(std::string(verdict(both)), "fail") << formatText(both);
}
