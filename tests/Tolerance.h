#pragma once

// Image tolerances, kept in one place. Each looser override elsewhere says why.
namespace llum::test {

/// A pixel computed by the GPU against SPEC §2 evaluated in the test: 1/255 for float
/// differences between the shader and the test's arithmetic, after rounding to 8 bits.
inline constexpr int PIXEL_FORMULA_TOLERANCE = 1;

/// Whole images compared across renderers: per-channel difference and fraction of pixels
/// allowed over it (SPEC-style 2/255 and 0.1%).
inline constexpr int IMAGE_MAX_DIFF = 2;
inline constexpr double IMAGE_MAX_FRACTION = 0.001;

/// No pixel of a GPU vs CPU comparison may differ by more than this, over the whole image:
/// coverage is bit-exact (same fixed-point edges), so only float rounding may differ.
inline constexpr int IMAGE_HARD_MAX_DIFF = 16;

} // namespace llum::test
