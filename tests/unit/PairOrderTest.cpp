// A pair given the wrong way round, told from the texts (swappedPairMessage): the sure signs
// (gl_Position written, a fragment-only built-in) decide; a vertex shader that forgot
// gl_Position is not called a fragment shader for its `out vec4` varying.
#include "llum/check/StudentProgram.h"

#include <gtest/gtest.h>

using namespace llum::check;

namespace {

// A student's Phong pair, in the course's style, with its usual slips.
const char* VERTEX = R"(#version 330 core
in vec3 vertex;
in vec3 normal;
uniform mat4 proj, view, TG;
out vec4 vertSCO;   // la posicio en SCO
out vec3 normalSCO;
void main() {
    vertSCO = view * TG * vec4(vertex, 1.0);
    normalSCO = mat3(view * TG) * normal; // TODO: NormalMatrix
    gl_Position = proj * vertSCO;
}
)";

const char* FRAGMENT = R"(#version 330 core
in vec4 vertSCO;
in vec3 normalSCO;
uniform vec3 posFocus;
uniform vec3 colFocus;
out vec4 FragColor;
vec3 Difus(vec3 N, vec3 L) { return colFocus * max(0.0, dot(N, L)); }
void main() {
    // gl_Position = vertSCO;  (ja no)
    vec3 L = normalize(posFocus - vertSCO.xyz);
    FragColor = vec4(Difus(normalize(normalSCO), L), 1);
}
)";

std::string message(const char* vertex, const char* fragment) {
    return swappedPairMessage({"a.vert", vertex, "b.frag", fragment});
}

bool has(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

} // namespace

TEST(PairOrder, ARightPairSaysNothing) {
    EXPECT_EQ(message(VERTEX, FRAGMENT), "");
}

TEST(PairOrder, SwappedFilesAreNamedWithTheOrderToGiveThem) {
    const std::string m = message(FRAGMENT, VERTEX);
    EXPECT_EQ(m, "the files are swapped: b.frag writes gl_Position (a vertex shader) and a.vert "
                 "writes FragColor (a fragment shader): give the vertex shader first (b.frag "
                 "a.vert)");
}

TEST(PairOrder, ACommentOrAComparisonIsNoWrite) {
    // The fragment shader above holds `gl_Position =` in a comment only.
    EXPECT_FALSE(writesPosition(FRAGMENT));
    EXPECT_TRUE(writesPosition(VERTEX));
    EXPECT_FALSE(writesPosition("void main() { if (gl_Position == vec4(0)) discard; }"));
    EXPECT_TRUE(writesPosition("void main() { gl_Position.xy = vec2(0); }"));
    EXPECT_FALSE(writesPosition("/* gl_Position = x; */ void main() {}"));
}

TEST(PairOrder, TwoVertexShadersAreSaidToBeTwo) {
    const std::string m = message(VERTEX, VERTEX);
    EXPECT_TRUE(has(m, "b.frag: writes gl_Position: a vertex shader given as the fragment shader"))
        << m;
    EXPECT_TRUE(has(m, "both files are vertex shaders")) << m;
}

TEST(PairOrder, AFragmentBuiltInInTheVertexFileTellsWithoutGlPosition) {
    // The "vertex" file discards (only a fragment shader can); the other one forgot gl_Position
    // and writes no colour: swapped.
    const char* fragmentOld = "uniform vec3 Ia;\nvoid main() { if (Ia.r < 0.0) discard; "
                              "gl_FragColor = vec4(Ia, 1); }\n";
    const char* vertexForgot = "in vec3 vertex;\nout vec3 fcolor;\nvoid main() { fcolor = "
                               "vertex; }\n";
    const std::string m = message(fragmentOld, vertexForgot);
    EXPECT_TRUE(has(m, "the files are swapped: a.vert writes gl_FragColor and never gl_Position"))
        << m;
    // Both fragment shaders: said so.
    const std::string both = message(fragmentOld, FRAGMENT);
    EXPECT_TRUE(has(both, "a fragment shader given as the vertex shader")) << both;
}

TEST(PairOrder, AVertexShaderThatForgotGlPositionIsNotCalledAFragmentShader) {
    // Its `out vec4 vertSCO` is a varying: no sure sign, so nothing is said here (llum check
    // goes on to judge it; render and view refuse it as never writing gl_Position).
    const char* forgot = R"(in vec3 vertex;
uniform mat4 view, TG;
out vec4 vertSCO;
void main() { vertSCO = view * TG * vec4(vertex, 1.0); }
)";
    EXPECT_EQ(message(forgot, FRAGMENT), "");
}
