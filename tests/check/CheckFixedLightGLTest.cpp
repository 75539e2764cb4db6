// llum check on pairs that fix the light in the shader, as the course's skeletons do
// (tests/data/check/const-*): the light's position and colour, constants in the shader, are
// read from the program exactly (a direction, which is no point light, is read back from
// calibration renders); a light that adds nothing never passes.
#include "CheckTestUtil.h"

#include "llum/core/Error.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

using namespace llum::check;
using namespace llum::check::test;

namespace {

// The constants of the pairs, as written in their shaders.
void expectNear(const std::array<float, 3>& got, const std::array<float, 3>& want, float tol,
                const CheckReport& r) {
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(got[std::size_t(i)], want[std::size_t(i)], tol) << formatText(r);
}

// Fewer probes skipped than there are: everything that does not need a second light runs.
void expectProbesRan(const CheckReport& r) {
    for (const ProbeResult& p : r.probes)
        if (p.probe != "two-lights")
            EXPECT_NE(p.status, ProbeStatus::Skipped) << p.probe << ": " << p.reason;
}

} // namespace

TEST(CheckFixedLight, BothConstantInScaArePassedAndReadBack) {
    // vec3 posFocus = vec3(1, 1, 1); // en SCA, colFocus 0.8, multiplied by view: correct.
    const CheckReport r = checkCase("const-both-sca");
    ASSERT_TRUE(r.compiled) << r.compileError;
    ASSERT_TRUE(r.fixedLight.fitted) << formatText(r);
    EXPECT_TRUE(r.fixedLight.world) << formatText(r);
    EXPECT_FALSE(r.fixedLight.directional);
    expectNear(r.fixedLight.position, {1.0f, 1.0f, 1.0f}, 0.0f, r);
    ASSERT_TRUE(r.fixedLight.colorFitted);
    expectNear(r.fixedLight.color, {0.8f, 0.8f, 0.8f}, 0.0f, r);
    expectProbesRan(r);
    EXPECT_TRUE(r.passed) << formatText(r);
    EXPECT_STREQ(verdict(r), "pass");
    ASSERT_FALSE(ids(r).empty());
    EXPECT_EQ(ids(r), std::vector<std::string>{"per-fragment"}) << formatText(r);
}

TEST(CheckFixedLight, BothConstantPerVertexPassAndTheStageIsTold) {
    const CheckReport r = checkCase("const-both-gouraud");
    ASSERT_TRUE(r.fixedLight.fitted) << formatText(r);
    EXPECT_TRUE(r.fixedLight.world);
    expectNear(r.fixedLight.position, {-1.0f, 2.0f, 1.5f}, 0.0f, r);
    expectNear(r.fixedLight.color, {0.9f, 0.7f, 0.5f}, 0.0f, r);
    expectProbesRan(r);
    EXPECT_TRUE(r.passed) << formatText(r);
    EXPECT_EQ(ids(r), std::vector<std::string>{"per-vertex"}) << formatText(r);
    EXPECT_GT(r.diagnoses[0].confidence, 0.5) << formatText(r);
}

TEST(CheckFixedLight, CameraLightIsAccepted) {
    // const vec3 posFocus = vec3(0); in SCO, not multiplied by view: the course's camera light.
    const CheckReport r = checkCase("const-camera-light");
    ASSERT_TRUE(r.fixedLight.fitted) << formatText(r);
    EXPECT_TRUE(r.fixedLight.atEye) << formatText(r);
    EXPECT_FALSE(r.fixedLight.world);
    expectNear(r.fixedLight.position, {0.0f, 0.0f, 0.0f}, 0.0f, r);
    expectNear(r.fixedLight.color, {0.9f, 0.9f, 0.7f}, 0.0f, r);
    EXPECT_EQ(probe(r, "close-light").status, ProbeStatus::Pass) << formatText(r);
    EXPECT_TRUE(r.passed) << formatText(r);
    EXPECT_EQ(ids(r), std::vector<std::string>{"per-fragment"}) << formatText(r);
}

TEST(CheckFixedLight, ConstantInScaUsedWithoutViewIsNotInEyeSpace) {
    // vec3 posFocus = vec3(1, 1, 1); // en SCA, but used as it comes: fixed to the camera.
    const CheckReport r = checkCase("const-both-sco");
    ASSERT_TRUE(r.fixedLight.fitted) << formatText(r);
    EXPECT_FALSE(r.fixedLight.world) << formatText(r);
    EXPECT_FALSE(r.fixedLight.atEye);
    expectNear(r.fixedLight.position, {1.0f, 1.0f, 1.0f}, 0.0f, r);
    expectNear(r.fixedLight.color, {0.8f, 0.8f, 0.8f}, 0.0f, r);
    EXPECT_FALSE(r.passed);
    ASSERT_NE(diagnosis(r, "light-not-in-eye-space"), nullptr) << formatText(r);
    EXPECT_EQ(ids(r).front(), "per-vertex") << formatText(r);
    // Told that the exercise gives the light in SCO, the same pair is right.
    CheckOptions eye;
    eye.lightSpace = LightSpace::Eye;
    const CheckReport e = checkCase("const-both-sco", eye);
    EXPECT_TRUE(e.passed) << formatText(e);
}

TEST(CheckFixedLight, ConstantLightWithAMistakeIsDiagnosed) {
    // The light-behind probe is moved behind the sphere to the shader's own light.
    const CheckReport r = checkCase("const-light-no-gate");
    ASSERT_TRUE(r.fixedLight.fitted) << formatText(r);
    expectNear(r.fixedLight.position, {0.5f, 1.5f, 2.0f}, 0.0f, r);
    EXPECT_EQ(probe(r, "light-behind").status, ProbeStatus::Fail) << formatText(r);
    EXPECT_FALSE(r.passed);
    const std::vector<std::string> got = ids(r);
    ASSERT_GE(got.size(), 2u) << formatText(r);
    EXPECT_EQ(got[0], "per-fragment") << formatText(r);
    EXPECT_EQ(got[1], "specular-without-gate") << formatText(r);
}

TEST(CheckFixedLight, ZeroLightNeverPasses) {
    // vec3 colFocus = vec3(0.0); // TODO: the probes' reference would be lit by 0 as well.
    const CheckReport r = checkCase("const-colour-zero");
    ASSERT_TRUE(r.compiled) << r.compileError;
    EXPECT_FALSE(r.passed) << formatText(r);
    ASSERT_NE(diagnosis(r, "no-light"), nullptr) << formatText(r);
    EXPECT_STREQ(verdict(r), "fail");
    EXPECT_NE(formatText(r).find("no-light"), std::string::npos);
}

TEST(CheckCompile, BothStagesErrorsAreListed) {
    // A missing ';' in the VS (reported on the next line) and an undeclared name in the FS.
    const CheckReport r = checkCase("compile-error-both");
    EXPECT_FALSE(r.compiled);
    EXPECT_FALSE(r.passed);
    EXPECT_NE(r.compileError.find("vertex shader (student.vert) does not compile"),
              std::string::npos)
        << r.compileError;
    EXPECT_NE(r.compileError.find("fragment shader (student.frag) does not compile"),
              std::string::npos)
        << r.compileError;
    EXPECT_NE(r.compileError.find("student.frag:8"), std::string::npos) << r.compileError;
    EXPECT_TRUE(r.compileError.find("student.vert:50") != std::string::npos ||
                r.compileError.find("student.vert:51") != std::string::npos)
        << r.compileError;
    EXPECT_EQ(ids(r), std::vector<std::string>{"compile-error"});
    EXPECT_STREQ(verdict(r), "error");
}

TEST(CheckNames, ASpaceSuffixSaysWhereTheLightIs) {
    // uniform vec3 posFocusSCO, used without view: the name says SCO, so it is checked as
    // --light-space eye and passes; colorFoco and llumAmbient are found by name.
    const CheckReport r = checkCase("names-sco");
    ASSERT_NE(r.interface.find("posFocus"), nullptr) << formatText(r);
    EXPECT_EQ(r.interface.find("If")->variable.name, "colorFoco");
    EXPECT_EQ(r.lightSpace, LightSpace::Eye);
    EXPECT_TRUE(r.passed) << formatText(r);
    // Told explicitly that the light comes in SCA, the same program is a mistake.
    CheckOptions world;
    world.lightSpaceGiven = true;
    const CheckReport w = checkCase("names-sco", world);
    EXPECT_FALSE(w.passed);
    EXPECT_NE(diagnosis(w, "light-not-in-eye-space"), nullptr) << formatText(w);
}

TEST(CheckNames, UniformsNamedForNothingAreMappedByTheirUse) {
    // punt, intensitat and entorn: no synonym, found by use (subtracted from the position,
    // multiplying kd, multiplying ka), so every probe moves and colours the light through them
    // and none is read back as a constant.
    const CheckReport r = checkCase("names-by-use");
    for (const auto& [role, name] : {std::pair{"posFocus", "punt"}, std::pair{"If", "intensitat"},
                                     std::pair{"Ia", "entorn"}}) {
        const RoleBinding* b = r.interface.find(role);
        ASSERT_NE(b, nullptr) << role << "\n" << formatText(r);
        EXPECT_EQ(b->variable.name, name);
        EXPECT_TRUE(b->fromUse);
    }
    EXPECT_FALSE(r.fixedLight.fitted) << formatText(r);
    EXPECT_NE(formatText(r).find("posFocus     <- punt (vec3, by its use)"), std::string::npos)
        << formatText(r);
    EXPECT_STREQ(verdict(r), "pass") << formatText(r);
    // The same names with two mistakes (the light not taken to SCO, the normal normalised in
    // the VS only): both named.
    const CheckReport m = checkCase("names-by-use-two-mistakes");
    EXPECT_STREQ(verdict(m), "fail");
    EXPECT_EQ(ids(m), (std::vector<std::string>{"per-fragment", "light-not-in-eye-space",
                                                "normal-not-renormalized"}))
        << formatText(m);
}

TEST(CheckFixedLight, DirectionalLightIsRecognised) {
    // vec3 L = normalize(dirFocus), dirFocus = (0.5, 1, 2) in SCO: evenly lit planes.
    const CheckReport r = checkCase("const-directional");
    ASSERT_TRUE(r.fixedLight.fitted) << formatText(r);
    EXPECT_TRUE(r.fixedLight.directional) << formatText(r);
    EXPECT_FALSE(r.fixedLight.world);
    const float n = std::sqrt(0.25f + 1.0f + 4.0f);
    expectNear(r.fixedLight.position, {0.5f / n, 1.0f / n, 2.0f / n}, 0.02f, r);
    EXPECT_EQ(probe(r, "plain").status, ProbeStatus::Pass) << formatText(r);
    // It turns with the camera: not the camera light, so a mistake under --light-space world.
    EXPECT_STREQ(verdict(r), "fail");
    EXPECT_NE(diagnosis(r, "light-not-in-eye-space"), nullptr) << formatText(r);
}

TEST(CheckValues, UniformsThatAreNoRoleGetNeutralValuesAndSet) {
    // factorEspecular, factorDifus and usarEspecular scale terms: 1 and true leave the
    // lecture's model, so the pair passes; --set changes them.
    const CheckReport r = checkCase("scaling-uniforms");
    ASSERT_EQ(r.interface.values.size(), 3u) << formatText(r);
    for (const UniformValue& v : r.interface.values) {
        EXPECT_FALSE(v.fromSet);
        for (float f : v.value)
            EXPECT_EQ(f, 1.0f) << v.name;
    }
    EXPECT_NE(formatText(r).find("factorDifus = 1,1,1 (neutral"), std::string::npos)
        << formatText(r);
    EXPECT_TRUE(r.passed) << formatText(r);

    CheckOptions o;
    o.set = {parseSetArgument("usarEspecular=false")};
    const CheckReport off = checkCase("scaling-uniforms", o);
    EXPECT_FALSE(off.passed) << formatText(off);

    CheckOptions bad;
    bad.set = {parseSetArgument("factorDifus=1,2"), parseSetArgument("nope=1"),
               parseSetArgument("If=1,1,1")};
    const CheckReport b = checkCase("scaling-uniforms", bad);
    EXPECT_EQ(b.interface.errors.size(), 3u) << formatText(b);
    EXPECT_THROW(parseSetArgument("factorDifus"), llum::UsageError);
    EXPECT_THROW(parseSetArgument("factorDifus=1,x"), llum::UsageError);
}

TEST(CheckValues, ALeftoverPositionIsGivenTheScenesLight) {
    // uniform vec4 llumFocus, no synonym, used without View, per vertex; the colour and the
    // ambient are constants. Subtracted from the vertex's position, it is posFocus by its use;
    // the probes move it, and the mistake is named; the colour is read back with llum's light
    // at the eye.
    const CheckReport r = checkCase("leftover-position");
    ASSERT_TRUE(r.compiled) << r.compileError;
    ASSERT_NE(r.interface.find("posFocus"), nullptr) << formatText(r);
    EXPECT_EQ(r.interface.find("posFocus")->variable.name, "llumFocus");
    EXPECT_TRUE(r.interface.find("posFocus")->fromUse);
    EXPECT_TRUE(r.interface.values.empty()) << formatText(r);
    EXPECT_FALSE(r.fixedLight.fitted) << formatText(r);
    // The colour and the ambient are read from the program exactly, at their lines.
    EXPECT_TRUE(std::find(r.notes.begin(), r.notes.end(),
                          "the light colour (If) is a constant in the shader, read from the "
                          "program: colFocus (vert:17) = (0.9, 0.7, 0.5), used in llum's "
                          "probes") != r.notes.end())
        << formatText(r);
    EXPECT_TRUE(std::find(r.notes.begin(), r.notes.end(),
                          "the ambient light (Ia) is a constant in the shader, read from the "
                          "program: llumAmbient (vert:18) = (0.2, 0.2, 0.2), used in llum's "
                          "probes") != r.notes.end())
        << formatText(r);
    EXPECT_EQ(probe(r, "close-light").status, ProbeStatus::Fail) << formatText(r);
    EXPECT_STREQ(verdict(r), "fail");
    EXPECT_EQ(ids(r), (std::vector<std::string>{"per-vertex", "light-not-in-eye-space"}))
        << formatText(r);
}

TEST(CheckNames, NumberedLightsAreALightArray) {
    // posFocus0/posFocus1 with colFocus0/colFocus1, and llum1/llum2 with colLlum1/colLlum2:
    // mapped as two-light arrays, so two-lights runs too; ambient constant 0.2 read back.
    for (const char* pair : {"numbered-lights", "numbered-llum"}) {
        const CheckReport r = checkCase(pair);
        ASSERT_TRUE(r.compiled) << r.compileError;
        ASSERT_NE(r.interface.find("posFocus"), nullptr) << formatText(r);
        EXPECT_EQ(r.interface.find("posFocus")->numbered.size(), 2u) << formatText(r);
        EXPECT_EQ(r.interface.lightSlots(), 2);
        ASSERT_NE(r.interface.find("If"), nullptr) << formatText(r);
        EXPECT_EQ(r.interface.find("If")->numbered.size(), 2u);
        EXPECT_TRUE(r.interface.leftover.empty()) << formatText(r);
        for (const ProbeResult& p : r.probes)
            EXPECT_EQ(p.status, ProbeStatus::Pass) << pair << " " << p.probe << ": " << p.reason;
        EXPECT_STREQ(verdict(r), "pass") << formatText(r);
        EXPECT_EQ(ids(r), std::vector<std::string>{"per-fragment"}) << formatText(r);
    }
}

TEST(CheckValues, AnObserverUniformIsGivenTheCamera) {
    // Constant light (1,1,1) in SCA, V from uniform vec3 posObs (SCA) multiplied by view:
    // correct once posObs is the camera; the light is still read back from the shader.
    const CheckReport r = checkCase("observer-uniform");
    ASSERT_TRUE(r.compiled) << r.compileError;
    ASSERT_EQ(r.interface.values.size(), 1u) << formatText(r);
    EXPECT_TRUE(r.interface.values[0].sceneEye);
    ASSERT_TRUE(r.fixedLight.fitted) << formatText(r);
    expectNear(r.fixedLight.position, {1.0f, 1.0f, 1.0f}, 0.0f, r);
    expectProbesRan(r);
    EXPECT_STREQ(verdict(r), "pass") << formatText(r);
    EXPECT_EQ(ids(r), std::vector<std::string>{"per-fragment"}) << formatText(r);
    // posObs left at the point (1, 1, 1) instead: V is wrong, and a value --set gives does not
    // stop the light from being read back.
    CheckOptions o;
    o.set["posObs"] = {1.0f, 1.0f, 1.0f};
    const CheckReport w = checkCase("observer-uniform", o);
    EXPECT_TRUE(w.fixedLight.fitted) << formatText(w);
    EXPECT_STREQ(verdict(w), "fail") << formatText(w);
}
