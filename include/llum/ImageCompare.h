#pragma once

#include "llum/Image.h"

#include <cstddef>

namespace llum {

/// What compareImages finds between two images of the same size (RGB channels; alpha is
/// ignored).
struct ImageComparison {
    int maxDiff = 0;            ///< largest per-channel difference, 0..255
    double meanDiff = 0.0;      ///< mean per-channel difference over every pixel
    std::size_t pixelsOver = 0; ///< pixels with a channel differing by more than the threshold
    double fractionOver = 0.0;  ///< pixelsOver / pixel count
    int threshold = 0;          ///< the per-channel threshold used
    Image heatMap; ///< dim grey copy of `a`; blue where 0 < diff <= threshold, yellow to red above

    /// At most `maxFraction` of the pixels over the threshold, and none differing by more
    /// than `hardMax`.
    bool passes(double maxFraction, int hardMax = 255) const {
        return fractionOver <= maxFraction && maxDiff <= hardMax;
    }
};

/// Compares `a` and `b` channel by channel. Throws Error if their sizes differ.
ImageComparison compareImages(const Image& a, const Image& b, int threshold);

} // namespace llum
