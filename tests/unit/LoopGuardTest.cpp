// The page's cap on a stage's loops (llum/glsl/LoopGuard.h), text against text. That a capped
// endless loop lets the page go on is the browser test's (web/tests/yours.test.mjs).
#include "llum/glsl/LoopGuard.h"
#include "llum/glsl/GlslEs.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace llum::glsl;

TEST(LoopGuard, EveryLoopTestsTheCounterOnItsOwnLine) {
    const std::string fs = R"(#version 330 core
#define REPEAT for (int k = 0; k < 2; ++k)
uniform int numFocus;
out vec4 FragColor;
// while (true) in a comment is no loop
void main()
{
    vec3 forward = vec3(0);
    for (int i = 0; i < numFocus; ++i)
        forward += vec3(1);
    int j = 0;
    while (j < 3) { j += 1; }
    do { j -= 1; } while (j > 0);
    for (;;) { break; }
    FragColor = vec4(forward, 1);
}
)";
    const EsTranslation t = toGlslEs(fs, EsStage::Fragment);
    ASSERT_TRUE(t.ok) << t.why;
    const GuardedStage g = guardLoops(t.text, 256);
    EXPECT_EQ(g.loops, 4);
    const std::string want = R"(#version 300 es
precision highp float;
precision highp int; int llumTurns = 0; bool llumLoop() { return ++llumTurns <= 256; }
#define REPEAT for (int k = 0; k < 2; ++k)
uniform int numFocus;
out vec4 FragColor;
// while (true) in a comment is no loop
void main()
{
    vec3 forward = vec3(0.0);
    for (int i = 0; llumLoop() && ( i < numFocus); ++i)
        forward += vec3(1.0);
    int j = 0;
    while (llumLoop() && (j < 3)) { j += 1; }
    do { j -= 1; } while (llumLoop() && (j > 0));
    for (; llumLoop();) { break; }
    FragColor = vec4(forward, 1.0);
}
)";
    EXPECT_EQ(g.text, want);
    EXPECT_EQ(std::count(g.text.begin(), g.text.end(), '\n'),
              std::count(t.text.begin(), t.text.end(), '\n'));
}

TEST(LoopGuard, AStageWithoutLoopsOrWithoutThePrecisionLineIsUnchanged) {
    const std::string es = "#version 300 es\nprecision highp float;\nprecision highp int;\n"
                           "out vec4 c;\nvoid main() { c = vec4(1.0); }\n";
    const GuardedStage none = guardLoops(es, 256);
    EXPECT_EQ(none.loops, 0);
    EXPECT_EQ(none.text, es);
    const std::string own = "#version 300 es\nprecision mediump float;\nout vec4 c;\n"
                            "void main() { for (int i = 0; i < 2; ++i) c = vec4(1.0); }\n";
    EXPECT_EQ(guardLoops(own, 256).text, own);
}
