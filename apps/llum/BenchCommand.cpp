#include "BenchSweep.h"
#include "Commands.h"
#include "Options.h"
#include "Progress.h"

#include "llum/core/Error.h"
#include "llum/gl/GlRenderer.h"
#include "llum/scene/SceneLoader.h"
#include "llum/soft/SoftRenderer.h"

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace llum::cli {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The process's peak resident memory so far (model, normals, GPU buffers, frames).
double peakRssMb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0; // KiB on Linux
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median time of `frames` frames, each drawn and waited for (glFinish), after one warm-up
// frame that compiles the program.
double frameMs(GlRenderer& r, const Scene& scene, DrawMode mode, int frames) {
    r.draw(scene, mode);
    r.finish();
    std::vector<double> times;
    for (int i = 0; i < frames; ++i) {
        const auto t0 = Clock::now();
        r.draw(scene, mode);
        r.finish();
        times.push_back(msSince(t0));
    }
    return median(times);
}

// Frames drawn back to back with one glFinish at the end, as a frame-rate counter sees them:
// the driver may prepare a frame while it rasterises the previous one.
double pipelinedMs(GlRenderer& r, const Scene& scene, int frames) {
    r.draw(scene);
    r.finish();
    const auto t0 = Clock::now();
    for (int i = 0; i < frames; ++i)
        r.draw(scene);
    r.finish();
    return msSince(t0) / frames;
}

// Median time of the CPU reference renderer's whole frame (vertex stage to image), after one
// warm-up frame.
double cpuFrameMs(const Scene& scene, int frames) {
    const SoftRenderer soft;
    soft.render(scene);
    std::vector<double> times;
    for (int i = 0; i < frames; ++i) {
        const auto t0 = Clock::now();
        soft.render(scene);
        times.push_back(msSince(t0));
    }
    return median(times);
}

const Shading MODES[] = {Shading::None, Shading::Flat, Shading::Gouraud, Shading::Phong};

struct BenchArgs {
    std::string input;
    int width = 800, height = 600, frames = 30;
    bool json = false;
    bool sweep = false;
    bool quiet = false;
    SweepArgs sweepArgs;
};

// The scene to time and what its loading cost.
struct LoadedScene {
    Scene scene;
    double loadMs = 0.0;
    std::optional<double> normalsMs; // a scene file's loading includes its normals
    std::size_t triangles = 0, vertices = 0;
};

// Phong drawn one way: forward (the lecture's pipeline) or lit deferred.
struct PhongWay {
    double finished = 0.0, pipelined = 0.0;
    std::optional<std::uint64_t> lighting;
};

// The times of each shading mode, per frame.
struct FrameTimes {
    double finished[4], pipelined[4], cpu[4];
    double trivial = 0.0;
    ShaderInvocations invocations; // of one phong frame
    // Per mode, one frame each: the driver's fragment shader count, the lighting formula's
    // evaluations (the counting variant's atomic counter; none without the extension), and
    // the pixels the model covers.
    std::uint64_t fragments[4] = {}, covered[4] = {};
    std::optional<std::uint64_t> lighting[4];
    bool phongDeferred = false;            ///< the default phong frame was lit deferred
    PhongWay forwardPhong;                 ///< setDeferredLighting(false)
    std::optional<PhongWay> deferredPhong; ///< setDeferredLighting(true, true), if it can
};

// FrameTimes::fragments, lighting and covered, in frames of their own (none of them timed).
void countWork(GlRenderer& r, const Scene& scene, FrameTimes& t) {
    for (int i = 0; i < 4; ++i) {
        Scene s = scene;
        s.shading = MODES[i];
        r.beginInvocationCount();
        r.draw(s);
        t.fragments[i] = r.endInvocationCount().fragment;
        t.lighting[i] = r.countLightingEvaluations(s);
        t.covered[i] = r.coveredPixels(s);
    }
}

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

// A scene file (its camera, lights and materials: e.g. another benchmark's view of a model,
// as bench/glmark2-compare.sh writes), or a model as `llum render` frames it.
LoadedScene loadBenchScene(const std::string& input) {
    LoadedScene l;
    const auto t0 = Clock::now();
    if (isSceneFile(input)) {
        l.scene = loadScene(input);
        l.loadMs = msSince(t0);
    } else {
        // The smoothed normals are computed, and timed, whatever the file has.
        BuildTimes times;
        LoadOptions vertexNormals;
        vertexNormals.normals = NormalsMode::Vertex;
        l.scene = sceneForModel(input, vertexNormals, &times);
        l.loadMs = times.loadMs;
        l.normalsMs = times.normalsMs;
    }
    for (const Object& o : l.scene.objects) {
        l.triangles += o.mesh.triangleCount();
        l.vertices += o.mesh.vertexCount();
    }
    return l;
}

FrameTimes timeFrames(GlRenderer& r, Scene& scene, int frames, Progress& progress) {
    const auto stage = [&](Shading mode, const char* backend) {
        progress.stage("drawing " + std::to_string(frames) + " " + toString(mode) + " frames (" +
                       backend + ")");
    };
    FrameTimes t;
    for (int i = 0; i < 4; ++i) {
        scene.shading = MODES[i];
        stage(MODES[i], "gl");
        t.finished[i] = frameMs(r, scene, DrawMode::Scene, frames);
    }
    progress.stage("drawing the trivial frames (gl)");
    t.trivial = frameMs(r, scene, DrawMode::Trivial, frames);
    for (int i = 0; i < 4; ++i) {
        scene.shading = MODES[i];
        stage(MODES[i], "cpu");
        t.cpu[i] = cpuFrameMs(scene, frames);
    }
    // The shader invocations of one phong frame (the same in every mode), to compare the work
    // with another program's frame (bench/glmark2-compare.sh).
    scene.shading = Shading::Phong;
    r.beginInvocationCount();
    r.draw(scene);
    t.invocations = r.endInvocationCount();
    countWork(r, scene, t);
    for (int i = 0; i < 4; ++i) {
        scene.shading = MODES[i];
        t.pipelined[i] = pipelinedMs(r, scene, frames);
    }
    // Phong both ways beside the default: forward, as the lecture's pipeline draws it, and lit
    // once per covered pixel wherever it can (GlRenderer::setDeferredLighting).
    scene.shading = Shading::Phong;
    r.draw(scene);
    t.phongDeferred = r.drewDeferred();
    const auto way = [&](bool deferred, const char* label) {
        progress.stage("drawing " + std::to_string(frames) + " phong frames (gl, " + label + ")");
        r.setDeferredLighting(deferred, deferred);
        PhongWay w;
        w.finished = frameMs(r, scene, DrawMode::Scene, frames);
        w.pipelined = pipelinedMs(r, scene, frames);
        w.lighting = r.countLightingEvaluations(scene);
        r.setDeferredLighting(true);
        return w;
    };
    t.forwardPhong = way(false, "forward");
    if (r.hasDeferredLighting())
        t.deferredPhong = way(true, "deferred");
    return t;
}

void printJson(const BenchArgs& args, const LoadedScene& l, const FrameTimes& t,
               const std::string& device) {
    const auto r3 = [](double v) { return std::round(v * 1000.0) / 1000.0; };
    nlohmann::ordered_json j;
    j["model"] = args.input;
    j["triangles"] = l.triangles;
    j["vertices"] = l.vertices;
    j["width"] = args.width;
    j["height"] = args.height;
    j["frames"] = args.frames;
    j["device"] = device;
    j["load_ms"] = r3(l.loadMs);
    j["normals_ms"] = l.normalsMs ? nlohmann::ordered_json(r3(*l.normalsMs)) : nullptr;
    for (int i = 0; i < 4; ++i) {
        j["frame_ms"][toString(MODES[i])] = r3(t.finished[i]);
        j["pipelined_frame_ms"][toString(MODES[i])] = r3(t.pipelined[i]);
        j["cpu_frame_ms"][toString(MODES[i])] = r3(t.cpu[i]);
        if (t.invocations.available)
            j["fragment_invocations"][toString(MODES[i])] = t.fragments[i];
        if (t.lighting[i])
            j["lighting_evaluations"][toString(MODES[i])] = *t.lighting[i];
        j["covered_pixels"][toString(MODES[i])] = t.covered[i];
        if (t.lighting[i] && t.covered[i] > 0)
            j["lighting_per_covered_pixel"][toString(MODES[i])] =
                r3(double(*t.lighting[i]) / double(t.covered[i]));
    }
    j["phong_lit_deferred"] = t.phongDeferred; // what frame_ms.phong is
    const auto wayJson = [&](const PhongWay& w) {
        nlohmann::ordered_json f;
        f["frame_ms"] = r3(w.finished);
        f["pipelined_frame_ms"] = r3(w.pipelined);
        if (w.lighting) {
            f["lighting_evaluations"] = *w.lighting;
            if (t.covered[3] > 0)
                f["lighting_per_covered_pixel"] = r3(double(*w.lighting) / double(t.covered[3]));
        }
        return f;
    };
    j["forward_phong"] = wayJson(t.forwardPhong);
    j["deferred_phong"] = t.deferredPhong ? wayJson(*t.deferredPhong) : nullptr;
    j["trivial_frame_ms"] = r3(t.trivial);
    if (t.invocations.available)
        j["invocations"] = {{"vertex", t.invocations.vertex}, {"fragment", t.invocations.fragment}};
    j["peak_rss_mb"] = r3(peakRssMb());
    std::printf("%s\n", j.dump().c_str());
}

void printText(const BenchArgs& args, const LoadedScene& l, const FrameTimes& t,
               const std::string& device) {
    std::printf("model      %s\ntriangles  %zu\nvertices   %zu\ndevice     %s\n"
                "load       %.2f ms\nnormals    %s\n"
                "frame %dx%d       median of %d (each finished) | back to back | CPU "
                "reference\n",
                args.input.c_str(), l.triangles, l.vertices, device.c_str(), l.loadMs,
                l.normalsMs ? (std::to_string(*l.normalsMs) + " ms").c_str()
                            : "(in the scene's load)",
                args.width, args.height, args.frames);
    for (int i = 0; i < 4; ++i)
        std::printf("  %-8s %8.3f ms          | %8.3f ms | %8.3f ms\n", toString(MODES[i]),
                    t.finished[i], t.pipelined[i], t.cpu[i]);
    std::printf("  phong above was %s; each way:\n  %-8s %8.3f ms          | %8.3f ms\n",
                t.phongDeferred ? "lit deferred" : "drawn forward", "forward",
                t.forwardPhong.finished, t.forwardPhong.pipelined);
    if (t.deferredPhong)
        std::printf("  %-8s %8.3f ms          | %8.3f ms\n", "deferred", t.deferredPhong->finished,
                    t.deferredPhong->pipelined);
    std::printf("  %-8s %8.3f ms\n", "trivial", t.trivial);
    if (t.invocations.available)
        std::printf("invocations per frame: %llu vertex, %llu fragment shader\n",
                    static_cast<unsigned long long>(t.invocations.vertex),
                    static_cast<unsigned long long>(t.invocations.fragment));
    std::printf("per frame   fragment shader | lighting evaluations | covered pixels\n");
    for (int i = 0; i < 4; ++i)
        std::printf("  %-8s %15llu | %20s | %llu\n", toString(MODES[i]),
                    static_cast<unsigned long long>(t.fragments[i]),
                    t.lighting[i] ? std::to_string(*t.lighting[i]).c_str() : "(no counter)",
                    static_cast<unsigned long long>(t.covered[i]));
    std::printf("peak RSS   %.1f MiB\n", peakRssMb());
}

int runBench(const BenchArgs& args) {
    Progress progress(args.quiet);
    progress.stage("loading " + args.input);
    LoadedScene l = loadBenchScene(args.input);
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
    const FrameTimes t = timeFrames(r, l.scene, args.frames, progress);
    progress.clear();
    (args.json ? printJson : printText)(args, l, t, r.deviceName());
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
        return [args] { return runBenchSweep(args->sweepArgs); };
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
