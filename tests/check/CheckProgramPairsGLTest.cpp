// More pairs of tests/data/check-program, each mistake alone, under a mistake of L or N, per
// vertex, and the exam's lights and switches (three named lights, a car's headlights, a float
// switch, a colour named like a position). Each pair's verdict, stage, ids and lines.
#include "check/CheckProgramExpect.h"
#include "check/CheckTestUtil.h"

#include "llum/check/Check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

using namespace llum;
using namespace llum::check;
using namespace llum::check::test;

namespace {

bool hasNote(const CheckReport& r, const std::string& start) {
    return std::any_of(r.notes.begin(), r.notes.end(),
                       [&](const std::string& n) { return n.rfind(start, 0) == 0; });
}

CheckReport run(const std::string& name) {
    return checkShaders(dir(name) / "student.vert", dir(name) / "student.frag", CheckOptions{});
}

} // namespace

TEST(CheckProgramPairsGL, EachMistakeAloneIsNamedAtItsLine) {
    expectProgram("focus-w-zero", "per-fragment",
                  {{"light-w-zero", "fragment", "vec3 L = normalize(focusSCO.xyz - vertSCO);"}});
    // R = reflect(L, N) leaves almost no highlight: that is no missing specular term.
    expectProgram("reflect-signe", "per-fragment",
                  {{"reflect-wrong-sign", "fragment", "vec3 R = reflect(L, N);"}});
    expectProgram("ambient-sense-ka", "per-fragment",
                  {{"ambient-without-ka", "fragment", "return llumAmbient;"}});
    expectProgram("sense-difus", "per-fragment", {{"no-diffuse", "fragment", "FragColor = vec4("}});
    expectProgram("suma-sense-inicialitzar", "per-fragment",
                  {{"uninitialised-variable", "fragment", "color += Ambient();"}});
}

TEST(CheckProgramPairsGL, AColourMistakeUnderAMistakeOfLOrNIsNamedToo) {
    // The colour is judged against the lecture's formula with the student's own N (model
    // space): the specular term missing under it.
    expectProgram("normal-sense-matriu-sense-especular", "per-fragment",
                  {{"normal-not-transformed", "vertex", "NormSCO = normal;"},
                   {"no-specular", "fragment", "FragColor = vec4("}});
    expectProgram(
        "focus-sca-dues-vegades", "per-fragment",
        {{"light-not-in-eye-space", "fragment", "vec3 L = normalize(posFocus - vertSCO);"},
         {"ambient-diffuse-twice", "fragment", "FragColor = vec4(color, 1.0);"}});
    // The exponent read from R.v with the student's L (the light's position as a direction).
    expectProgram("direccio-exponent", "per-fragment",
                  {{"light-as-direction", "fragment", "vec3 L = normalize(focusSCO.xyz);"},
                   {"wrong-exponent", "fragment", "float shine = pow(max(0.0, dot(R, V)), 5.0);"}});
    // Three: L in SCA, v of the wrong sign, and no ambient term beneath them.
    expectProgram(
        "tres-errors-amagats", "per-fragment",
        {{"light-not-in-eye-space", "fragment", "vec3 L = normalize(posFocus - vertSCO);"},
         {"view-wrong-sign", "fragment", "vec3 V = normalize(vertSCO);"},
         {"no-ambient", "fragment", "FragColor = vec4("}});
}

TEST(CheckProgramPairsGL, APerVertexPairsExponentIsReadAtTheVertices) {
    // Gouraud with pow(RV, 10.0): read from the vertex stage's values at the corners.
    expectProgram("gouraud-exponent", "per-vertex",
                  {{"wrong-exponent", "vertex", "return matspec * colF * pow(RV, 10.0);"}});
    // Two at once per vertex: the light left in SCA, and the exponent a local 10.
    expectProgram("gouraud-dos-errors", "per-vertex",
                  {{"light-not-in-eye-space", "vertex", "vec3 L = normalize(posFocus - vSCO.xyz);"},
                   {"wrong-exponent", "vertex",
                    "return matspec * colF * pow(max(0.0, dot(R, V)), brillantor);"}});
}

TEST(CheckProgramPairsGL, AVariableGivenAValueOnOnePathOnlyIsNamed) {
    // The sum given a value in the if's lit side only: the unlit side reads it unset (the
    // driver leaves 0 there, so every probe passes: only the program tells).
    expectProgram("suma-en-una-branca", "per-fragment",
                  {{"uninitialised-variable", "fragment", "color += Ambient();"}});
    // Given a value on both sides, and in a loop with constant bounds that runs: no mistake.
    expectProgram("suma-totes-branques", "per-fragment", {});
}

TEST(CheckProgramPairsGL, ThreeNamedLightsAreJudgedByTheMainOne) {
    // A scene light, a second scene light and a camera light, each with its own colour
    // uniform: the two extra colours set to 0, the main light judged alone.
    const CheckReport r = run("tres-focus-noms");
    expectProgram("tres-focus-noms", "per-fragment", {});
    EXPECT_TRUE(hasNote(r, "colFocusLateral = (0, 0, 0): a second light's colour beside colFocus"))
        << formatText(r);
    EXPECT_TRUE(hasNote(r, "colFocusCamera = (0, 0, 0): a second light's colour beside colFocus"))
        << formatText(r);
}

TEST(CheckProgramPairsGL, ACarsHeadlightsThroughItsMat4AreSwitchedOff) {
    // Two headlights fixed on the car (constants in its model space) moved by TGCotxe, one
    // colour uniform for both: set to 0, and the scene light judged alone.
    const CheckReport r = run("fars-cotxe");
    expectProgram("fars-cotxe", "per-fragment", {});
    EXPECT_TRUE(hasNote(r, "colFars = (0, 0, 0): a second light's colour beside colFocus"))
        << formatText(r);
}

TEST(CheckProgramPairsGL, BothBranchesOfAFloatSwitchAreChecked) {
    const CheckReport r = run("interruptor-float");
    expectProgram("interruptor-float", "per-fragment", {});
    EXPECT_TRUE(hasNote(r, "focusCamera = 0: the value under which the light posFocus is read"))
        << formatText(r);
    EXPECT_TRUE(std::find(r.notes.begin(), r.notes.end(),
                          "every branch of focusCamera checked: focusCamera ≤ 0.5: pass (the check "
                          "above); focusCamera > 0.5: pass. --set focusCamera=... checks one "
                          "alone") != r.notes.end())
        << formatText(r);
}

TEST(CheckProgramPairsGL, AColourNamedLikeAPositionIsMappedByItsUse) {
    // llumFocus ("llum", "focus": a position's name) multiplies kd and ks: the light's colour;
    // puntFocus is subtracted from the point: its position.
    const CheckReport r = run("colors-com-posicions");
    expectProgram("colors-com-posicions", "per-fragment", {});
    ASSERT_NE(r.interface.find("If"), nullptr) << formatText(r);
    EXPECT_EQ(r.interface.find("If")->variable.name, "llumFocus");
    ASSERT_NE(r.interface.find("posFocus"), nullptr) << formatText(r);
    EXPECT_EQ(r.interface.find("posFocus")->variable.name, "puntFocus");
}

TEST(CheckProgramPairsGL, TheAmbientOncePerLightIsNamedUnderAFixedCameraLight) {
    // Llum() = Ambient() + Difus() + Especular(), called for the scene light and for a camera
    // light whose colour is a constant of the shader (0 in llum's copy): the ambient term
    // still comes twice, read where Ia is read, which ran twice at each pixel.
    const CheckReport r = run("ambient-per-focus-camera");
    expectProgram("ambient-per-focus-camera", "per-fragment",
                  {{"ambient-per-light", "fragment", "return llumAmbient * fmatamb;"}});
    EXPECT_TRUE(hasNote(r, "colFocusCamera = (0.4, 0.4, 0.4) at frag:14: a second light's colour "
                           "fixed in the shader"))
        << formatText(r);
}
