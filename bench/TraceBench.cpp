// The trace's speed (docs/trace.md): one pixel traced once the pair is compiled (the two
// instrumented copies linked, the shader cache warm), and the whole of `llum explain
// --shaders`'s work (a context, three links, one trace). Target: <= 0.3 s a pixel on llvmpipe.
// And `llum check` on one pair, all of it (introspection, probes, references, the program's
// reading, each switch's branches): target <= 2 s a pair.
#include "llum/gl/Context.h"

#include "llum/check/Check.h"
#include "llum/check/Trace.h"
#include "llum/scene/SceneLoader.h"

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

// One pair checked, as `llum check VS FS` does (the references' cache warm after the first).
const char* const CHECK_PAIRS[] = {"check/phong", "check/gouraud", "check-program/tres-errors",
                                   "trace/phong-constants", "trace/phong-interruptor"};

void CheckOnePair(benchmark::State& state) {
    const std::string dir = DATA + "/" + CHECK_PAIRS[state.range(0)];
    state.SetLabel(CHECK_PAIRS[state.range(0)]);
    for (auto _ : state) {
        const llum::check::CheckReport r =
            llum::check::checkShaders(dir + "/student.vert", dir + "/student.frag", {});
        benchmark::DoNotOptimize(r.passed);
        if (!r.compiled)
            state.SkipWithError("the pair does not compile");
    }
}
BENCHMARK(CheckOnePair)
    ->DenseRange(0, 4)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace
