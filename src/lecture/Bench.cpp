#include "llum/lecture/Bench.h"

#include "llum/lecture/RatioInterval.h"
#include "llum/scene/SceneLoader.h"
#include "llum/soft/SoftRenderer.h"

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <vector>

namespace llum::lecture {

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

// printf's format, appended to `out`.
__attribute__((format(printf, 2, 3))) void appendf(std::string& out, const char* format, ...) {
    char line[1024];
    va_list args;
    va_start(args, format);
    std::vsnprintf(line, sizeof line, format, args);
    va_end(args);
    out += line;
}

const Shading MODES[] = {Shading::None, Shading::Flat, Shading::Gouraud, Shading::Phong};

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

} // namespace

BenchScene loadBenchScene(const std::string& input) {
    BenchScene l;
    const auto t0 = Clock::now();
    if (isSceneFile(input)) {
        l.scene = loadScene(input);
        l.loadMs = msSince(t0);
    } else {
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

FrameTimes timeFrames(GlRenderer& r, Scene& scene, int frames,
                      const std::function<void(const std::string&)>& stage) {
    const auto modeStage = [&](Shading mode, const char* backend) {
        stage("drawing " + std::to_string(frames) + " " + toString(mode) + " frames (" + backend +
              ")");
    };
    FrameTimes t;
    for (int i = 0; i < 4; ++i) {
        scene.shading = MODES[i];
        modeStage(MODES[i], "gl");
        t.finished[i] = frameMs(r, scene, DrawMode::Scene, frames);
    }
    stage("drawing the trivial frames (gl)");
    t.trivial = frameMs(r, scene, DrawMode::Trivial, frames);
    for (int i = 0; i < 4; ++i) {
        scene.shading = MODES[i];
        modeStage(MODES[i], "cpu");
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
        stage("drawing " + std::to_string(frames) + " phong frames (gl, " + label + ")");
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

std::string benchJson(const BenchRun& args, const BenchScene& l, const FrameTimes& t,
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
    return j.dump() + "\n";
}

std::string benchText(const BenchRun& args, const BenchScene& l, const FrameTimes& t,
                      const std::string& device) {
    std::string out;
    appendf(out,
            "model      %s\ntriangles  %zu\nvertices   %zu\ndevice     %s\n"
            "load       %.2f ms\nnormals    %s\n"
            "frame %dx%d       median of %d (each finished) | back to back | CPU "
            "reference\n",
            args.input.c_str(), l.triangles, l.vertices, device.c_str(), l.loadMs,
            l.normalsMs ? (std::to_string(*l.normalsMs) + " ms").c_str() : "(in the scene's load)",
            args.width, args.height, args.frames);
    for (int i = 0; i < 4; ++i)
        appendf(out, "  %-8s %8.3f ms          | %8.3f ms | %8.3f ms\n", toString(MODES[i]),
                t.finished[i], t.pipelined[i], t.cpu[i]);
    appendf(out, "  phong above was %s; each way:\n  %-8s %8.3f ms          | %8.3f ms\n",
            t.phongDeferred ? "lit deferred" : "drawn forward", "forward", t.forwardPhong.finished,
            t.forwardPhong.pipelined);
    if (t.deferredPhong)
        appendf(out, "  %-8s %8.3f ms          | %8.3f ms\n", "deferred", t.deferredPhong->finished,
                t.deferredPhong->pipelined);
    appendf(out, "  %-8s %8.3f ms\n", "trivial", t.trivial);
    if (t.invocations.available)
        appendf(out, "invocations per frame: %llu vertex, %llu fragment shader\n",
                static_cast<unsigned long long>(t.invocations.vertex),
                static_cast<unsigned long long>(t.invocations.fragment));
    appendf(out, "per frame   fragment shader | lighting evaluations | covered pixels\n");
    for (int i = 0; i < 4; ++i)
        appendf(out, "  %-8s %15llu | %20s | %llu\n", toString(MODES[i]),
                static_cast<unsigned long long>(t.fragments[i]),
                t.lighting[i] ? std::to_string(*t.lighting[i]).c_str() : "(no counter)",
                static_cast<unsigned long long>(t.covered[i]));
    appendf(out, "peak RSS   %.1f MiB\n", peakRssMb());
    return out;
}

} // namespace llum::lecture
