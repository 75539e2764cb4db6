// llum check reads the program: the stage from the data flow and each mistake from the traced
// values, named at its line. Pairs written as the course's students write them (Catalan names,
// Ambient()/Difus()/Especular()), one mistake alone, two and three at once.
#include "check/CheckProgramExpect.h"
#include "check/CheckTestUtil.h"

#include "llum/check/Check.h"
#include "llum/core/Error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace llum;
using namespace llum::check;
using namespace llum::check::test;
namespace fs = std::filesystem;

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

TEST(CheckProgramGL, MistakesOfTheTermsAreReadFromTheValuesAtTheirLines) {
    // Especular() without its N.L > 0 gate: traced where the light is behind the surface.
    expectProgram("sense-porta", "per-fragment",
                  {{"specular-without-gate", "fragment", "return ks * colF * s;"}});
    // A constant exponent (10, not matshin) and Ambient() + Difus() + Phong(), where Phong()
    // has them already; a camera light beside the scene light (switched off).
    expectProgram("exponent-constant", "per-fragment",
                  {{"wrong-exponent", "fragment", "colRes = ks * colF * pow(RV, exponent);"},
                   {"ambient-diffuse-twice", "fragment", "FragColor = vec4(color, 1.0);"}});
    // Lambert() + Phong() and no gate: the two at once, each at its line.
    expectProgram("dos-errors-porta", "per-fragment",
                  {{"specular-without-gate", "fragment",
                    "return ks * colF * pow(max(0.0, dot(R, V)), brillantor);"},
                   {"ambient-diffuse-twice", "fragment", "FragColor = vec4(suma, 1.0);"}});
}

TEST(CheckProgramGL, ALightArraysLoopWithThreeMistakes) {
    // A loop over numFocus lights: the ambient added in the loop (once per light), the sum
    // never initialised, the specular term ungated (named where it starts, not where it is
    // returned).
    expectProgram("tres-errors-bucle", "per-fragment",
                  {{"specular-without-gate", "fragment", "colRes = ks * colF * pow("},
                   {"uninitialised-variable", "fragment", "color += Ambient()"},
                   {"ambient-per-light", "fragment", "return llumAmbient * ka;"}});
}

TEST(CheckProgramGL, AGouraudPairsTermsAreReadInTheVertexStage) {
    // Lambert() + Phong() in the vertex shader: the varying's value at the corner equals
    // Gouraud's reference with ambient and diffuse twice, named where it first does.
    expectProgram("gouraud-dues-vegades", "per-vertex",
                  {{"ambient-diffuse-twice", "vertex",
                    "colorVertex = Lambert(N, L, colFocus) + Phong(N, L, V, colFocus);"}});
}

TEST(CheckProgramGL, TheNormalMatrixMistakeIsDecidedByTheValues) {
    // Gouraud, NormalMatrix = mat3(view * TG): at the vertices where it coincides with the
    // right normal matrix (on the squashed sphere's axes) the value is no evidence either way,
    // so the others decide it, confidently.
    expectProgram(
        "../check/normal-matrix", "per-vertex",
        {{"normal-matrix", "vertex", "vec3 NormSCO = normalize(NormalMatrix * normal);"}});
}

TEST(CheckProgramGL, ATintOnKdIsToldFromALightsColourByItsDataFlow) {
    // colObjecte multiplies kd alone (a tint of the material): left white, not switched off
    // as the camera light's colour colFocusCamera is (that one multiplies kd and ks).
    const fs::path d = dir("tint-objecte");
    const CheckReport r = checkShaders(d / "student.vert", d / "student.frag", CheckOptions{});
    EXPECT_EQ(std::string(verdict(r)), "pass") << formatText(r);
    const std::string at =
        "frag:" +
        std::to_string(lineOf(d / "student.frag", "colRes = colF * kd * colObjecte * dot(N, L);")) +
        ": colRes = colF * kd * colObjecte * dot(N, L);";
    EXPECT_TRUE(std::any_of(r.notes.begin(), r.notes.end(), [&](const std::string& n) {
        return n.rfind("colObjecte = (1, 1, 1): it multiplies kd alone (" + at +
                           "), a tint of the material",
                       0) == 0;
    })) << formatText(r);
    EXPECT_TRUE(std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
        return n.rfind("colFocusCamera = (0, 0, 0): a second light's colour beside colFocus", 0) ==
               0;
    })) << formatText(r);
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
    // --set wins: the camera light's branch is judged. posFocus is not read there: the light
    // is the shader's own, read back at the camera, and a camera light is right.
    CheckOptions camera;
    camera.set["modeLlum"] = {1};
    const CheckReport c = checkShaders(d / "student.vert", d / "student.frag", camera);
    EXPECT_EQ(std::string(verdict(c)), "pass") << formatText(c);
    EXPECT_TRUE(c.fixedLight.fitted && c.fixedLight.atEye) << formatText(c);
    EXPECT_TRUE(std::find(c.notes.begin(), c.notes.end(),
                          "under this branch no statement reads posFocus: the light is the one "
                          "the shader fixes there") != c.notes.end())
        << formatText(c);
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

TEST(CheckProgramGL, AConstantCameraLightBesideTheSceneLightIsSwitchedOffInLlumsCopy) {
    // Gouraud: the scene light by uniforms, a camera light colFocusCam = vec3(0.3) fixed in the
    // VS. No uniform turns it off: llum's copy of the program has it 0, on the same lines.
    const fs::path d = fs::path(LLUM_TEST_DATA_DIR) / "trace" / "gouraud-dos-focus";
    const CheckReport r = checkShaders(d / "student.vert", d / "student.frag", CheckOptions{});
    EXPECT_EQ(std::string(verdict(r)), "pass") << formatText(r);
    EXPECT_EQ(r.program.stage, "per-vertex");
    EXPECT_TRUE(std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
        return n.rfind("colFocusCam = (0.3, 0.3, 0.3) at vert:21: a second light's colour fixed "
                       "in the shader, beside colFocus",
                       0) == 0;
    })) << formatText(r);
    // The same pair with its scene light not multiplied by view: the copy still judges it.
    std::ifstream in(d / "student.vert");
    std::stringstream text;
    text << in.rdbuf();
    std::string vert = text.str();
    const std::string right = "vec3 posF = (view * vec4(posFocus, 1.0)).xyz;";
    ASSERT_NE(vert.find(right), std::string::npos);
    vert.replace(vert.find(right), right.size(), "vec3 posF = posFocus;");
    const fs::path wrong = fs::temp_directory_path() / "llum-dos-focus-sense-view.vert";
    std::ofstream(wrong) << vert;
    const CheckReport w = checkShaders(wrong, d / "student.frag", CheckOptions{});
    fs::remove(wrong);
    EXPECT_EQ(std::string(verdict(w)), "fail") << formatText(w);
    EXPECT_TRUE(std::any_of(w.diagnoses.begin(), w.diagnoses.end(), [](const Diagnosis& x) {
        return x.id == "light-not-in-eye-space" && x.file == "vertex" && x.line == 56;
    })) << formatText(w);
}

TEST(CheckProgramGL, ConstantLightsAreReadFromTheProgramAndDrawnAsItHasThem) {
    // Two lights in a constant array (SCA, multiplied by view in the loop), one constant colour
    // and a constant ambient: the values come from the program exactly, the probes draw both.
    const fs::path d = fs::path(LLUM_TEST_DATA_DIR) / "trace" / "phong-constants";
    const CheckReport r = checkShaders(d / "student.vert", d / "student.frag", CheckOptions{});
    EXPECT_EQ(std::string(verdict(r)), "pass") << formatText(r);
    EXPECT_TRUE(std::find(r.notes.begin(), r.notes.end(),
                          "the light positions and colours are constants in the shader, read "
                          "from the program: posFocus (frag:16, multiplied by view: in SCA) = "
                          "(1, 2, 2), (-2, 0, 1); colour colFocus (frag:17) = (0.8, 0.8, 0.8); "
                          "llum's probes draw those 2 lights") != r.notes.end())
        << formatText(r);
    EXPECT_TRUE(std::find(r.notes.begin(), r.notes.end(),
                          "the ambient light (Ia) is a constant in the shader, read from the "
                          "program: llumAmbient (frag:15) = (0.2, 0.2, 0.2), used in llum's "
                          "probes") != r.notes.end())
        << formatText(r);
    EXPECT_EQ(r.fixedLight.position, (std::array<float, 3>{1.0f, 2.0f, 2.0f}));
    EXPECT_EQ(r.fixedLight.fitError, 0.0);
    int ran = 0;
    for (const ProbeResult& p : r.probes)
        ran += p.status == ProbeStatus::Pass;
    EXPECT_EQ(ran, 6) << formatText(r); // all but the three that need lights of their own
    // The same pair with one light's term summed without the view: light-not-in-eye-space.
    std::ifstream in(d / "student.frag");
    std::stringstream text;
    text << in.rdbuf();
    std::string frag = text.str();
    const std::string right = "(view * vec4(posFocus[i], 1)).xyz";
    ASSERT_NE(frag.find(right), std::string::npos);
    frag.replace(frag.find(right), right.size(), "posFocus[i]");
    const fs::path wrong = fs::temp_directory_path() / "llum-constants-sense-view.frag";
    std::ofstream(wrong) << frag;
    const CheckReport w = checkShaders(d / "student.vert", wrong, CheckOptions{});
    fs::remove(wrong);
    EXPECT_EQ(std::string(verdict(w)), "fail") << formatText(w);
    EXPECT_TRUE(std::any_of(w.diagnoses.begin(), w.diagnoses.end(), [](const Diagnosis& x) {
        return x.id == "light-not-in-eye-space" && x.confidence >= 0.9 && x.file == "fragment" &&
               x.line == 39 &&
               x.text.rfind("frag:39: vec3 L = normalize(posFocus[i] - vertSCO);", 0) == 0;
    })) << formatText(w);
}

TEST(CheckProgramGL, EveryBranchOfASwitchIsCheckedAndAMistakeInOneIsNamedWithIt) {
    // bool focusCamera: false, the scene light (view * posFocus), right; true, a light at the
    // camera (L = normalize(-vertSCO)) whose branch forgot the ambient term. The check runs
    // under false (the branch that reads posFocus) and again under true, where posFocus is
    // not read: that light is read back from the shader (at the camera), the program is
    // traced under it, and the branch fails with its missing term named at its line.
    const fs::path d = dir("interruptor-camera");
    const CheckReport r = checkShaders(d / "student.vert", d / "student.frag", CheckOptions{});
    EXPECT_EQ(std::string(verdict(r)), "fail") << formatText(r);
    EXPECT_TRUE(std::find(r.notes.begin(), r.notes.end(),
                          "every branch of focusCamera checked: focusCamera = false: pass (the "
                          "check above); focusCamera = true: fail (no-ambient). --set "
                          "focusCamera=... checks one alone") != r.notes.end())
        << formatText(r);
    // Under false every probe passes; the mistake is the other branch's, named with it.
    for (const ProbeResult& p : r.probes)
        EXPECT_NE(p.status, ProbeStatus::Fail) << p.probe;
    const std::string named = "focusCamera = true: frag:" +
                              std::to_string(lineOf(d / "student.frag", "FragColor = vec4(")) +
                              ": FragColor = vec4(color, 1.0);: the colour has no ambient term";
    EXPECT_TRUE(std::any_of(r.diagnoses.begin(), r.diagnoses.end(), [&](const Diagnosis& x) {
        return x.id == "no-ambient" && x.confidence >= 0.9 && x.text.rfind(named, 0) == 0;
    })) << formatText(r);
    // The camera branch alone (--set): posFocus unread, the light is the shader's own.
    CheckOptions camera;
    camera.set["focusCamera"] = {1.0f};
    const CheckReport c = checkShaders(d / "student.vert", d / "student.frag", camera);
    EXPECT_EQ(std::string(verdict(c)), "fail") << formatText(c);
    EXPECT_TRUE(c.fixedLight.fitted && c.fixedLight.atEye) << formatText(c);
}

TEST(CheckProgramGL, BothBranchesOfAnIntSwitchThatAreRightPass) {
    // modeLlum: 0 the scene light, 1 a light at the camera (posF = vec3(0.0)): both right.
    const fs::path d = fs::path(LLUM_TEST_DATA_DIR) / "trace" / "phong-interruptor";
    const CheckReport r = checkShaders(d / "student.vert", d / "student.frag", CheckOptions{});
    EXPECT_EQ(std::string(verdict(r)), "pass") << formatText(r);
    EXPECT_TRUE(std::find(r.notes.begin(), r.notes.end(),
                          "every branch of modeLlum checked: modeLlum = 0: pass (the check "
                          "above); modeLlum ≠ 0: pass. --set modeLlum=... checks one alone") !=
                r.notes.end())
        << formatText(r);
}

namespace {
const ProbeResult& probeOf(const CheckReport& r, const std::string& id) {
    for (const ProbeResult& p : r.probes)
        if (p.probe == id)
            return p;
    throw std::runtime_error("no probe " + id);
}
} // namespace

TEST(CheckProgramGL, AMissingTermFailsOnTheProbeWhereItLives) {
    // No specular term: shininess-high's highlight is under 1% of its image, so the image's
    // tolerance alone let it pass; compared on the highlight's own pixels it fails.
    const fs::path s = dir("sense-especular");
    const CheckReport spec = checkShaders(s / "student.vert", s / "student.frag", CheckOptions{});
    const ProbeResult& high = probeOf(spec, "shininess-high");
    EXPECT_EQ(high.status, ProbeStatus::Fail) << formatText(spec);
    EXPECT_LT(high.fractionOver, 0.01) << formatText(spec); // the whole image: within tolerance
    EXPECT_EQ(high.reason.rfind("the highlight's pixels: ", 0), 0u) << high.reason;
    // No ambient term (llumAmbient declared, never used: it reads back as 0): the probes keep
    // their ambient light, and light-behind's unlit side fails, as every probe does.
    const fs::path a = dir("sense-ambient");
    const CheckReport amb = checkShaders(a / "student.vert", a / "student.frag", CheckOptions{});
    EXPECT_EQ(probeOf(amb, "light-behind").status, ProbeStatus::Fail) << formatText(amb);
    EXPECT_EQ(probeOf(amb, "plain").status, ProbeStatus::Fail) << formatText(amb);
    EXPECT_EQ(formatText(amb).find("0 of 9 probes fail"), std::string::npos) << formatText(amb);
}
