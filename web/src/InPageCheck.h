#pragma once

// `llum check` in the page (window.llumCheck, docs/web.md): the same probes, reading and
// diagnosis as native (src/check compiled to wasm, with llum_glsl on glslang), every job in
// this process on a WebGL2 context of its own (the canvas #check-canvas; src/check/PageJobs.cpp).

#include <string>

namespace llum::web {

/// Checks the pair as `llum check --json [--exercise FILE]` does and returns the JSON object
/// it prints (formatJson), or {"error": "..."} for what the command line reports as an error
/// (a bad exercise file). `exerciseJson` empty: no exercise. The pair's files are named
/// student.vert and student.frag in the report.
std::string checkPair(const std::string& vertex, const std::string& fragment,
                      const std::string& exerciseJson);

} // namespace llum::web
