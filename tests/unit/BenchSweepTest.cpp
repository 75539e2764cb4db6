// `llum bench --sweep`'s options read into the sweep, and the table's row, without a context
// (lecture::BenchSweep).
#include "llum/lecture/BenchSweep.h"

#include "llum/core/Error.h"

#include <gtest/gtest.h>

#include <string>

using namespace llum;
using namespace llum::lecture;

TEST(BenchSweep, TheOptionsNarrowTheSweep) {
    SweepArgs a;
    a.quick = true;
    const SweepConfig quick = sweepConfig(a);
    EXPECT_EQ(quick.resolutions, SweepConfig::quick().resolutions);
    EXPECT_EQ(quick.minPairs, SweepConfig::quick().minPairs);
    a.quick = false;
    a.resolutions = {64, 8192};
    a.maxTriangles = 20000; // 2 n^2 <= 20000: the grids of side 1, 10, 32 and 100
    a.frames = 9;
    a.budgetSeconds = 2.5;
    const SweepConfig c = sweepConfig(a);
    EXPECT_EQ(c.resolutions, (std::vector<int>{64, 8192}));
    EXPECT_EQ(c.gridSides, (std::vector<int>{1, 10, 32, 100}));
    EXPECT_EQ(c.minPairs, 9);
    EXPECT_DOUBLE_EQ(c.budgetMs, 2500.0);
    EXPECT_EQ(c.lightCounts, SweepConfig{}.lightCounts);
}

TEST(BenchSweep, AResolutionOutOfRangeOrNoMeshLeftIsAUsageError) {
    SweepArgs a;
    a.resolutions = {256, 8193};
    try {
        sweepConfig(a);
        FAIL() << "8193 accepted";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "--resolutions: 8193 is not in 1..8192");
    }
    a.resolutions = {0};
    EXPECT_THROW(sweepConfig(a), UsageError);
    a.resolutions.clear();
    a.maxTriangles = 1;
    try {
        sweepConfig(a);
        FAIL() << "no mesh left, accepted";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "--max-triangles 1 leaves no mesh (the smallest has 2 triangles)");
    }
}

TEST(BenchSweep, ARowIsPrintedInTheHeadersColumns) {
    SweepRow row;
    row.resolution = 512;
    row.triangles = 200;
    row.vertices = 121;
    row.shading = Shading::Gouraud;
    row.lights = 8;
    row.frameMs = 1.23456;
    row.queried.vertex = 121;
    row.queried.fragment = 4096;
    row.computedVertex = 121;
    row.coveredPixels = 4000;
    EXPECT_EQ(sweepRowLine(row), " 512x512        200      121 gouraud      8      1.235         "
                                 "121        4096         121        4000  \n");
    const std::string header = sweepHeader();
    EXPECT_EQ(header.rfind("      res triangles vertices    mode lights  median ms", 0), 0u)
        << header;
    // A gouraud row carries no interval; a phong row its cell's.
    row.shading = Shading::Phong;
    row.ratio.pairs = 10;
    row.ratio.median = 1.5;
    row.ratio.low = 1.4;
    row.ratio.high = 1.6;
    row.ratio.confidence = 0.98;
    const std::string phong = sweepRowLine(row);
    EXPECT_EQ(phong.substr(phong.size() - describeInterval(row.ratio).size() - 1),
              describeInterval(row.ratio) + "\n");
}
