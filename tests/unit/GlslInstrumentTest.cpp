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
