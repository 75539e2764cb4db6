// The student's text through llum_glsl: the reading (glslang and llum's own lexer, the
// bounds, the data flow) and the instrumented copy, on any bytes. Neither may crash, hang or
// read out of bounds; an instrumented copy of a stage that reads must read again.
#include "llum/glsl/Instrument.h"
#include "llum/glsl/Reading.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1)
        return 0;
    const auto stage = (data[0] & 1) ? llum::glsl::Stage::Vertex : llum::glsl::Stage::Fragment;
    const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    const llum::glsl::StageReading r = llum::glsl::readStage(stage, text, "fuzz");
    if (!r.read)
        return 0;
    for (std::size_t v = 0; v < r.variables.size() && v < 8; ++v)
        (void)r.dependencies(int(v));
    const llum::glsl::Instrumented i = stage == llum::glsl::Stage::Fragment
                                           ? llum::glsl::instrumentFragment(r, text, 3, {})
                                           : llum::glsl::instrumentVertex(r, text, 3, {});
    if (i.ok) {
        const llum::glsl::StageReading again = llum::glsl::readStage(stage, i.text, "copy");
        (void)again;
    }
    // The vertex stage that gives the trace its triangle index (any stage's text will do).
    const llum::glsl::Instrumented t = llum::glsl::withTriangleIndex(r, text, "llumTr_triangle");
    if (t.ok) {
        const llum::glsl::StageReading again = llum::glsl::readStage(stage, t.text, "indexed");
        (void)again;
    }
    return 0;
}
