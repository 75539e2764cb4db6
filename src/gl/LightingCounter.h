#pragma once

#include "llum/gl/GlObjects.h"

#include <cstdint>
#include <string>

namespace llum::gl {

/// The atomic counter that the counting variant of llum's programs (COUNT_LIGHTING)
/// increments once per evaluation of the lighting formula, where it runs: in the vertex
/// shader for flat and gouraud, in the fragment shader for phong. Needs
/// GL_ARB_shader_atomic_counters with counters in both stages (llvmpipe has them; WebGL2
/// has none: supported() is false there).
class LightingCounter {
  public:
    /// True if the driver can count in both stages.
    static bool supported();
    /// The lines after `#version` that the counting variant of a stage needs: the extension,
    /// COUNT_LIGHTING, and for the fragment stage the depth test before the shader where the
    /// driver allows it (a shader with side effects otherwise runs before it, and would count
    /// fragments the timed program never lights).
    static std::string prelude(bool fragmentStage);

    /// Sets the counter to 0 and binds it to binding 0 (needs a current context).
    void reset();
    /// Waits for the draws since reset() and reads the counter.
    std::uint64_t read();

  private:
    Buffer buffer_;
};

} // namespace llum::gl
