#pragma once

#include "llum/Image.h"

namespace llum::viewer {

/// The difference of two images of one size as a heat map into `out` (resized only when the
/// size changes): per pixel the largest channel difference d, black where d = 0, through red
/// to yellow at d >= `saturation` (in 8-bit levels). Returns the largest d.
int heatMap(const Image& a, const Image& b, Image& out, int saturation = 32);

} // namespace llum::viewer
