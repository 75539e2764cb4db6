// llum bench's library side (llum/lecture/Bench.h) without a context: what it prints of the
// times it is given, and the one median the bench and the sweep take.
#include "llum/lecture/Bench.h"
#include "llum/lecture/RatioInterval.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

using namespace llum;
using namespace llum::lecture;

TEST(Bench, TheMedianOfOddAndEvenCountsAndOfNone) {
    EXPECT_EQ(median({}), 0.0);
    EXPECT_EQ(median({5.0}), 5.0);
    EXPECT_EQ(median({9.0, 1.0, 4.0}), 4.0);
    EXPECT_EQ(median({9.0, 1.0, 4.0, 2.0}), 3.0); // (2 + 4) / 2
}

namespace {

FrameTimes someTimes() {
    FrameTimes t;
    for (int i = 0; i < 4; ++i) {
        t.finished[i] = 1.0 + i + 0.00049;
        t.pipelined[i] = 0.5 * (i + 1);
        t.cpu[i] = 10.0 * (i + 1) + 0.0006;
        t.covered[i] = 1000;
        t.fragments[i] = 2000 + std::uint64_t(i);
    }
    t.lighting[2] = 250;  // gouraud: per vertex
    t.lighting[3] = 1500; // phong: per fragment
    t.trivial = 0.25;
    t.forwardPhong = {4.5, 4.0, 1500};
    return t;
}

} // namespace

// The JSON names every mode's times rounded to the microsecond, the counts as given, the work
// per covered pixel where there is a counter, and null for what was not measured.
TEST(Bench, TheJsonHasEachModesTimesAndWork) {
    BenchScene l;
    l.loadMs = 12.3456;
    l.triangles = 12;
    l.vertices = 24;
    const nlohmann::json j =
        nlohmann::json::parse(benchJson({"cube.obj", 64, 48, 5}, l, someTimes(), "llvmpipe"));
    EXPECT_EQ(j["model"], "cube.obj");
    EXPECT_EQ(j["triangles"], 12);
    EXPECT_EQ(j["width"], 64);
    EXPECT_EQ(j["frames"], 5);
    EXPECT_EQ(j["device"], "llvmpipe");
    EXPECT_DOUBLE_EQ(j["load_ms"].get<double>(), 12.346);
    EXPECT_TRUE(j["normals_ms"].is_null());
    EXPECT_DOUBLE_EQ(j["frame_ms"]["none"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(j["frame_ms"]["phong"].get<double>(), 4.0);
    EXPECT_DOUBLE_EQ(j["cpu_frame_ms"]["flat"].get<double>(), 20.001);
    EXPECT_DOUBLE_EQ(j["pipelined_frame_ms"]["gouraud"].get<double>(), 1.5);
    EXPECT_FALSE(j.contains("fragment_invocations")); // no invocation counter
    EXPECT_EQ(j["lighting_evaluations"]["phong"], 1500);
    EXPECT_FALSE(j["lighting_evaluations"].contains("flat"));
    EXPECT_DOUBLE_EQ(j["lighting_per_covered_pixel"]["gouraud"].get<double>(), 0.25);
    EXPECT_DOUBLE_EQ(j["lighting_per_covered_pixel"]["phong"].get<double>(), 1.5);
    EXPECT_DOUBLE_EQ(j["forward_phong"]["frame_ms"].get<double>(), 4.5);
    EXPECT_TRUE(j["deferred_phong"].is_null());
    EXPECT_DOUBLE_EQ(j["trivial_frame_ms"].get<double>(), 0.25);
    EXPECT_GT(j["peak_rss_mb"].get<double>(), 0.0);
}

TEST(Bench, TheTextHasOneLinePerMode) {
    BenchScene l;
    l.normalsMs = 2.5;
    const std::string text = benchText({"cube.obj", 64, 48, 5}, l, someTimes(), "llvmpipe");
    EXPECT_NE(text.find("model      cube.obj\n"), std::string::npos) << text;
    EXPECT_NE(text.find("frame 64x48       median of 5 (each finished)"), std::string::npos)
        << text;
    EXPECT_NE(text.find("  gouraud     3.000 ms          |    1.500 ms |   30.001 ms\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("  phong    " + std::string(15 - 4, ' ') + "2003 | " +
                        std::string(20 - 4, ' ') + "1500 | 1000\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("(no counter)"), std::string::npos) << text;
}
