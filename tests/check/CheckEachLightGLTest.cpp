// Every light judged: a mistake only in the camera light's term, a mistake in each of two
// lights, a correct camera light given in SCO, and a light array whose loop body has a mistake
// (tests/data/check-program). Each pair's verdict, stage, ids and lines.
#include "check/CheckProgramExpect.h"

#include "llum/check/Check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

using namespace llum;
using namespace llum::check;
using namespace llum::check::test;

namespace {

CheckOptions withExercise(const std::string& name) {
    CheckOptions o;
    o.exercise = readExerciseFile(dir(name) / "exercise.json");
    return o;
}

CheckReport run(const std::string& name, const CheckOptions& o) {
    return checkShaders(dir(name) / "student.vert", dir(name) / "student.frag", o);
}

bool hasNoteWith(const CheckReport& r, const std::string& a, const std::string& b) {
    return std::any_of(r.program.notes.begin(), r.program.notes.end(), [&](const std::string& n) {
        return n.find(a) != std::string::npos && n.find(b) != std::string::npos;
    });
}

} // namespace

TEST(CheckEachLightGL, AMistakeOnlyInTheCameraLightIsNamedAtItsLine) {
    // posFocusCam is given in SCO (the exercise's camera light): view * it is wrong, and only
    // that light's term shows it; the scene light is right.
    const std::string name = "focus-camera-amb-view";
    expectProgram(
        name, "per-fragment",
        {{"light-not-in-eye-space", "fragment", "vec3 Lcam = normalize(camSCO.xyz - vertSCO);"}},
        withExercise(name));
    const CheckReport r = run(name, withExercise(name));
    EXPECT_TRUE(hasNoteWith(r, "the light colFocusCam (a camera light, given in SCO",
                            "1 mistake of its own"))
        << formatText(r);
    const auto d = std::find_if(r.diagnoses.begin(), r.diagnoses.end(), [](const Diagnosis& x) {
        return x.id == "light-not-in-eye-space";
    });
    ASSERT_NE(d, r.diagnoses.end()) << formatText(r);
    EXPECT_EQ(d->text.rfind("the light colFocusCam: frag:", 0), 0u) << d->text;
}

TEST(CheckEachLightGL, ACorrectCameraLightGivenInSCOPasses) {
    // The same with posFocusCam used as given: no light names anything, though in the scene
    // light's reading posFocusCam's statement equals the light taken in SCA (it is not judged
    // there).
    const std::string name = "focus-camera-correcte";
    expectProgram(name, "per-fragment", {}, withExercise(name));
    const CheckReport r = run(name, withExercise(name));
    EXPECT_TRUE(hasNoteWith(r, "the light colFocusCam (a camera light", "no mistake of its own"))
        << formatText(r);
}

TEST(CheckEachLightGL, EachOfTwoLightsHasItsOwnMistake) {
    // The scene light without view (in SCA), the camera light (at the eye, no position
    // uniform) without its specular term.
    const std::string name = "dos-focus-dos-errors";
    expectProgram(
        name, "per-fragment",
        {{"light-not-in-eye-space", "fragment", "vec3 L = normalize(posFocus - vertSCO);"},
         {"no-specular", "fragment", "FragColor = vec4(color, 1);"}},
        withExercise(name));
    const CheckReport r = run(name, withExercise(name));
    EXPECT_TRUE(hasNoteWith(r,
                            "the light colFocusCam (a camera light, given in SCO: no uniform "
                            "gives its position: the exercise's camera light",
                            "1 mistake of its own"))
        << formatText(r);
}

TEST(CheckEachLightGL, ALightArrayLoopBodyMistakeIsNamed) {
    // Both lights of the array are drawn together: the mistake of the loop's body shows.
    expectProgram("bucle-focus-w-zero", "per-fragment",
                  {{"light-w-zero", "fragment", "vec3 L = normalize(focus - vertSCO);"}});
}

TEST(CheckEachLightGL, ALightWithNoPositionAndNoCameraNameIsNotJudgedAtTheEye) {
    // The car's headlights (constants moved by TGCotxe, one colour uniform for both) are no
    // camera light: said, not judged as one.
    const CheckReport r = run("fars-cotxe", CheckOptions{});
    EXPECT_TRUE(hasNoteWith(r, "the light colFars is not judged on its own", "camera light"))
        << formatText(r);
    EXPECT_FALSE(hasNoteWith(r, "the light colFars (", "judged on its own")) << formatText(r);
}

TEST(CheckEachLightGL, ThreeNamedLightsAreEachJudged) {
    const CheckReport r = run("tres-focus-noms", CheckOptions{});
    EXPECT_TRUE(hasNoteWith(r, "the light colFocusLateral (a scene light, in SCA: no --exercise",
                            "its position posFocusLateral) judged on its own, the others off: "
                            "no mistake of its own"))
        << formatText(r);
    EXPECT_TRUE(hasNoteWith(r, "the light colFocusCamera (a camera light, given in SCO",
                            "no mistake of its own"))
        << formatText(r);
}

TEST(CheckEachLightGL, AMistakeOnlyInASecondSceneLightIsNamedAtItsLine) {
    // Three named lights; the lateral scene light (posFocusLateral, in SCA) is used without
    // view: named in its own reading, at its line; the images (the lateral light off) pass.
    const std::string name = "focus-lateral-sense-view";
    expectProgram(name, "per-fragment",
                  {{"light-not-in-eye-space", "fragment",
                    "vec3 Llat = normalize(posFocusLateral - vertSCO);"}});
    const CheckReport r = run(name, CheckOptions{});
    EXPECT_TRUE(
        hasNoteWith(r, "the light colFocusLateral (a scene light, in SCA", "1 mistake of its own"))
        << formatText(r);
    EXPECT_TRUE(hasNoteWith(r, "the light colFocusCamera (a camera light", "no mistake of its own"))
        << formatText(r);
}
