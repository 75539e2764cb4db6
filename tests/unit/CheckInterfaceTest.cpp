// llum check's interface mapping: active variables -> roles by synonyms and type (no GL).
#include "llum/check/Check.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

using namespace llum::check;

namespace {

std::vector<ActiveVariable> lectureUniforms() {
    return {{"proj", GL_FLOAT_MAT4, 1},     {"view", GL_FLOAT_MAT4, 1}, {"TG", GL_FLOAT_MAT4, 1},
            {"posFocus", GL_FLOAT_VEC3, 1}, {"If", GL_FLOAT_VEC3, 1},   {"Ia", GL_FLOAT_VEC3, 1}};
}

std::vector<ActiveVariable> lectureAttributes() {
    return {{"vertex", GL_FLOAT_VEC3, 1},  {"normal", GL_FLOAT_VEC3, 1},
            {"matamb", GL_FLOAT_VEC3, 1},  {"matdiff", GL_FLOAT_VEC3, 1},
            {"matspec", GL_FLOAT_VEC3, 1}, {"matshin", GL_FLOAT, 1}};
}

} // namespace

TEST(CheckInterface, LectureNamesMapToTheirRoles) {
    const Interface i = mapInterface(lectureAttributes(), lectureUniforms(), {});
    for (const char* role : {"vertex", "normal", "matamb", "matdiff", "matspec", "matshin", "proj",
                             "view", "TG", "posFocus", "If", "Ia"})
        EXPECT_NE(i.find(role), nullptr) << role;
    EXPECT_EQ(i.lightSlots(), 1);
    EXPECT_TRUE(i.unmapped.empty());
    EXPECT_TRUE(i.errors.empty());
}

TEST(CheckInterface, SynonymsAreCaseInsensitiveAndTyped) {
    const std::vector<ActiveVariable> u = {
        {"Proj", GL_FLOAT_MAT4, 1},     {"View", GL_FLOAT_MAT4, 1},
        {"TG", GL_FLOAT_MAT4, 1},       {"posFocus", GL_FLOAT_VEC4, 1},
        {"colFocus", GL_FLOAT_VEC3, 1}, {"llumAmbient", GL_FLOAT_VEC3, 1}};
    const Interface i = mapInterface(lectureAttributes(), u, {});
    EXPECT_EQ(i.find("proj")->variable.name, "Proj");
    EXPECT_EQ(i.find("view")->variable.name, "View");
    EXPECT_EQ(i.find("posFocus")->variable.type, unsigned(GL_FLOAT_VEC4));
    EXPECT_EQ(i.find("If")->variable.name, "colFocus");
    EXPECT_EQ(i.find("Ia")->variable.name, "llumAmbient");
    // A name of the right spelling but the wrong type is not taken.
    const Interface wrong = mapInterface(lectureAttributes(), {{"posFocus", GL_FLOAT_MAT4, 1}}, {});
    EXPECT_EQ(wrong.find("posFocus"), nullptr);
    EXPECT_EQ(wrong.unmapped.size(), 1u);
}

TEST(CheckInterface, ArraysAndCounts) {
    const Interface i = mapInterface(lectureAttributes(),
                                     {{"posFocus[0]", GL_FLOAT_VEC3, 4},
                                      {"colorFocus[0]", GL_FLOAT_VEC3, 4},
                                      {"numFocus", GL_INT, 1}},
                                     {});
    EXPECT_EQ(i.lightSlots(), 4);
    EXPECT_NE(i.find("numLights"), nullptr);
}

TEST(CheckInterface, MissingRolesAreReportedNotGuessed) {
    auto u = lectureUniforms();
    u.pop_back(); // Ia: a const in the shader
    u.push_back({"elMeuAmbient", GL_FLOAT_VEC3, 1});
    const Interface i = mapInterface(lectureAttributes(), u, {});
    EXPECT_EQ(i.find("Ia"), nullptr);
    EXPECT_NE(std::find(i.missing.begin(), i.missing.end(), "Ia"), i.missing.end());
    ASSERT_EQ(i.unmapped.size(), 1u);
    EXPECT_EQ(i.unmapped[0], "uniform elMeuAmbient (vec3)");
}

TEST(CheckInterface, NamesOverride) {
    auto u = lectureUniforms();
    u.push_back({"elMeuAmbient", GL_FLOAT_VEC3, 1});
    const Interface i = mapInterface(lectureAttributes(), u,
                                     {{"Ia", "elMeuAmbient"}, {"bogus", "x"}, {"If", "nothing"}});
    EXPECT_EQ(i.find("Ia")->variable.name, "elMeuAmbient");
    EXPECT_TRUE(i.find("Ia")->fromNames);
    EXPECT_EQ(i.find("If"), nullptr);
    EXPECT_EQ(i.errors.size(), 2u); // "bogus" is no role; "nothing" is no uniform
}

TEST(CheckInterface, SpaceSuffixesAndCatalanOrSpanishLightNames) {
    // posFocusSCO: the role with its space; colorFoco, luzAmbiente: Spanish; llumAmbient
    // stays Catalan. The suffix is a hint, the role is what is left.
    const std::vector<ActiveVariable> u = {
        {"proj", GL_FLOAT_MAT4, 1},      {"view", GL_FLOAT_MAT4, 1},
        {"TG", GL_FLOAT_MAT4, 1},        {"posFocusSCO", GL_FLOAT_VEC4, 1},
        {"colorFoco", GL_FLOAT_VEC3, 1}, {"luzAmbiente", GL_FLOAT_VEC3, 1}};
    const Interface i = mapInterface(lectureAttributes(), u, {});
    ASSERT_NE(i.find("posFocus"), nullptr);
    EXPECT_EQ(i.find("posFocus")->variable.name, "posFocusSCO");
    EXPECT_EQ(i.find("posFocus")->spaceHint, "SCO");
    ASSERT_NE(i.find("If"), nullptr);
    EXPECT_EQ(i.find("If")->variable.name, "colorFoco");
    ASSERT_NE(i.find("Ia"), nullptr);
    EXPECT_EQ(i.find("Ia")->variable.name, "luzAmbiente");
    EXPECT_TRUE(i.leftover.empty());

    const std::vector<ActiveVariable> world = {{"lightPos_World", GL_FLOAT_VEC3, 1},
                                               {"posFocus_SCA", GL_FLOAT_VEC3, 1}};
    const Interface w = mapInterface({}, world, {});
    ASSERT_NE(w.find("posFocus"), nullptr);
    EXPECT_EQ(w.find("posFocus")->spaceHint, "SCA");
    // Only one light: the second is left over, and named as such.
    ASSERT_EQ(w.leftover.size(), 1u);
}

TEST(CheckInterface, LeftoverPositionsTakeTheScenesLight) {
    // Names that are no synonym: a position-like vec3/vec4 is given the scene's light
    // position; a colour, a direction, a factor or an array keep the neutral 1s.
    const std::vector<ActiveVariable> u = {
        {"elMeuFocus", GL_FLOAT_VEC3, 1},    {"llumFocus", GL_FLOAT_VEC4, 1},
        {"colorDelFocus", GL_FLOAT_VEC3, 1}, {"dirLlum", GL_FLOAT_VEC3, 1},
        {"factorDifus", GL_FLOAT_VEC3, 1},   {"focusExtra[0]", GL_FLOAT_VEC3, 2}};
    Interface i = mapInterface(lectureAttributes(), u, {});
    assignValues(i, u, {});
    auto value = [&](const std::string& n) {
        for (const UniformValue& v : i.values)
            if (v.name == n)
                return v;
        ADD_FAILURE() << "no value " << n;
        return UniformValue{};
    };
    EXPECT_TRUE(value("elMeuFocus").scenePosition);
    EXPECT_TRUE(value("llumFocus").scenePosition);
    EXPECT_FALSE(value("colorDelFocus").scenePosition);
    EXPECT_FALSE(value("dirLlum").scenePosition);
    EXPECT_FALSE(value("factorDifus").scenePosition);
    EXPECT_FALSE(value("focusExtra[1]").scenePosition);
    // --set wins over the scene's position.
    i = mapInterface(lectureAttributes(), u, {});
    assignValues(i, u, {{"elMeuFocus", {1.0f, 2.0f, 3.0f}}});
    EXPECT_FALSE(value("elMeuFocus").scenePosition);
    EXPECT_EQ(value("elMeuFocus").value, (std::vector<float>{1.0f, 2.0f, 3.0f}));
}

TEST(CheckInterface, NumberedLightsAreALightArray) {
    std::vector<ActiveVariable> u = {{"view", GL_FLOAT_MAT4, 1},
                                     {"posFocus1", GL_FLOAT_VEC3, 1},
                                     {"posFocus0", GL_FLOAT_VEC3, 1},
                                     {"colFocus0", GL_FLOAT_VEC3, 1},
                                     {"colFocus1", GL_FLOAT_VEC3, 1}};
    Interface i = mapInterface(lectureAttributes(), u, {});
    ASSERT_NE(i.find("posFocus"), nullptr);
    EXPECT_EQ(i.find("posFocus")->numbered, (std::vector<std::string>{"posFocus0", "posFocus1"}));
    EXPECT_EQ(i.lightSlots(), 2);
    ASSERT_NE(i.find("If"), nullptr);
    EXPECT_EQ(i.find("If")->numbered, (std::vector<std::string>{"colFocus0", "colFocus1"}));
    EXPECT_TRUE(i.leftover.empty());
    // llum1, llum2: numbered from 1; a single numbered name, or a gap, is no array.
    u = {{"llum1", GL_FLOAT_VEC4, 1}, {"llum2", GL_FLOAT_VEC4, 1}};
    i = mapInterface(lectureAttributes(), u, {});
    ASSERT_NE(i.find("posFocus"), nullptr);
    EXPECT_EQ(i.find("posFocus")->numbered, (std::vector<std::string>{"llum1", "llum2"}));
    u = {{"posFocus0", GL_FLOAT_VEC3, 1}, {"posFocus2", GL_FLOAT_VEC3, 1}};
    i = mapInterface(lectureAttributes(), u, {});
    EXPECT_EQ(i.find("posFocus"), nullptr);
    u = {{"posFocus1", GL_FLOAT_VEC3, 1}};
    i = mapInterface(lectureAttributes(), u, {});
    EXPECT_EQ(i.find("posFocus"), nullptr);
}

TEST(CheckInterface, AnObserverUniformTakesTheCamera) {
    const std::vector<ActiveVariable> u = {{"posObs", GL_FLOAT_VEC3, 1},
                                           {"posCamera", GL_FLOAT_VEC4, 1}};
    Interface i = mapInterface(lectureAttributes(), u, {});
    assignValues(i, u, {});
    ASSERT_EQ(i.values.size(), 2u);
    for (const UniformValue& v : i.values) {
        EXPECT_TRUE(v.sceneEye) << v.name;
        EXPECT_FALSE(v.scenePosition) << v.name;
    }
}
