#pragma once

namespace llum {

/// How varyings are interpolated across a triangle.
enum class Interpolation {
    PerspectiveCorrect, ///< what OpenGL does: attribute/w and 1/w interpolated, then divided
    Affine,             ///< the lecture's screen-space formulas (C_a, C_b, C_s), for figures
};

/// Which renderer draws (`llum render --backend`): OpenGL or the CPU reference.
enum class Backend { Gl, Cpu };

/// Options of the CPU reference renderer that the scene does not carry. The defaults
/// reproduce what the GPU renderer draws.
struct RenderOptions {
    Interpolation interpolation = Interpolation::PerspectiveCorrect;
    int threads = 0; ///< 0: one per hardware thread
};

} // namespace llum
