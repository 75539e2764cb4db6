#pragma once

// llum_lecture: `llum bench` on one model or scene, headless: loading and normals timed, then
// each shading mode's frames on the GPU (each finished, and back to back), the CPU reference's,
// the work counted per frame (shader invocations, lighting evaluations, covered pixels) and
// phong both ways (forward and lit deferred). The command line only parses and prints.
#include "llum/core/Scene.h"
#include "llum/gl/GlRenderer.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace llum::lecture {

/// The scene to time and what its loading cost.
struct BenchScene {
    Scene scene;
    double loadMs = 0.0;
    std::optional<double> normalsMs; ///< a scene file's loading includes its normals
    std::size_t triangles = 0, vertices = 0;
};

/// A scene file (its camera, lights and materials: e.g. another benchmark's view of a model,
/// as bench/glmark2-compare.sh writes), or a model as `llum render` frames it, with its
/// smoothed normals computed and timed whatever the file has. Throws what loading throws.
BenchScene loadBenchScene(const std::string& input);

/// Phong drawn one way: forward (the lecture's pipeline) or lit deferred.
struct PhongWay {
    double finished = 0.0, pipelined = 0.0;
    std::optional<std::uint64_t> lighting;
};

/// The times of each shading mode (none, flat, gouraud, phong), per frame in milliseconds.
struct FrameTimes {
    double finished[4] = {}, pipelined[4] = {}, cpu[4] = {};
    double trivial = 0.0;
    ShaderInvocations invocations; ///< of one phong frame
    /// Per mode, one frame each: the driver's fragment shader count, the lighting formula's
    /// evaluations (the counting variant's atomic counter; none without the extension), and
    /// the pixels the model covers.
    std::uint64_t fragments[4] = {}, covered[4] = {};
    std::optional<std::uint64_t> lighting[4];
    bool phongDeferred = false;            ///< the default phong frame was lit deferred
    PhongWay forwardPhong;                 ///< setDeferredLighting(false)
    std::optional<PhongWay> deferredPhong; ///< setDeferredLighting(true, true), if it can
};

/// Times `frames` frames of each mode on `r` (the scene uploaded) and the CPU reference, after
/// a warm-up frame each (medians of frames each finished; back to back: the mean of `frames`
/// drawn with one glFinish); `stage` hears what is drawn now ("drawing 30 phong frames (gl)").
FrameTimes timeFrames(GlRenderer& r, Scene& scene, int frames,
                      const std::function<void(const std::string&)>& stage);

/// What `llum bench` was asked: its input, frame size and frames per mode.
struct BenchRun {
    std::string input;
    int width = 0, height = 0, frames = 0;
};

/// `llum bench --json`'s object on one line (times rounded to microseconds), and the text
/// table; both with the process's peak resident memory so far.
std::string benchJson(const BenchRun& run, const BenchScene& l, const FrameTimes& t,
                      const std::string& device);
std::string benchText(const BenchRun& run, const BenchScene& l, const FrameTimes& t,
                      const std::string& device);

} // namespace llum::lecture
