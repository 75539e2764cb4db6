// The instrumented copy's text (its values are checked on the driver by TraceGLTest).
#include "llum/glsl/Instrument.h"

#include <gtest/gtest.h>

using namespace llum::glsl;

TEST(GlslInstrument, WrapsABracelessBranchAndRenamesMain) {
    const std::string fs = R"(#version 330 core
in vec3 N;
out vec4 FragColor;
void main()
{
    vec3 c = vec3(0);
    if (N.z > 0.0)
        c = N;
    FragColor = vec4(c, 1);
}
)";
    const StageReading r = readStage(Stage::Fragment, fs, "f.frag");
    ASSERT_TRUE(r.read);
    const Instrumented i = instrumentFragment(r, fs, 3, {});
    ASSERT_TRUE(i.ok) << i.why;
    EXPECT_NE(i.text.find("{ c = N; if (llumTr_C[1] < 16)"), std::string::npos) << i.text;
    EXPECT_NE(i.text.find("void llumTr_main()"), std::string::npos);
    EXPECT_NE(i.text.find("layout(location = 4) out vec4 llumTr_o3;"), std::string::npos);
    // Sites: the three statements, then the varying N at main's start.
    ASSERT_EQ(i.sites.size(), 4u);
    EXPECT_EQ(i.sites[3].kind, TraceSite::Kind::Input);
    EXPECT_EQ(r.variables[std::size_t(i.sites[3].variables[0])].name, "N");
    // Re-reading the instrumented copy works (it is valid GLSL).
    const StageReading again = readStage(Stage::Fragment, i.text, "instrumented.frag");
    EXPECT_TRUE(again.read) << (again.notes.empty() ? "" : again.notes[0]);
}

TEST(GlslInstrument, APrefixTheStudentUsesIsNotTaken) {
    const std::string fs = "#version 330 core\nout vec4 c;\nfloat llumTr_x = 1.0;\n"
                           "void main() { c = vec4(llumTr_x); }\n";
    const StageReading r = readStage(Stage::Fragment, fs, "f.frag");
    ASSERT_TRUE(r.read);
    const Instrumented i = instrumentFragment(r, fs, 2, {});
    ASSERT_TRUE(i.ok);
    EXPECT_EQ(i.first, "llumTr1_first");
}

TEST(GlslInstrument, TheTrianglesIndexComesFromTheVertexStageAsAFlatVarying) {
    // gl_PrimitiveID is not in GLSL ES 3.00 (WebGL2): the vertex stage passes gl_VertexID / 3
    // of a draw whose triangles have corners of their own, after the student's main (which
    // may return early), and the fragment's facts read it. Names fresh in both stages.
    const std::string vs = "#version 330 core\nin vec3 vertex;\nfloat llumTr_k = 2.0;\n"
                           "void main() {\n    gl_Position = vec4(vertex * llumTr_k, 1.0);\n"
                           "    if (vertex.x > 0.0)\n        return;\n}\n";
    const std::string fs = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
    const StageReading rf = readStage(Stage::Fragment, fs, "f.frag");
    const StageReading rv = readStage(Stage::Vertex, vs, "v.vert");
    ASSERT_TRUE(rf.read && rv.read);
    const Instrumented f = instrumentFragment(rf, fs, 2, {}, vs);
    ASSERT_TRUE(f.ok) << f.why;
    EXPECT_EQ(f.triangle, "llumTr1_triangle"); // llumTr_ is the vertex stage's
    EXPECT_NE(f.text.find("flat in int llumTr1_triangle;"), std::string::npos) << f.text;
    EXPECT_NE(f.text.find("vec4(float(llumTr1_triangle), float(llumTr1_object)"),
              std::string::npos);
    EXPECT_EQ(f.text.find("gl_PrimitiveID"), std::string::npos);
    const Instrumented v = withTriangleIndex(rv, vs, f.triangle);
    ASSERT_TRUE(v.ok) << v.why;
    EXPECT_EQ(v.text, "#version 330 core\nflat out int llumTr1_triangle;\n\nin vec3 vertex;\n"
                      "float llumTr_k = 2.0;\nvoid llumTr1_triangle_main() {\n"
                      "    gl_Position = vec4(vertex * llumTr_k, 1.0);\n"
                      "    if (vertex.x > 0.0)\n        return;\n}\n\nvoid main() {\n"
                      "    llumTr1_triangle_main();\n    llumTr1_triangle = gl_VertexID / 3;\n}\n");
    const StageReading again = readStage(Stage::Vertex, v.text, "indexed.vert");
    EXPECT_TRUE(again.read) << (again.notes.empty() ? "" : again.notes[0]);
}
