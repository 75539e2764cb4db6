// llum_glsl's reading of a stage: statements at their lines, variables by storage, constants
// folded, the data flow, and the bounds on hostile text (a note, never a crash or a hang).
#include "llum/glsl/Reading.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

using namespace llum::glsl;

namespace {

std::string file(const std::string& rel) {
    std::ifstream in(std::string(LLUM_TEST_DATA_DIR) + "/" + rel);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

const Statement* statementAt(const StageReading& r, int line) {
    for (const Statement& s : r.statements)
        if (s.line == line)
            return &s;
    return nullptr;
}

std::vector<std::string> names(const StageReading& r, const std::vector<int>& vars) {
    std::vector<std::string> out;
    for (int v : vars)
        out.push_back(r.variables[std::size_t(v)].name);
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST(GlslReading, PhongFragmentStatementsAreAtTheirLinesWithTheirWrites) {
    const StageReading r =
        readStage(Stage::Fragment, file("check/phong/student.frag"), "student.frag");
    ASSERT_TRUE(r.read) << (r.notes.empty() ? "" : r.notes[0]);
    // Ambient() at 19, Difus() 24-27, Especular() 32-40, main 45-48 (the file's own lines).
    const Statement* amb = statementAt(r, 19);
    ASSERT_NE(amb, nullptr);
    EXPECT_EQ(amb->kind, StatementKind::Return);
    EXPECT_EQ(amb->function, "Ambient");
    EXPECT_EQ(amb->text, "return Ia * fmatamb;");
    EXPECT_EQ(amb->returned.name, "vec3");
    const Statement* dif = statementAt(r, 26);
    ASSERT_NE(dif, nullptr);
    EXPECT_EQ(dif->kind, StatementKind::Expression);
    EXPECT_EQ(dif->text, "colRes = colFocus * fmatdiff * dot(L, NormSCO);");
    EXPECT_EQ(names(r, dif->writes), std::vector<std::string>{"colRes"});
    EXPECT_TRUE(dif->braceable); // the if's only statement: wrapped in { } when traced
    const Statement* l = statementAt(r, 47);
    ASSERT_NE(l, nullptr);
    EXPECT_EQ(l->kind, StatementKind::Declaration);
    EXPECT_EQ(l->text, "vec3 L = normalize(focusSCO.xyz - VSCO.xyz);");
    EXPECT_EQ(names(r, l->reads), (std::vector<std::string>{"VSCO", "focusSCO"}));
    EXPECT_NE(std::find(l->builtins.begin(), l->builtins.end(), "normalize"), l->builtins.end());
    const Statement* out = statementAt(r, 48);
    ASSERT_NE(out, nullptr);
    EXPECT_EQ(out->calls, (std::vector<std::string>{"Ambient", "Difus", "Especular"}));
    // Every statement's range is its text.
    const std::string text = file("check/phong/student.frag");
    for (const Statement& s : r.statements) {
        EXPECT_EQ(text[s.end - 1], ';') << s.text;
        EXPECT_LT(s.begin, s.end);
    }
    // 3 in main's declarations, 1 output, Ambient 1, Difus 3, Especular 7.
    EXPECT_EQ(r.statements.size(), 15u);
}

TEST(GlslReading, StorageOfEachVariable) {
    const StageReading r =
        readStage(Stage::Fragment, file("check/phong/student.frag"), "student.frag");
    ASSERT_TRUE(r.read);
    EXPECT_GE(r.variable("posFocus", Storage::Uniform), 0);
    EXPECT_GE(r.variable("NSCO", Storage::In), 0);
    EXPECT_GE(r.variable("FragColor", Storage::Out), 0);
    EXPECT_GE(r.variable("colFocus", Storage::Parameter), 0);
    EXPECT_GE(r.variable("shine", Storage::Local), 0);
    EXPECT_EQ(r.variable("posFocus", Storage::Local), -1);
    const Function* dif = r.function("Difus");
    ASSERT_NE(dif, nullptr);
    EXPECT_EQ(dif->parameters.size(), 3u);
    EXPECT_EQ(dif->line, 22);
}

TEST(GlslReading, TheOutputDependsOnTheLightThroughTheHelpers) {
    const StageReading r =
        readStage(Stage::Fragment, file("check/phong/student.frag"), "student.frag");
    ASSERT_TRUE(r.read);
    const std::vector<std::string> deps =
        names(r, r.dependencies(r.variable("FragColor", Storage::Out)));
    for (const char* n : {"posFocus", "view", "If", "Ia", "NSCO", "VSCO", "fmatdiff", "fmatspec",
                          "fmatshin", "fmatamb", "L", "shine"})
        EXPECT_NE(std::find(deps.begin(), deps.end(), n), deps.end()) << n;
    const std::vector<std::string> b = r.builtinsTowards(r.variable("FragColor", Storage::Out));
    for (const char* n : {"normalize", "dot", "reflect", "pow", "max", "matrix*vector"})
        EXPECT_NE(std::find(b.begin(), b.end(), n), b.end()) << n;
}

TEST(GlslReading, ConstantsAreFoldedFromTheSource) {
    const std::string fs = R"(#version 330 core
in vec3 N;
out vec4 FragColor;
const float LLUNY = 10.0;
vec3 llumAmbient = vec3(0.2);
void main()
{
    vec3 posFocus = vec3(0, 7, 5); // en SCA
    vec3 colFocus = vec3(0.8, 0.8, 0.8);
    colFocus = colFocus * 0.5;
    FragColor = vec4(llumAmbient + posFocus * LLUNY + colFocus, 1);
}
)";
    const StageReading r = readStage(Stage::Fragment, fs, "f.frag");
    ASSERT_TRUE(r.read) << r.notes[0];
    const int pos = r.variable("posFocus", Storage::Local);
    ASSERT_GE(pos, 0);
    EXPECT_EQ(r.variables[std::size_t(pos)].constant, (std::vector<double>{0, 7, 5}));
    const int amb = r.variable("llumAmbient", Storage::Global);
    ASSERT_GE(amb, 0);
    ASSERT_EQ(r.variables[std::size_t(amb)].constant.size(), 3u);
    EXPECT_FLOAT_EQ(float(r.variables[std::size_t(amb)].constant[1]), 0.2f);
    const int col = r.variable("colFocus", Storage::Local);
    ASSERT_GE(col, 0);
    EXPECT_TRUE(r.variables[std::size_t(col)].constant.empty()); // assigned again at line 10
}

TEST(GlslReading, OutParametersAndLoopsAndMultipleDeclarators) {
    const std::string fs = R"(#version 330 core
in vec3 N;
uniform vec3 posFocus[2];
out vec4 FragColor;
void Difus(in vec3 n, out vec3 col) { col = max(dot(n, vec3(0, 0, 1)), 0.0) * vec3(1); }
void main()
{
    vec3 suma = vec3(0), c;
    float a = 1.0, b = 2.0;
    for (int i = 0; i < 2; ++i) {
        Difus(N + posFocus[i], c);
        suma += c * a * b;
    }
    if (suma.x > 1.0) return;
    FragColor = vec4(suma, 1);
}
)";
    const StageReading r = readStage(Stage::Fragment, fs, "f.frag");
    ASSERT_TRUE(r.read) << r.notes[0];
    const Statement* call = statementAt(r, 11);
    ASSERT_NE(call, nullptr);
    EXPECT_EQ(names(r, call->writes), std::vector<std::string>{"c"});
    EXPECT_EQ(call->calls, std::vector<std::string>{"Difus"});
    const Statement* ab = statementAt(r, 9);
    ASSERT_NE(ab, nullptr);
    EXPECT_EQ(names(r, ab->writes), (std::vector<std::string>{"a", "b"})); // one statement
    const Statement* sum = statementAt(r, 12);
    ASSERT_NE(sum, nullptr);
    // The loop's condition reads i: a control dependence of what the body writes.
    EXPECT_EQ(names(r, sum->reads), (std::vector<std::string>{"a", "b", "c", "i", "suma"}));
    // The for's own `int i = 0` is in its header: not traced.
    const Statement* header = statementAt(r, 10);
    ASSERT_NE(header, nullptr);
    EXPECT_FALSE(header->traceable);
    const std::vector<std::string> deps =
        names(r, r.dependencies(r.variable("FragColor", Storage::Out)));
    EXPECT_NE(std::find(deps.begin(), deps.end(), "posFocus"), deps.end());
    EXPECT_NE(std::find(deps.begin(), deps.end(), "col"), deps.end());
}

TEST(GlslReading, EachCallSiteIsItsOwnInTheDataFlow) {
    // A camera light and a scene light through the same helpers: what each light's term
    // depends on is that call's arguments, not the other call's. A parameter asked about
    // directly (colF, inside Difus) takes every call site's argument.
    const std::string fs = R"(#version 330 core
in vec3 NormSCO;
in vec3 vertSCO;
uniform mat4 view;
uniform vec3 posFocus;    // el focus d'escena, en SCA
uniform vec3 colFocus;
uniform vec3 colFocusCam; // el focus de camera
out vec4 FragColor;
vec3 Difus(vec3 N, vec3 L, vec3 colF)
{
    vec3 colRes = vec3(0);
    if (dot(L, N) > 0)
        colRes = colF * dot(L, N);
    return colRes;
}
void calculaL(vec3 posF, out vec3 L)
{
    L = normalize(posF - vertSCO);
}
void main()
{
    vec3 N = normalize(NormSCO);
    vec3 Lesc, Lcam;
    calculaL((view * vec4(posFocus, 1.0)).xyz, Lesc);
    calculaL(vec3(0.0), Lcam);
    vec3 escena = Difus(N, Lesc, colFocus);
    vec3 camera = Difus(normalize(N), Lcam, colFocusCam);
    FragColor = vec4(escena + camera, 1);
}
)";
    const StageReading r = readStage(Stage::Fragment, fs, "f.frag");
    ASSERT_TRUE(r.read) << r.notes[0];
    ASSERT_EQ(r.calls.size(), 4u); // 2 calculaL, 2 Difus (normalize is a built-in)
    auto depsOf = [&](const char* name, Storage storage) {
        return names(r, r.dependencies(r.variable(name, storage)));
    };
    auto has = [](const std::vector<std::string>& v, const char* n) {
        return std::find(v.begin(), v.end(), n) != v.end();
    };
    const std::vector<std::string> escena = depsOf("escena", Storage::Local);
    EXPECT_TRUE(has(escena, "colFocus"));
    EXPECT_TRUE(has(escena, "posFocus"));
    EXPECT_TRUE(has(escena, "view"));
    EXPECT_TRUE(has(escena, "vertSCO"));
    EXPECT_TRUE(has(escena, "NormSCO"));
    EXPECT_TRUE(has(escena, "colRes")); // the way inside Difus
    EXPECT_FALSE(has(escena, "colFocusCam"));
    EXPECT_FALSE(has(escena, "Lcam"));
    const std::vector<std::string> camera = depsOf("camera", Storage::Local);
    EXPECT_TRUE(has(camera, "colFocusCam"));
    EXPECT_TRUE(has(camera, "Lcam"));
    EXPECT_TRUE(has(camera, "NormSCO")); // through the nested normalize(N)
    EXPECT_FALSE(has(camera, "colFocus"));
    EXPECT_FALSE(has(camera, "posFocus")); // the camera light is vec3(0.0) in SCO
    EXPECT_FALSE(has(camera, "view"));
    // The out parameter: Lesc comes from posFocus through view, Lcam not.
    EXPECT_TRUE(has(depsOf("Lesc", Storage::Local), "posFocus"));
    EXPECT_FALSE(has(depsOf("Lcam", Storage::Local), "posFocus"));
    EXPECT_TRUE(has(depsOf("Lcam", Storage::Local), "vertSCO"));
    // The output has both; Difus's colF, asked alone, both colours.
    const std::vector<std::string> out = depsOf("FragColor", Storage::Out);
    EXPECT_TRUE(has(out, "colFocus") && has(out, "colFocusCam") && has(out, "posFocus"));
    const std::vector<std::string> colF = depsOf("colF", Storage::Parameter);
    EXPECT_TRUE(has(colF, "colFocus") && has(colF, "colFocusCam"));
}

TEST(GlslReading, HostileTextGetsANoteNotACrash) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    std::string deep = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(";
    for (int i = 0; i < 5000; ++i)
        deep += "(";
    deep += "1.0";
    for (int i = 0; i < 5000; ++i)
        deep += ")";
    deep += "); }\n";
    StageReading r = readStage(Stage::Fragment, deep, "deep.frag");
    EXPECT_FALSE(r.read);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("nested 5002 deep"), std::string::npos) << r.notes[0];

    std::string bomb = "#version 330 core\n#define A0 x\n";
    for (int i = 1; i <= 40; ++i)
        bomb += "#define A" + std::to_string(i) + " A" + std::to_string(i - 1) + " A" +
                std::to_string(i - 1) + "\n";
    bomb += "out vec4 c;\nvoid main() { float x = 1.0; c = vec4(A40); }\n";
    r = readStage(Stage::Fragment, bomb, "bomb.frag");
    EXPECT_FALSE(r.read);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("macros expand"), std::string::npos) << r.notes[0];

    std::string chain = "#version 330 core\nout vec4 c;\nvoid main() { float x = 1.0 ";
    for (int i = 0; i < 20000; ++i)
        chain += "+ x ";
    chain += "; c = vec4(x); }\n";
    r = readStage(Stage::Fragment, chain, "chain.frag");
    EXPECT_FALSE(r.read);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("tokens: too long"), std::string::npos) << r.notes[0];

    r = readStage(Stage::Fragment, std::string(MAX_READ_BYTES + 1, ' '), "big.frag");
    EXPECT_FALSE(r.read);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("too big to read"), std::string::npos);

    // Recursion (which GLSL forbids) reads; the data flow ends.
    r = readStage(Stage::Fragment,
                  "#version 330 core\nout vec4 c;\nfloat f(float x) { return f(x) + 1.0; }\n"
                  "void main() { c = vec4(f(1.0)); }\n",
                  "rec.frag");
    EXPECT_TRUE(r.read);
    EXPECT_FALSE(r.dependencies(r.variable("c", Storage::Out)).empty());

    // What glslang cannot read is a note with its reason.
    r = readStage(Stage::Fragment, "#version 330 core\nvoid main() { undeclared = 1.0; }\n",
                  "bad.frag");
    EXPECT_FALSE(r.read);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("undeclared"), std::string::npos) << r.notes[0];
    EXPECT_LT(std::chrono::duration<double>(clock::now() - start).count(), 30.0);
}

TEST(GlslReading, LineDirectivesDoNotMoveTheLines) {
    const std::string fs = "#version 330 core\nout vec4 c;\n#line 100\nvoid main()\n{\n"
                           "    c = vec4(1.0);\n}\n";
    const StageReading r = readStage(Stage::Fragment, fs, "l.frag");
    ASSERT_TRUE(r.read);
    ASSERT_EQ(r.statements.size(), 1u);
    EXPECT_EQ(r.statements[0].line, 6);
}
