#include "llum/lecture/BenchSweep.h"

#include "llum/core/Error.h"
#include "llum/gl/GlRenderer.h"
#include "llum/io/AtomicFile.h"
#include "llum/io/Png.h"

#include <cstdio>
#include <filesystem>

namespace llum::lecture {

SweepConfig sweepConfig(const SweepArgs& args) {
    SweepConfig config = args.quick ? SweepConfig::quick() : SweepConfig{};
    if (!args.resolutions.empty())
        config.resolutions = args.resolutions;
    if (args.maxTriangles > 0) {
        std::erase_if(config.gridSides, [&](int n) { return 2LL * n * n > args.maxTriangles; });
        if (config.gridSides.empty())
            throw UsageError("--max-triangles " + std::to_string(args.maxTriangles) +
                             " leaves no mesh (the smallest has 2 triangles)");
    }
    if (args.frames > 0)
        config.minPairs = args.frames;
    if (args.budgetSeconds > 0.0)
        config.budgetMs = 1000.0 * args.budgetSeconds;
    for (int r : config.resolutions)
        if (r < 1 || r > 8192)
            throw UsageError("--resolutions: " + std::to_string(r) + " is not in 1..8192");
    return config;
}

std::string sweepHeader() {
    char line[256];
    std::snprintf(line, sizeof line, "%9s %9s %8s %7s %6s %10s %11s %11s %11s %11s  %s\n", "res",
                  "triangles", "vertices", "mode", "lights", "median ms", "VS (query)",
                  "FS (query)", "VS (verts)", "FS (pixels)", "phong/gouraud (interleaved)");
    return line;
}

std::string sweepRowLine(const SweepRow& row) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "%4dx%-4d %9zu %8zu %7s %6d %10.3f %11llu %11llu %11llu %11llu  %s\n",
                  row.resolution, row.resolution, row.triangles, row.vertices,
                  toString(row.shading), row.lights, row.frameMs,
                  (unsigned long long)row.queried.vertex, (unsigned long long)row.queried.fragment,
                  (unsigned long long)row.computedVertex, (unsigned long long)row.coveredPixels,
                  row.shading == Shading::Phong ? describeInterval(row.ratio).c_str() : "");
    return line;
}

int runBenchSweep(const SweepArgs& args) {
    namespace fs = std::filesystem;
    const SweepConfig config = sweepConfig(args);
    std::error_code ec;
    fs::create_directories(args.out, ec);
    if (ec)
        throw IoError("cannot create the folder " + args.out + ": " + ec.message());
    GlRenderer r;
    std::printf("device %s\ninvocation counts: %s\n", r.deviceName().c_str(),
                r.hasInvocationQueries()
                    ? "GL_ARB_pipeline_statistics_query (driver), computed beside"
                    : "computed only (the driver has no GL_ARB_pipeline_statistics_query)");
    std::fputs(sweepHeader().c_str(), stdout);
    const auto rows = runSweep(config, r, [](const SweepRow& row) {
        std::fputs(sweepRowLine(row).c_str(), stdout);
        std::fflush(stdout);
    });
    const fs::path out(args.out);
    writeFileAtomically(out / "sweep.csv", sweepCsv(rows));
    const Plot plot = sweepPlot(rows);
    writeFileAtomically(out / "sweep.svg", plot.svg());
    writePng(plot.png(), out / "sweep.png");
    std::printf("crossover (per-fragment lighting stops being dearer):\n%s",
                describeCrossovers(crossovers(rows)).c_str());
    std::printf("%s\n%s\n%s\n", (out / "sweep.csv").string().c_str(),
                (out / "sweep.svg").string().c_str(), (out / "sweep.png").string().c_str());
    return 0;
}

} // namespace llum::lecture
