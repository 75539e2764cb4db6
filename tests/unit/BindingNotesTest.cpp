// The interface as bound, in words (llum/check/BindingNotes.h): an interface built by hand,
// its lines written out in full.
#include "llum/check/BindingNotes.h"

#include <gtest/gtest.h>

using namespace llum::check;

namespace {

RoleBinding role(const std::string& r, const std::string& variable) {
    RoleBinding b;
    b.role = r;
    b.variable.name = variable;
    return b;
}

UniformValue value(const std::string& name, bool set, bool position, bool eye) {
    UniformValue u;
    u.name = name;
    u.fromSet = set;
    u.scenePosition = position;
    u.sceneEye = eye;
    return u;
}

} // namespace

TEST(BindingNotes, EachRoleItsVariableTheSpaceTheMissingAndTheNeutralValues) {
    Interface roles;
    roles.bound = {role("vertex", "vertex"), role("posFocus", "posFocus"), role("If", "colFocus")};
    roles.missing = {"NormalMatrix", "numLights"};
    roles.values = {value("posFocusNou", false, true, false), value("posObs", false, false, true),
                    value("brillantor", false, false, false), value("k", true, false, false)};
    roles.errors = {"--names: no variable 'llumX'"};
    EXPECT_EQ(bindingNotes(roles, LightSpace::World),
              (std::vector<std::string>{"bound: vertex, posFocus, If = colFocus",
                                        "the light's position is given in SCA (world space)",
                                        "no uniform or attribute for: NormalMatrix, numLights",
                                        "posFocusNou: no role, given the light's position",
                                        "posObs: no role, given the camera's position",
                                        "brillantor: no role, given a neutral value",
                                        "--names: no variable 'llumX'"}));
    EXPECT_EQ(bindingNotes(roles, LightSpace::Eye)[1],
              "the light's position is given in SCO (eye space)");
}

TEST(BindingNotes, NothingBoundNothingSaid) {
    EXPECT_TRUE(bindingNotes(Interface{}, LightSpace::World).empty());
    Interface noLight;
    noLight.bound = {role("vertex", "pos")};
    EXPECT_EQ(bindingNotes(noLight, LightSpace::Eye),
              (std::vector<std::string>{"bound: vertex = pos"}));
}
