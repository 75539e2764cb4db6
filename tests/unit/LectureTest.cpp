// llum_lecture's logic that needs no OpenGL: the cost sweep's crossovers and CSV, the lecture's
// square under its light, and the plots. Values worked out by hand from the rows given.
#include "llum/lecture/Figures.h"
#include "llum/lecture/LectureScenes.h"
#include "llum/lecture/Plot.h"
#include "llum/lecture/RatioInterval.h"
#include "llum/lecture/Sweep.h"

#include "llum/core/Composite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

using namespace llum;
using namespace llum::lecture;

namespace {

// A cell's interval: the median and the bounds given, at a 96% coverage (9 pairs).
RatioInterval interval(double median, double low, double high) {
    return RatioInterval{9, median, low, high, 1.0 - 20.0 / 512.0};
}

SweepRow row(int resolution, std::size_t triangles, Shading shading, double ms,
             RatioInterval ratio = {}) {
    SweepRow r;
    r.resolution = resolution;
    r.triangles = triangles;
    r.vertices = triangles; // any: not used by the crossover
    r.shading = shading;
    r.lights = 1;
    r.frameMs = ms;
    r.ratio = ratio;
    r.computedVertex = triangles * 3;     // gouraud's lighting evaluations
    r.coveredPixels = std::size_t(10000); // phong's, the same for every mesh
    return r;
}

} // namespace

TEST(LectureSweep, TheCrossoverIsTheSmallestMeshFromWhichPhongIsNotShownDearer) {
    // 256^2: phong dearer at 2 and 200 triangles, borderline at 20k, dearer at 200k
    // and cheaper at 2M. "Not shown dearer for every larger mesh": the crossover is 2M.
    std::vector<SweepRow> rows;
    const std::vector<std::tuple<std::size_t, RatioInterval>> cells = {
        {2, interval(1.5, 1.4, 1.6)},
        {200, interval(1.3, 1.2, 1.4)},
        {20000, interval(1.0, 0.9, 1.2)}, // 1.15 inside: borderline
        {200000, interval(1.3, 1.21, 1.4)},
        {2000000, interval(0.5, 0.45, 0.55)}};
    for (const auto& [tri, ratio] : cells) {
        rows.push_back(row(256, tri, Shading::Gouraud, 1.0, ratio));
        rows.push_back(row(256, tri, Shading::Phong, ratio.median, ratio));
    }
    const std::vector<Crossover> c = crossovers(rows);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].resolution, 256);
    EXPECT_EQ(c[0].lights, 1);
    EXPECT_EQ(c[0].triangles, 2000000u);
    EXPECT_DOUBLE_EQ(c[0].trianglesPerPixel, 2000000.0 / 65536.0);
    EXPECT_EQ(c[0].largestMesh, 2000000u);
    EXPECT_DOUBLE_EQ(c[0].atLargest.median, 0.5);
    ASSERT_EQ(c[0].meshes.size(), 5u);
    EXPECT_EQ(c[0].meshes[2].verdict, CostVerdict::Borderline); // 0.9 to 1.2 holds 1.15
    EXPECT_EQ(c[0].meshes[3].verdict, CostVerdict::Dearer);
    EXPECT_EQ(c[0].meshes[4].verdict, CostVerdict::Cheaper);
    EXPECT_EQ(verdictSentence(c[0]),
              "phong not shown dearer from 2000000 triangles (30.52 triangles per pixel)");
    // By work: phong's 10000 covered pixels against gouraud's 3 vertices per triangle; no
    // dearer from 3334 triangles on (3 * 3334 >= 10000): the smallest mesh measured there is 20k.
    EXPECT_EQ(c[0].countTriangles, 20000u);
}

TEST(LectureSweep, NoCrossoverWhenPhongIsDearerAtTheLargestMesh) {
    const RatioInterval cheaper = interval(0.5, 0.4, 0.6), dearer = interval(2.0, 1.8, 2.2);
    std::vector<SweepRow> rows = {
        row(64, 2, Shading::Gouraud, 1.0, cheaper), row(64, 2, Shading::Phong, 0.5, cheaper),
        row(64, 50, Shading::Gouraud, 1.0, dearer), row(64, 50, Shading::Phong, 2.0, dearer)};
    const std::vector<Crossover> c = crossovers(rows);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].triangles, 0u);
    EXPECT_DOUBLE_EQ(c[0].atLargest.median, 2.0);
    EXPECT_EQ(verdictSentence(c[0]), "phong dearer at the largest mesh measured (50 triangles)");
}

TEST(LectureSweep, OneVerdictEverywhereIsSaidOnce) {
    const RatioInterval dearer = interval(2.0, 1.8, 2.2);
    const std::vector<SweepRow> rows = {
        row(64, 2, Shading::Gouraud, 1.0, dearer), row(64, 2, Shading::Phong, 2.0, dearer),
        row(64, 50, Shading::Gouraud, 1.0, dearer), row(64, 50, Shading::Phong, 2.0, dearer)};
    EXPECT_EQ(verdictSentence(crossovers(rows)[0]), "phong dearer at every mesh size measured");
    const RatioInterval few{3, 2.0, 1.8, 2.2, 0.75}; // 3 pairs: no 95% interval
    const std::vector<SweepRow> unsure = {row(64, 2, Shading::Gouraud, 1.0, few),
                                          row(64, 2, Shading::Phong, 2.0, few)};
    const Crossover c = crossovers(unsure)[0];
    EXPECT_EQ(c.meshes[0].verdict, CostVerdict::NotDistinguishable);
    EXPECT_EQ(verdictSentence(c), "phong not shown dearer at any mesh size measured");
}

TEST(LectureSweep, TheCsvHasAHeaderAndOneLinePerRow) {
    const RatioInterval r = interval(0.4, 0.25, 0.5);
    std::vector<SweepRow> rows = {row(32, 2, Shading::Gouraud, 1.25, r),
                                  row(32, 2, Shading::Phong, 0.5, r)};
    rows[1].deferredMs = 0.25; // phong lit deferred, beside the forward frame
    std::istringstream csv(sweepCsv(rows));
    std::vector<std::string> lines;
    for (std::string l; std::getline(csv, l);)
        lines.push_back(l);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0].substr(0, 35), "resolution,triangles,vertices,shadi");
    EXPECT_EQ(std::count(lines[0].begin(), lines[0].end(), ','), 17);
    EXPECT_EQ(lines[0].substr(lines[0].size() - 18), ",phong_deferred_ms");
    EXPECT_EQ(lines[1], "32,2,2,gouraud,1,1.250,0,0,0,6,0,10000,0.4000,0.2500,0.5000,0.9609,9,");
    EXPECT_EQ(lines[2], "32,2,2,phong,1,0.500,0,0,0,6,0,10000,0.4000,0.2500,0.5000,0.9609,9,0.250");
}

TEST(LectureScenes, TheSquareUnderTheLightHasTwoTrianglesPerCellAndTheLightAboveIt) {
    const Scene s = squareUnderLight(0.3f, Shading::Gouraud, 5, 64, {0.25f, -0.5f});
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].position, glm::vec3(0.25f, -0.5f, 0.3f));
    EXPECT_EQ(s.shading, Shading::Gouraud);
    EXPECT_EQ(s.image.width, 64);
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].mesh.indices.size(), 5u * 5u * 2u * 3u);
    for (const glm::vec3& p : s.objects[0].mesh.positions) {
        EXPECT_LE(std::abs(p.x), 1.0f);
        EXPECT_LE(std::abs(p.y), 1.0f);
    }
}

TEST(LecturePlot, TheSvgDrawsEverySeriesAndItsName) {
    Plot p;
    p.title = "t";
    p.series.push_back({"uno", {{1, 1}, {2, 4}, {3, 9}}, {1, 0, 0}});
    p.series.push_back({"dos", {{1, 2}, {3, 1}}, {0, 0, 1}});
    const std::string svg = p.svg(320, 200);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("uno"), std::string::npos);
    EXPECT_NE(svg.find("dos"), std::string::npos);
    std::size_t polylines = 0;
    for (std::size_t at = 0; (at = svg.find("<polyline", at)) != std::string::npos; ++at)
        ++polylines;
    EXPECT_EQ(polylines, 2u);
    const Image img = p.png(320, 200);
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 200);
}

TEST(LectureFigures, LabelsGrowWithThePanels) {
    EXPECT_EQ(labelScaleFor(64), 2);
    EXPECT_EQ(labelScaleFor(192), 2);
    EXPECT_EQ(labelScaleFor(224), 2);
    EXPECT_EQ(labelScaleFor(512), 4);
    EXPECT_EQ(labelScaleFor(1024), 8);
    // Drawn at scale 4 a label is twice as tall as at 2: the page grows by the difference.
    const Image panel(256, 64); // wide enough for the label at scale 4
    const Composite two = composePanels({{panel, "label"}}, "", 0, 2);
    const Composite four = composePanels({{panel, "label"}}, "", 0, 4);
    int inkTwo = 0, inkFour = 0; // rows below the panel with ink in them
    for (const auto& [c, rows] : {std::pair{&two, &inkTwo}, std::pair{&four, &inkFour}})
        for (int y = c->panels[0].y + 64; y < c->image.height; ++y)
            for (int x = 0; x < c->image.width; ++x)
                if (c->image.at(x, y).r > 128) {
                    ++*rows;
                    break;
                }
    EXPECT_GT(inkTwo, 0);
    EXPECT_EQ(inkFour, 2 * inkTwo);
}

TEST(LecturePlot, TicksAreRoundAndTheYLabelIsNotRotated) {
    Plot p;
    p.yLabel = "mean |diff| (0-255)";
    p.logX = true;
    p.series.push_back({"error", {{1, 22.1}, {2, 7.9}, {4, 3.1}, {8, 1.3}, {16, 0.4}, {32, 0.1}}});
    const std::string svg = p.svg();
    // The y ticks: text-anchor="end" labels, 0 5 10 15 20 25 for data up to 22.1.
    std::vector<std::string> ticks;
    for (std::size_t at = svg.find("text-anchor=\"end\">"); at != std::string::npos;
         at = svg.find("text-anchor=\"end\">", at + 1)) {
        const std::size_t from = at + std::string("text-anchor=\"end\">").size();
        ticks.push_back(svg.substr(from, svg.find('<', from) - from));
    }
    EXPECT_EQ(ticks, (std::vector<std::string>{"0", "5", "10", "15", "20", "25"})) << svg;
    EXPECT_EQ(svg.find("rotate("), std::string::npos) << svg;
    EXPECT_NE(svg.find(">mean |diff| (0-255)</text>"), std::string::npos) << svg;
}
