#pragma once

#include "llum/core/Image.h"

#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>

namespace llum {

/// What compareImages finds between two images of the same size (RGB channels; alpha is
/// ignored).
struct ImageComparison {
    int maxDiff = 0;            ///< largest per-channel difference, 0..255
    double meanDiff = 0.0;      ///< mean per-channel difference over every pixel
    std::size_t pixelsOver = 0; ///< pixels with a channel differing by more than the threshold
    double fractionOver = 0.0;  ///< pixelsOver / pixel count
    int threshold = 0;          ///< the per-channel threshold used
    Image heatMap;              ///< each pixel's largest channel difference, heatMapColour

    /// At most `maxFraction` of the pixels over the threshold, and none differing by more
    /// than `hardMax`.
    bool passes(double maxFraction, int hardMax = 255) const {
        return fractionOver <= maxFraction && maxDiff <= hardMax;
    }
};

/// Compares `a` and `b` channel by channel. Throws Error if their sizes differ.
ImageComparison compareImages(const Image& a, const Image& b, int threshold);

/// The pixels a drawing covers, from two renders of it that differ only in the background
/// (one black, one white): those whose RGB is the same in both (alpha ignored). A pixel that
/// blends with the background (a multisampled edge) is not counted. Throws Error if the
/// sizes differ.
std::uint64_t coveredPixels(const Image& onBlack, const Image& onWhite);

/// The heat maps' one colour scale, for a difference d of 0..255 (a pixel's largest channel
/// difference): black at 0, through red (d = 15) to yellow at 255, on t = log2(1 + d) / 8 so
/// that a difference of one level shows (dim red) and each doubling moves as far.
glm::u8vec4 heatMapColour(int d);

/// `heatMap` with its legend drawn below it: the scale from 0 to 255 with a tick at each
/// 2^k - 1 (0, 1, 3, ..., 255: evenly spaced), the ticks' numbers below them (0, 255 and 15
/// always; the others where they fit), and a white tick at `threshold` (none when it is
/// negative). The result is as wide as `heatMap`, at least 64 pixels, and 28 pixels taller.
Image withHeatMapLegend(const Image& heatMap, int threshold = -1);

/// The height of the legend: the bar and its ticks (16 pixels), then the numbers (12).
inline constexpr int HEAT_MAP_LEGEND_HEIGHT = 28;

/// Draws the legend of withHeatMapLegend into `image`, in the `width` x HEAT_MAP_LEGEND_HEIGHT
/// pixels whose top-left corner is (x, y).
void drawHeatMapLegend(Image& image, int x, int y, int width, int threshold = -1);

} // namespace llum
