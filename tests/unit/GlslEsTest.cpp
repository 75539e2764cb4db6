// The course's GLSL as GLSL ES 3.00 (llum/glsl/GlslEs.h), text against text: every integer
// literal's fate, the varyings' locations, what cannot be translated and the lines. That the
// translations compile and draw as the originals is TraceGLTest's GlslEs test (on llvmpipe,
// which takes GLSL ES 3.00 in a desktop context).
#include "llum/glsl/GlslEs.h"

#include <gtest/gtest.h>

using namespace llum::glsl;

TEST(GlslEs, IntegerLiteralsBecomeFloatsWhereGlsl330ConvertsThem) {
    const std::string fs = R"(#version 330 core
in vec3 NormSCO;
uniform int modeLlum;
uniform vec3 posFocus[2];
uniform int numFocus;
out vec4 FragColor;
vec3 Difus(vec3 N, int k) { return N * float(k); }
int quin() { return 1; }
float quant() { return 1; }
void main()
{
    vec3 c = vec3(0);
    for (int i = 0; i < numFocus; ++i)
        c += max(dot(NormSCO, posFocus[i]), 0) * vec3(1, 1, 1);
    if (modeLlum == 1 || 2 == modeLlum)
        c = pow(c, vec3(2));
    int j = 3 * numFocus + 1;
    j = (j * 7 + 1) % 1000;
    c += Difus(NormSCO, 2) * posFocus[1].x;
    FragColor = vec4(c, 1);
}
)";
    const EsTranslation t = toGlslEs(fs, EsStage::Fragment);
    ASSERT_TRUE(t.ok) << t.why;
    const std::string want = R"(#version 300 es
precision highp float;
precision highp int;
in vec3 NormSCO;
uniform int modeLlum;
uniform vec3 posFocus[2];
uniform int numFocus;
out vec4 FragColor;
vec3 Difus(vec3 N, int k) { return N * float(k); }
int quin() { return 1; }
float quant() { return 1.0; }
void main()
{
    vec3 c = vec3(0.0);
    for (int i = 0; i < numFocus; ++i)
        c += max(dot(NormSCO, posFocus[i]), 0.0) * vec3(1.0, 1.0, 1.0);
    if (modeLlum == 1 || 2 == modeLlum)
        c = pow(c, vec3(2.0));
    int j = 3 * numFocus + 1;
    j = (j * 7 + 1) % 1000;
    c += Difus(NormSCO, 2) * posFocus[1].x;
    FragColor = vec4(c, 1.0);
}
)";
    EXPECT_EQ(t.text, want);
    EXPECT_EQ(t.literalsConverted, 8);
    // Two lines added after the version line: line 5 is the student's 3 (uniform int modeLlum).
    ASSERT_GE(t.lineOf.size(), 6u);
    EXPECT_EQ(t.lineOf[1], 1);
    EXPECT_EQ(t.lineOf[2], 1);
    EXPECT_EQ(t.lineOf[3], 1);
    EXPECT_EQ(t.lineOf[5], 3);
}

TEST(GlslEs, VaryingsLoseTheirLocationsAttributesAndOutputsKeepThem) {
    const std::string vs =
        "#version 330 core // el curs\n"
        "#extension GL_ARB_separate_shader_objects : enable\n"
        "layout(location = 0) in vec3 vertex;\n"
        "layout(location = 1) out vec3 NormSCO;\n"
        "layout (location=2) flat out int llum;\n"
        "void main() { NormSCO = vertex; llum = 1; gl_Position = vec4(vertex, 1); }\n";
    const EsTranslation v = toGlslEs(vs, EsStage::Vertex);
    ASSERT_TRUE(v.ok) << v.why;
    EXPECT_NE(v.text.find("layout(location = 0) in vec3 vertex;"), std::string::npos) << v.text;
    EXPECT_NE(v.text.find("\n out vec3 NormSCO;"), std::string::npos) << v.text;
    EXPECT_NE(v.text.find("\n flat out int llum;"), std::string::npos) << v.text;
    EXPECT_EQ(v.text.find("#extension"), std::string::npos);
    EXPECT_NE(v.text.find("llum = 1;"), std::string::npos); // an int varying stays int
    EXPECT_NE(v.text.find("vec4(vertex, 1.0)"), std::string::npos);
    const std::string fs =
        "#version 330\nlayout(location = 1) in vec3 NormSCO;\n"
        "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(NormSCO, 1); }\n";
    const EsTranslation f = toGlslEs(fs, EsStage::Fragment);
    ASSERT_TRUE(f.ok) << f.why;
    EXPECT_NE(f.text.find("\n in vec3 NormSCO;"), std::string::npos) << f.text;
    EXPECT_NE(f.text.find("layout(location = 0) out vec4 c;"), std::string::npos);
}

TEST(GlslEs, WhatCannotBeTranslatedIsNamedAtItsLine) {
    const auto why = [](const std::string& text) {
        const EsTranslation t = toGlslEs(text, EsStage::Fragment);
        EXPECT_FALSE(t.ok);
        return std::to_string(t.line) + ": " + t.why;
    };
    EXPECT_EQ(why("#version 330 core\nnoperspective in vec3 N;\nvoid main() {}\n"),
              "2: noperspective: GLSL ES 3.00 interpolates every varying with perspective");
    EXPECT_EQ(why("#version 330 core\nout vec4 c;\nvoid main() {\n  double d = 1.0;\n}\n"),
              "4: double: GLSL ES 3.00 has no double precision");
    EXPECT_EQ(why("#version 330 core\nin Dades { vec3 N; } d;\nvoid main() {}\n"),
              "2: in Dades { ... }: GLSL ES 3.00 has no interface blocks between the stages");
    EXPECT_EQ(why("void main() {}\n"),
              "1: no #version line first: the page takes the course's GLSL, #version 330 core "
              "(or 400 to 460)");
    EXPECT_EQ(why("#version 120\nvoid main() {}\n"),
              "1: #version 120 : the page takes #version 330 core to 460 core");
    // A comment naming a construct is no use of it.
    EXPECT_TRUE(
        toGlslEs("#version 330 core\n// noperspective\nvoid main() {}\n", EsStage::Vertex).ok);
}

TEST(GlslEs, ACompileLogNamesTheStudentsLines) {
    const EsTranslation t = toGlslEs(
        "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(x);\n}\n", EsStage::Fragment);
    ASSERT_TRUE(t.ok);
    // ANGLE's form and Mesa's: the translation's line 6 is the student's line 4.
    EXPECT_EQ(mapCompileLog("ERROR: 0:6: 'x' : undeclared identifier\n", t, "student.frag"),
              "ERROR: student.frag:4: 'x' : undeclared identifier\n");
    EXPECT_EQ(mapCompileLog("0:6(12): error: `x' undeclared", t, "student.frag"),
              "student.frag:4(12): error: `x' undeclared");
}

TEST(GlslEs, ACommentAboveTheVersionLineGoesBelowIt) {
    // Desktop GLSL takes comments before #version; GLSL ES 3.00 takes nothing there (ANGLE:
    // "#version directive must occur on the first line"). The comment moves one line down,
    // the lines after the version line two, as always.
    const std::string fs = "// the stages disagree\n\n#version 330 core\nout vec4 c;\n"
                           "void main() {\n  c = vec4(x);\n}\n";
    const EsTranslation t = toGlslEs(fs, EsStage::Fragment);
    ASSERT_TRUE(t.ok) << t.why;
    EXPECT_EQ(t.text, "#version 300 es\n// the stages disagree\n\nprecision highp float;\n"
                      "precision highp int;\nout vec4 c;\nvoid main() {\n  c = vec4(x);\n}\n");
    // Line by line: the version line (1) is the student's 3, the comment (2) the student's 1,
    // the blank line (3) the student's 2, the precision lines (4, 5) the version's 3, and
    // `c = vec4(x)` (8) the student's 6.
    const std::vector<int> want = {0, 3, 1, 2, 3, 3, 4, 5, 6, 7, 7};
    ASSERT_GE(t.lineOf.size(), 10u);
    for (std::size_t l = 1; l <= 9; ++l)
        EXPECT_EQ(t.lineOf[l], want[l]) << "line " << l;
    EXPECT_EQ(mapCompileLog("ERROR: 0:8: 'x' : undeclared identifier", t, "student.frag"),
              "ERROR: student.frag:6: 'x' : undeclared identifier");
}
