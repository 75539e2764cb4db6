// The glmark2 bunny at 800x600 on the GPU renderer, per shading mode, with the material from
// uniforms (an object of one material, the default) and from per-vertex attributes (the
// lecture's path): one benchmark iteration is 10 frames back to back and one glFinish, as a
// frame-rate counter sees them. Run with --benchmark_enable_random_interleaving=true and
// repetitions on a shared machine: the variants then see the same minutes. llum's heap tuning
// (apps/llum/main.cpp) is not in this binary; glibc's tunables give most of it:
//   GLIBC_TUNABLES=glibc.malloc.mmap_threshold=268435456:glibc.malloc.trim_threshold=536870912:glibc.malloc.top_pad=268435456
#include "llum/core/Normals.h"
#include "llum/core/VertexCache.h"
#include "llum/gl/GlRenderer.h"
#include "llum/scene/SceneLoader.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cstdint>
#include <filesystem>
#include <memory>

namespace {

const char* const BUNNY = "/usr/share/glmark2/models/bunny.obj";
constexpr int FRAMES = 10;

double processCpuMs() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const auto ms = [](const timeval& t) {
        return double(t.tv_sec) * 1e3 + double(t.tv_usec) * 1e-3;
    };
    return ms(u.ru_utime) + ms(u.ru_stime);
}

struct Fixture {
    llum::Scene scene;
    llum::GlRenderer renderer;
};

// One context and one upload for the whole run (nullptr without the model).
Fixture* fixture() {
    static const std::unique_ptr<Fixture> f = []() -> std::unique_ptr<Fixture> {
        if (!std::filesystem::exists(BUNNY))
            return nullptr;
        auto f = std::make_unique<Fixture>();
        llum::Object o;
        o.spec.mesh = BUNNY;
        llum::buildObject(o); // normals and the vertex-cache triangle order, as llum draws it
        f->scene = llum::sceneForObject(std::move(o));
        f->scene.image.width = 800;
        f->scene.image.height = 600;
        f->renderer.upload(f->scene);
        // Warm-up: every program compiled, the driver's buffers and the heap grown, before any
        // benchmark is timed (else the first one run pays for them).
        for (llum::Shading shading : {llum::Shading::Gouraud, llum::Shading::Phong})
            for (bool uniform : {true, false}) {
                f->scene.shading = shading;
                f->renderer.setUniformMaterials(uniform);
                for (int i = 0; i < 2 * FRAMES; ++i)
                    f->renderer.draw(f->scene);
                f->renderer.finish();
            }
        return f;
    }();
    return f.get();
}

void frames(benchmark::State& state, llum::Shading shading, bool uniformMaterial) {
    Fixture* f = fixture();
    if (f == nullptr) {
        state.SkipWithError("glmark2's bunny.obj is missing (glmark2-data)");
        return;
    }
    f->scene.shading = shading;
    f->renderer.setUniformMaterials(uniformMaterial);
    f->renderer.draw(f->scene); // compiles the program
    f->renderer.finish();
    const double cpu0 = processCpuMs();
    for (auto _ : state) {
        for (int i = 0; i < FRAMES; ++i)
            f->renderer.draw(f->scene);
        f->renderer.finish();
    }
    // The CPU time of all the process's threads (llvmpipe's included) per frame: on a shared
    // machine it moves much less with the load than the wall time does.
    state.counters["cpu_ms_per_frame"] =
        (processCpuMs() - cpu0) / (double(state.iterations()) * FRAMES);
    // items_per_second: frames per second, glmark2's figure.
    state.SetItemsProcessed(std::int64_t(state.iterations()) * FRAMES);
}

} // namespace

BENCHMARK_CAPTURE(frames, gouraud_uniform, llum::Shading::Gouraud, true)->UseRealTime();
BENCHMARK_CAPTURE(frames, gouraud_per_vertex, llum::Shading::Gouraud, false)->UseRealTime();
BENCHMARK_CAPTURE(frames, phong_uniform, llum::Shading::Phong, true)->UseRealTime();
BENCHMARK_CAPTURE(frames, phong_per_vertex, llum::Shading::Phong, false)->UseRealTime();
