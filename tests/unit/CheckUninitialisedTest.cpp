// uninitialised-variable follows the program's blocks: a variable given a value on every path
// before it is read is no mistake; one given a value in one branch only, or in a loop that may
// not run, is, named at the read. The programs are read only (no OpenGL).
#include "check/Uninitialised.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace llum;
using llum::check::Diagnosis;

namespace {

// The lines named, for a fragment shader whose main() is `body`.
std::vector<int> flagged(const std::string& body) {
    const std::string text = "#version 330 core\n"      // 1
                             "uniform int numFocus;\n"  // 2
                             "uniform vec3 colFocus;\n" // 3
                             "in vec3 N;\n"             // 4
                             "out vec4 FragColor;\n"    // 5
                             "void main()\n"            // 6
                             "{\n" +                    // 7
                             body +
                             "}\n"; // 8...
    const glsl::StageReading r = glsl::readStage(glsl::Stage::Fragment, text, "student.frag");
    EXPECT_TRUE(r.read) << (r.notes.empty() ? "" : r.notes[0]);
    std::vector<Diagnosis> out;
    check::uninitialisedReads(r, "fragment", out, text);
    std::vector<int> lines;
    for (const Diagnosis& d : out) {
        EXPECT_EQ(d.id, "uninitialised-variable") << d.text;
        EXPECT_EQ(d.file, "fragment");
        lines.push_back(d.line);
    }
    return lines;
}

} // namespace

TEST(CheckUninitialised, ASumNeverStartedIsNamedAtItsFirstRead) {
    EXPECT_EQ(flagged("    vec3 color;\n"        // 8
                      "    color += colFocus;\n" // 9
                      "    FragColor = vec4(color, 1.0);\n"),
              std::vector<int>{9});
}

TEST(CheckUninitialised, AValueGivenInOneBranchOnlyIsNamedWhereItIsRead) {
    EXPECT_EQ(flagged("    vec3 color;\n"           // 8
                      "    if (N.z > 0.0)\n"        // 9
                      "        color = colFocus;\n" // 10
                      "    color += vec3(0.1);\n"   // 11
                      "    FragColor = vec4(color, 1.0);\n"),
              std::vector<int>{11});
}

TEST(CheckUninitialised, AValueGivenOnEveryPathIsNoMistake) {
    // Both sides of an if; a side that returns; a loop with constant bounds that runs.
    EXPECT_EQ(flagged("    vec3 color;\n"
                      "    if (N.z > 0.0)\n"
                      "        color = colFocus;\n"
                      "    else\n"
                      "        color = vec3(0.0);\n"
                      "    vec3 extra;\n"
                      "    if (N.x > 0.5) {\n"
                      "        FragColor = vec4(1.0);\n"
                      "        return;\n"
                      "    } else {\n"
                      "        extra = vec3(0.2);\n"
                      "    }\n"
                      "    vec3 llums;\n"
                      "    for (int i = 0; i < 2; i++)\n"
                      "        llums = colFocus;\n"
                      "    float k;\n"
                      "    do {\n"
                      "        k = 1.0;\n"
                      "    } while (k < 0.0);\n"
                      "    FragColor = vec4(color + extra + llums * k, 1.0);\n"),
              std::vector<int>{});
}

TEST(CheckUninitialised, AValueGivenInALoopThatMayNotRunIsNamed) {
    // numFocus may be 0; `i < 0` never runs.
    EXPECT_EQ(flagged("    vec3 llums;\n"                           // 8
                      "    for (int i = 0; i < numFocus; i++)\n"    // 9
                      "        llums = colFocus;\n"                 // 10
                      "    vec3 cap;\n"                             // 11
                      "    for (int i = 0; i < 0; i++)\n"           // 12
                      "        cap = colFocus;\n"                   // 13
                      "    FragColor = vec4(llums + cap, 1.0);\n"), // 14
              (std::vector<int>{14, 14}));
}

TEST(CheckUninitialised, AnIfElseOnTheLoopsFirstTurnGivesTheValue) {
    // The first turn (i = 0) takes the side that assigns; the turns after add to it.
    EXPECT_EQ(flagged("    vec3 color;\n"                      // 8
                      "    for (int i = 0; i < 2; i++) {\n"    // 9
                      "        if (i == 0)\n"                  // 10
                      "            color = colFocus;\n"        // 11
                      "        else\n"                         // 12
                      "            color += colFocus * 0.5;\n" // 13
                      "    }\n"                                // 14
                      "    FragColor = vec4(color, 1.0);\n"),  // 15
              std::vector<int>{});
}

TEST(CheckUninitialised, AnIfElseWhoseFirstTurnReadsFirstIsNamed) {
    // The first turn (i = 0) takes the side that adds: nothing there yet.
    EXPECT_EQ(flagged("    vec3 color;\n"                      // 8
                      "    for (int i = 0; i < 2; i++) {\n"    // 9
                      "        if (i > 0)\n"                   // 10
                      "            color = colFocus;\n"        // 11
                      "        else\n"                         // 12
                      "            color += colFocus * 0.5;\n" // 13
                      "    }\n"                                // 14
                      "    FragColor = vec4(color, 1.0);\n"),  // 15
              std::vector<int>{13});
}

TEST(CheckUninitialised, AnIfElseInALoopThatMayNotRunIsNamedAfterIt) {
    // Right inside the loop, but numFocus may be 0: the read after it is named.
    EXPECT_EQ(flagged("    vec3 color;\n"                          // 8
                      "    for (int i = 0; i < numFocus; i++) {\n" // 9
                      "        if (i == 0)\n"                      // 10
                      "            color = colFocus;\n"            // 11
                      "        else\n"                             // 12
                      "            color += colFocus * 0.5;\n"     // 13
                      "    }\n"                                    // 14
                      "    FragColor = vec4(color, 1.0);\n"),      // 15
              std::vector<int>{15});
}

TEST(CheckUninitialised, ASwitchWithADefaultThatGivesTheValueInEveryCaseIsNoMistake) {
    EXPECT_EQ(flagged("    vec3 color;\n"
                      "    switch (numFocus) {\n"
                      "    case 0:\n"
                      "        color = vec3(0.0);\n"
                      "        break;\n"
                      "    case 1:\n"
                      "    case 2:\n"
                      "        color = colFocus;\n"
                      "        break;\n"
                      "    default:\n"
                      "        if (N.z > 0.0)\n"
                      "            color = colFocus * 2.0;\n"
                      "        else\n"
                      "            color = vec3(1.0);\n"
                      "    }\n"
                      "    FragColor = vec4(color, 1.0);\n"),
              std::vector<int>{});
}

TEST(CheckUninitialised, ASwitchThatMissesAPathIsNamedWhereItIsRead) {
    // No default (numFocus = 5 takes no case); a case that breaks before assigning; a case
    // that falls through into one that adds.
    EXPECT_EQ(flagged("    vec3 a;\n"                             // 8
                      "    switch (numFocus) {\n"                 // 9
                      "    case 0: a = vec3(0.0); break;\n"       // 10
                      "    case 1: a = colFocus; break;\n"        // 11
                      "    }\n"                                   // 12
                      "    vec3 b;\n"                             // 13
                      "    switch (numFocus) {\n"                 // 14
                      "    case 0: break;\n"                      // 15
                      "    default: b = colFocus;\n"              // 16
                      "    }\n"                                   // 17
                      "    vec3 c;\n"                             // 18
                      "    switch (numFocus) {\n"                 // 19
                      "    case 0: c = colFocus;\n"               // 20
                      "    case 1: c += colFocus; break;\n"       // 21
                      "    default: c = vec3(0.0);\n"             // 22
                      "    }\n"                                   // 23
                      "    FragColor = vec4(a + b + c, 1.0);\n"), // 24
              (std::vector<int>{21, 24, 24}));
}
