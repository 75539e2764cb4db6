#include "Commands.h"
#include "Options.h"
#include "llum/io/Progress.h"

#include "llum/core/Error.h"
#include "llum/gl/GlRenderer.h"
#include "llum/lecture/Bench.h"
#include "llum/lecture/BenchSweep.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace llum::cli {

namespace {

struct BenchArgs {
    std::string input;
    int width = 800, height = 600, frames = 30;
    bool json = false;
    bool sweep = false;
    bool quiet = false;
    lecture::SweepArgs sweepArgs;
};

void addOptions(CLI::App* cmd, BenchArgs& args) {
    cmd->add_option(
        "input", args.input,
        "model file, or a scene file (its camera, lights, materials); not with --sweep");
    cmd->add_option("--width", args.width, "frame width")
        ->capture_default_str()
        ->check(CLI::Range(1, MAX_IMAGE_SIZE));
    cmd->add_option("--height", args.height, "frame height")
        ->capture_default_str()
        ->check(CLI::Range(1, MAX_IMAGE_SIZE));
    cmd->add_option("--frames", args.frames,
                    "frames timed per mode (--sweep: the fewest interleaved rounds per cell)")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
    cmd->add_flag("--json", args.json, "print one JSON object");
    cmd->add_flag("--quiet", args.quiet, "no progress on stderr (shown only on a terminal)");
    cmd->add_flag("--sweep", args.sweep,
                  "sweep resolution (256^2..2048^2) and mesh size (2..2M triangles) for gouraud "
                  "vs phong, 1 vs 8 lights; writes sweep.csv, sweep.svg, sweep.png");
    cmd->add_option("--out", args.sweepArgs.out, "--sweep: folder for the CSV and plots")
        ->capture_default_str();
    cmd->add_flag("--quick", args.sweepArgs.quick,
                  "--sweep: a short sweep (32^2 and 128^2, up to 200k triangles, 1.5 s a cell)");
    cmd->add_option("--budget", args.sweepArgs.budgetSeconds,
                    "--sweep: seconds per cell at most (its first rounds are always drawn)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--resolutions", args.sweepArgs.resolutions,
                    "--sweep: square image sides, e.g. 256,512")
        ->delimiter(',');
    cmd->add_option("--max-triangles", args.sweepArgs.maxTriangles,
                    "--sweep: leave out meshes with more triangles")
        ->check(CLI::PositiveNumber);
}

int runBench(const BenchArgs& args) {
    Progress progress(args.quiet);
    progress.stage("loading " + args.input);
    lecture::BenchScene l = lecture::loadBenchScene(args.input);
    l.scene.image.width = args.width;
    l.scene.image.height = args.height;
    GlRenderer r;
    // LLUM_NO_UNIFORM_MATERIAL=1: the lecture's per-vertex material attributes even for a
    // model of one material, to time what the uniform-material programs save.
    if (std::getenv("LLUM_NO_UNIFORM_MATERIAL") != nullptr)
        r.setUniformMaterials(false);
    // LLUM_BOTH_SIDES=1: every object drawn both sides as the lecture's pipeline draws it, to
    // time what leaving out the hidden back faces (GlRenderer::setExactCulling) saves.
    if (std::getenv("LLUM_BOTH_SIDES") != nullptr)
        r.setExactCulling(false);
    r.upload(l.scene);
    const lecture::FrameTimes t = lecture::timeFrames(
        r, l.scene, args.frames, [&](const std::string& what) { progress.stage(what); });
    progress.clear();
    const lecture::BenchRun run{args.input, args.width, args.height, args.frames};
    const std::string out =
        (args.json ? lecture::benchJson : lecture::benchText)(run, l, t, r.deviceName());
    std::fwrite(out.data(), 1, out.size(), stdout);
    return 0;
}

// The action for the options given: a model's bench, the sweep, or a usage error (thrown from
// the action: main reports a UsageError there, exit 2).
Action benchAction(const std::shared_ptr<BenchArgs>& args, bool framesGiven) {
    if (args->sweep && !args->input.empty())
        return []() -> int { throw UsageError("bench: give a model or --sweep, not both"); };
    if (!args->sweep && args->input.empty())
        return []() -> int { throw UsageError("bench: a model file is required (or --sweep)"); };
    if (args->sweep) {
        if (framesGiven)
            args->sweepArgs.frames = args->frames;
        return [args] { return lecture::runBenchSweep(args->sweepArgs); };
    }
    return [args] { return runBench(*args); };
}

} // namespace

void addBenchCommand(CLI::App& app, Action& run) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand(
        "bench", "Time loading, normals and frames in each shading mode on a model (headless); "
                 "with --sweep, gouraud vs phong over resolutions and mesh sizes");
    addOptions(cmd, *args);
    cmd->callback([args, cmd, &run] { run = benchAction(args, cmd->count("--frames") > 0); });
}

} // namespace llum::cli
