#pragma once

// A cap on the loops of a student's stage for the browser: WebGL2 cannot stop a shader that
// never ends (headless Chromium's SwiftShader was seen to block the tab for more than 280 s on
// one draw, with no context loss: docs/web.md), so on the page every `for`, `while` and
// `do ... while` of a translation (llum/glsl/GlslEs.h) also tests a counter of the turns of
// every loop of that invocation, and stops at `limit`. A loop that ends by itself within the
// limit runs exactly as written; no line moves (the test goes on the loop's own line).
#include <string>

namespace llum::glsl {

struct GuardedStage {
    std::string text; ///< the stage with its loops capped
    int loops = 0;    ///< the loops capped (0: the text is unchanged)
};

/// `es`: a stage as toGlslEs writes it (the line `precision highp int;` after the version
/// line, where the counter is declared, on that same line). Loops in a preprocessor line (a
/// macro's body) are left alone. A text without the precision line comes back unchanged.
GuardedStage guardLoops(const std::string& es, int limit);

} // namespace llum::glsl
