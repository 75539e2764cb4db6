// The trace's speed (docs/trace.md): one pixel traced once the pair is compiled (the two
// instrumented copies linked, the shader cache warm), and the whole of `llum explain
// --shaders`'s work (a context, three links, one trace). Target: <= 0.3 s a pixel on llvmpipe.
#include "gl/Context.h"

#include "llum/SceneLoader.h"
#include "llum/Trace.h"

#include <benchmark/benchmark.h>

#include <memory>

namespace {

const std::string DATA = LLUM_TEST_DATA_DIR;

llum::check::ShaderPair phong() {
    return llum::check::readShaderPair(DATA + "/check/phong/student.vert",
                                       DATA + "/check/phong/student.frag");
}

void TraceOnePixelCompiled(benchmark::State& state) {
    llum::gl::HeadlessContext context;
    const llum::check::ShaderPair pair = phong();
    llum::check::Tracer tracer(pair, {});
    const llum::Scene scene = llum::loadScene(DATA + "/scenes/quad-close-light.json");
    int x = 60;
    for (auto _ : state) {
        const llum::check::PixelTrace t = tracer.trace(scene, x, 100);
        benchmark::DoNotOptimize(t.matches);
        if (!t.matches || !t.covered || t.fragment.values.size() < 10)
            state.SkipWithError("the trace does not cover the quad or match the drawn pixel");
        x = x == 60 ? 140 : 60; // two pixels in turn
    }
}
BENCHMARK(TraceOnePixelCompiled)->Unit(benchmark::kMillisecond)->UseRealTime();

void TracePixelWithContextAndLinks(benchmark::State& state) {
    const llum::check::ShaderPair pair = phong();
    const llum::Scene scene = llum::loadScene(DATA + "/scenes/quad-close-light.json");
    for (auto _ : state) {
        const llum::check::PixelTrace t = llum::check::tracePixel(pair, {}, scene, 100, 100);
        benchmark::DoNotOptimize(t.matches);
        if (!t.matches || !t.covered)
            state.SkipWithError("the trace does not cover the quad or match the drawn pixel");
    }
}
BENCHMARK(TracePixelWithContextAndLinks)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
