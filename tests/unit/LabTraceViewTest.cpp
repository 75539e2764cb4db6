// The inspector's view of a trace (llum/lab/TraceView.h): the departure with the source line
// above it, the verdict, and each line's kind.
#include "llum/lab/TraceView.h"

#include <gtest/gtest.h>

using namespace llum::lab;

TEST(LabTraceView, TheDepartureComesWithItsSourceLineAndValues) {
    const std::string trace = "frag:11 | vec3 N = normalize(normal);\n"
                              "frag:12 | vec3 L = normalize(posLlum - P);\n"
                              "      | L = (0.6, 0.0, 0.8)\n"
                              "      | reference (0.6, 0.0, 0.8)\n"
                              "  >>> | float d = dot(N, L);\n"
                              "yours: the traced colour does NOT match the drawn pixel\n";
    const TraceView t = traceView(trace);
    ASSERT_TRUE(t.departure);
    ASSERT_TRUE(t.before.has_value());
    EXPECT_EQ(*t.before, "frag:12 | vec3 L = normalize(posLlum - P);\n"
                         "      | L = (0.6, 0.0, 0.8)\n"
                         "      | reference (0.6, 0.0, 0.8)");
    EXPECT_EQ(t.departureLine, "  >>> | float d = dot(N, L);");
    ASSERT_EQ(t.verdicts.size(), 1u);
    EXPECT_EQ(t.verdicts[0].kind, TraceLine::Mismatch);
    EXPECT_EQ(t.verdicts[0].text, "yours: the traced colour does NOT match the drawn pixel");
    EXPECT_TRUE(t.separated);
    ASSERT_EQ(t.lines.size(), 6u);
    const TraceLine::Kind kinds[] = {TraceLine::Plain, TraceLine::Plain,     TraceLine::Value,
                                     TraceLine::Value, TraceLine::Departure, TraceLine::Mismatch};
    for (std::size_t i = 0; i < 6; ++i)
        EXPECT_EQ(t.lines[i].kind, kinds[i]) << t.lines[i].text;
    EXPECT_EQ(t.lines[1].text, "frag:12 | vec3 L = normalize(posLlum - P);");
}

TEST(LabTraceView, ATraceWithoutADepartureOrAVerdictIsItsLines) {
    const TraceView none = traceView("yours: the trace timed out\n");
    EXPECT_FALSE(none.departure);
    EXPECT_TRUE(none.verdicts.empty());
    EXPECT_FALSE(none.separated);
    ASSERT_EQ(none.lines.size(), 1u);
    EXPECT_EQ(none.lines[0].kind, TraceLine::Mismatch);
    // A departure on the first line has nothing above it.
    const TraceView first = traceView("  >>> | x = 1;\nthe colour matches the drawn pixel");
    ASSERT_TRUE(first.departure);
    EXPECT_FALSE(first.before.has_value());
    ASSERT_EQ(first.verdicts.size(), 1u);
    EXPECT_EQ(first.verdicts[0].kind, TraceLine::Match);
    EXPECT_EQ(first.verdicts[0].text, "the colour matches the drawn pixel");
    EXPECT_EQ(first.lines.back().kind, TraceLine::Match);
}
