// llum check's mapping by use (mapByUse): uniforms whose names say nothing, given the light's
// roles by how the shaders' source uses them (no GL: active variables written by hand).
#include "llum/check/Check.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

using namespace llum::check;

namespace {

const std::vector<ActiveVariable> ATTRIBUTES = {
    {"vertex", GL_FLOAT_VEC3, 1},  {"normal", GL_FLOAT_VEC3, 1},  {"matamb", GL_FLOAT_VEC3, 1},
    {"matdiff", GL_FLOAT_VEC3, 1}, {"matspec", GL_FLOAT_VEC3, 1}, {"matshin", GL_FLOAT, 1}};

std::vector<ActiveVariable> uniforms(std::vector<ActiveVariable> light) {
    std::vector<ActiveVariable> u = {
        {"proj", GL_FLOAT_MAT4, 1}, {"view", GL_FLOAT_MAT4, 1}, {"TG", GL_FLOAT_MAT4, 1}};
    u.insert(u.end(), light.begin(), light.end());
    return u;
}

// The lecture's per-fragment VS: the position and the material carried to the FS.
const char* VERTEX = R"(#version 330 core
in vec3 vertex; in vec3 normal;
in vec3 matamb; in vec3 matdiff; in vec3 matspec; in float matshin;
uniform mat4 proj, view, TG;
out vec3 NSCO; out vec4 VSCO;
out vec3 fmatamb; out vec3 fmatdiff; out vec3 fmatspec; out float fmatshin;
void main() {
    NSCO = inverse(transpose(mat3(view * TG))) * normal;
    VSCO = view * TG * vec4(vertex, 1.0);
    fmatamb = matamb; fmatdiff = matdiff; fmatspec = matspec; fmatshin = matshin;
    gl_Position = proj * VSCO;
}
)";

// A student's FS with the light under names that say nothing (Catalan), passed through
// Ambient(), Difus() and Especular() as the course's code does.
const char* FRAGMENT = R"(#version 330 core
in vec3 NSCO; in vec4 VSCO;
in vec3 fmatamb; in vec3 fmatdiff; in vec3 fmatspec; in float fmatshin;
uniform mat4 view;
uniform vec3 punt;       // on és el focus: intensitat * matdiff no és aquí
uniform vec3 intensitat;
uniform vec3 entorn;
out vec4 FragColor;
vec3 Ambient() { return entorn * fmatamb; }
vec3 Difus(vec3 NormSCO, vec3 L, vec3 colFocus) {
    vec3 colRes = vec3(0);
    if (dot(L, NormSCO) > 0) colRes = colFocus * fmatdiff * dot(L, NormSCO);
    return colRes;
}
vec3 Especular(vec3 NormSCO, vec3 L, vec4 vertSCO, vec3 colFocus) {
    vec3 R = reflect(-L, NormSCO);
    vec3 V = normalize(-vertSCO.xyz);
    return fmatspec * colFocus * pow(max(0.0, dot(R, V)), fmatshin);
}
void main() {
    vec3 N = normalize(NSCO);
    vec4 puntSCO = view * vec4(punt, 1.0);
    vec3 L = normalize(puntSCO.xyz - VSCO.xyz);
    FragColor = vec4(Ambient() + Difus(N, L, intensitat) + Especular(N, L, VSCO, intensitat), 1);
}
)";

const std::vector<ActiveVariable> CATALAN = {
    {"punt", GL_FLOAT_VEC3, 1}, {"intensitat", GL_FLOAT_VEC3, 1}, {"entorn", GL_FLOAT_VEC3, 1}};

Interface mapped(const std::vector<ActiveVariable>& light, const std::string& vs,
                 const std::string& fs) {
    Interface i = mapInterface(ATTRIBUTES, uniforms(light), {});
    mapByUse(i, vs, fs);
    return i;
}

std::string boundTo(const Interface& i, const char* role) {
    const RoleBinding* b = i.find(role);
    return b ? b->variable.name : "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
    return s;
}

bool has(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}

} // namespace

TEST(CheckUseMapping, PositionColourAndAmbientFoundByUse) {
    const Interface before = mapInterface(ATTRIBUTES, uniforms(CATALAN), {});
    ASSERT_EQ(before.find("posFocus"), nullptr) << "no name says it";
    const Interface i = mapped(CATALAN, VERTEX, FRAGMENT);
    EXPECT_EQ(boundTo(i, "posFocus"), "punt");
    EXPECT_EQ(boundTo(i, "If"), "intensitat");
    EXPECT_EQ(boundTo(i, "Ia"), "entorn");
    for (const char* role : {"posFocus", "If", "Ia"}) {
        EXPECT_TRUE(i.find(role)->fromUse) << role;
        EXPECT_FALSE(has(i.missing, role)) << role;
    }
    EXPECT_TRUE(i.leftover.empty());
    EXPECT_TRUE(i.unmapped.empty());
    EXPECT_EQ(i.lightSlots(), 1);
}

TEST(CheckUseMapping, PerVertexInTheVertexShaderWithAConstructor) {
    const std::string vs = R"(#version 330 core
in vec3 vertex; in vec3 normal; in vec3 matamb; in vec3 matdiff; in vec3 matspec; in float matshin;
uniform mat4 proj, view, TG;
uniform vec3 p; uniform vec3 c;
out vec3 fcolor;
void main() {
    vec4 vertSCO = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize(vec3(view * vec4(p, 1.0)) - vertSCO.xyz);
    fcolor = matamb * vec3(0.2) + c * matdiff * max(0.0, dot(N, L));
    gl_Position = proj * vertSCO;
}
)";
    const Interface i = mapped({{"p", GL_FLOAT_VEC3, 1}, {"c", GL_FLOAT_VEC3, 1}}, vs,
                               "in vec3 fcolor; out vec4 o; void main() { o = vec4(fcolor, 1); }");
    EXPECT_EQ(boundTo(i, "posFocus"), "p");
    EXPECT_EQ(boundTo(i, "If"), "c");
    EXPECT_TRUE(has(i.missing, "Ia")) << "the ambient light is a constant here";
}

TEST(CheckUseMapping, WhatTheSourceDoesNotTellStaysUnmapped) {
    // Two uniforms multiplying kd: neither is the light colour.
    const std::string twoColours =
        replaced(FRAGMENT, "colFocus * fmatdiff", "colFocus * fmatdiff * altre");
    std::vector<ActiveVariable> four = CATALAN;
    four.push_back({"altre", GL_FLOAT_VEC3, 1});
    const Interface a = mapped(four, VERTEX, twoColours);
    EXPECT_EQ(boundTo(a, "If"), "") << "intensitat and altre both multiply kd";
    EXPECT_EQ(boundTo(a, "Ia"), "entorn");
    EXPECT_EQ(boundTo(a, "posFocus"), "punt");
    EXPECT_TRUE(has(a.missing, "If"));
    // A name in a comment is no use: only the comment multiplies intensitat by matdiff.
    const std::string commented =
        replaced(replaced(FRAGMENT, "Difus(N, L, intensitat)", "Difus(N, L, vec3(1))"),
                 "Especular(N, L, VSCO, intensitat)", "Especular(N, L, VSCO, vec3(1))");
    EXPECT_EQ(boundTo(mapped(CATALAN, VERTEX, commented), "If"), "");
    // The observer's position subtracted from the vertex is not the light's.
    const std::string observer =
        replaced(FRAGMENT, "normalize(-vertSCO.xyz)", "normalize(posObs - vertSCO.xyz)");
    std::vector<ActiveVariable> withObserver = CATALAN;
    withObserver.push_back({"posObs", GL_FLOAT_VEC3, 1});
    const Interface o = mapped(withObserver, VERTEX, observer);
    EXPECT_EQ(boundTo(o, "posFocus"), "punt");
    EXPECT_TRUE(std::any_of(o.leftover.begin(), o.leftover.end(),
                            [](const ActiveVariable& v) { return v.name == "posObs"; }));
    // Used both as a colour and a position: no role.
    const std::string both = replaced(FRAGMENT, "entorn * fmatamb", "punt * fmatamb");
    EXPECT_EQ(boundTo(mapped(CATALAN, VERTEX, both), "posFocus"), "");
}

TEST(CheckUseMapping, ARoleANameGaveIsKept) {
    // If is found by its name; intensitat multiplies kd too, but the role is taken.
    const std::string named = replaced(FRAGMENT, "Difus(N, L, intensitat)", "Difus(N, L, If)");
    std::vector<ActiveVariable> light = CATALAN;
    light.push_back({"If", GL_FLOAT_VEC3, 1});
    const Interface i = mapped(light, VERTEX, named);
    EXPECT_EQ(boundTo(i, "If"), "If");
    EXPECT_FALSE(i.find("If")->fromUse);
    EXPECT_TRUE(std::any_of(i.leftover.begin(), i.leftover.end(),
                            [](const ActiveVariable& v) { return v.name == "intensitat"; }));
}

TEST(CheckUseMapping, TextNoCompilerWouldTakeIsReadWithoutHarm) {
    // Parentheses a million deep, unbalanced, an unterminated comment: nothing found, no crash.
    const std::string deep = std::string(1000000, '(') + "punt - vertex" + std::string(10, ')');
    for (const std::string& fs : {deep, std::string(")))) punt - ;;; {{ }"),
                                  std::string("/* punt - vertex"), std::string()}) {
        Interface i = mapInterface(ATTRIBUTES, uniforms(CATALAN), {});
        mapByUse(i, fs, fs);
        EXPECT_EQ(i.find("If"), nullptr);
        EXPECT_EQ(i.find("Ia"), nullptr);
    }
}

TEST(CheckUseMapping, AChainOf84000CopiesIsFollowedWithoutRecursion) {
    // b0=b1; b1=b2; ... (issue 27): the copies' union-find recursed once per link and
    // overflowed the stack; now the roles are found as without the chain, the chain's end
    // taken for what it is: copies of one another.
    std::string chain;
    for (int k = 0; k < 84000; ++k)
        chain += "b" + std::to_string(k) + "=b" + std::to_string(k + 1) + ";";
    std::string fragment = FRAGMENT;
    fragment.insert(fragment.find("out vec4 FragColor;"), "#if 0\n" + chain + "\n#endif\n");
    const Interface i = mapped(CATALAN, VERTEX, fragment);
    EXPECT_EQ(boundTo(i, "posFocus"), "punt");
    EXPECT_EQ(boundTo(i, "If"), "intensitat");
    EXPECT_EQ(boundTo(i, "Ia"), "entorn");
}

TEST(CheckUseMapping, DeclarationsWithNoEndAreReadInLinearTime) {
    // `float f(` a hundred thousand times, no `)`: each was scanned to the end of the text
    // (quadratic); and a hundred thousand calls into one another, each to its own end.
    std::string opens, calls = "vec3 Difus(vec3 a) { return a; }\n";
    for (int k = 0; k < 100000; ++k) {
        opens += "float f" + std::to_string(k) + "(";
        calls += "Difus(";
    }
    const auto start = std::chrono::steady_clock::now();
    for (const std::string& fs : {opens, calls}) {
        Interface i = mapInterface(ATTRIBUTES, uniforms(CATALAN), {});
        mapByUse(i, VERTEX, fs);
        EXPECT_EQ(i.find("If"), nullptr);
    }
    // Linear: seconds (28 s under ASan with the fuzzers' coverage, 2026-12-22); quadratic would
    // be 10^10 steps, hours. The bound tells the two apart on any machine.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              150.0);
}

TEST(CheckUseMapping, TheMostItReadsTakesSecondsNotHours) {
    // 64 candidate uniforms (the most it reads by use) and about a million tokens (the most
    // too: two files of 1 MiB): every candidate against every product and difference.
    std::vector<ActiveVariable> light;
    for (int k = 0; k < 64; ++k)
        light.push_back({"u" + std::to_string(k), GL_FLOAT_VEC3, 1});
    std::string fs;
    for (int k = 0; fs.size() < (1u << 20) - 64; ++k)
        fs += "c" + std::to_string(k % 97) + " = u" + std::to_string(k % 64) + " * fmatdiff - x" +
              std::to_string(k % 89) + ";\n";
    const auto start = std::chrono::steady_clock::now();
    Interface i = mapInterface(ATTRIBUTES, uniforms(light), {});
    ASSERT_EQ(i.leftover.size(), 64u);
    mapByUse(i, VERTEX, fs);
    EXPECT_EQ(i.find("If"), nullptr) << "64 uniforms used alike: none is the light's colour";
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              30.0);
}
