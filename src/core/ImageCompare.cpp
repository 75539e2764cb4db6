#include "llum/ImageCompare.h"

#include "llum/Error.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace llum {

ImageComparison compareImages(const Image& a, const Image& b, int threshold) {
    if (a.width != b.width || a.height != b.height)
        throw Error("the images differ in size: " + std::to_string(a.width) + "x" +
                    std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                    std::to_string(b.height));
    ImageComparison r;
    r.threshold = threshold;
    r.heatMap = Image(a.width, a.height);
    const std::size_t n = std::size_t(a.width) * std::size_t(a.height);
    std::uint64_t sum = 0;
    for (std::size_t p = 0; p < n; ++p) {
        const std::uint8_t* pa = &a.pixels[4 * p];
        const std::uint8_t* pb = &b.pixels[4 * p];
        int d = 0;
        for (int c = 0; c < 3; ++c) {
            const int dc = std::abs(int(pa[c]) - int(pb[c]));
            sum += std::uint64_t(dc);
            d = std::max(d, dc);
        }
        r.maxDiff = std::max(r.maxDiff, d);
        std::uint8_t* h = &r.heatMap.pixels[4 * p];
        if (d > threshold) {
            ++r.pixelsOver;
            // Yellow just over the threshold, red at 64/255 and beyond.
            const float t =
                std::min(1.0f, float(d - threshold) / float(std::max(1, 64 - threshold)));
            h[0] = 255;
            h[1] = std::uint8_t(255.0f * (1.0f - t));
            h[2] = 0;
        } else if (d > 0) {
            h[0] = 0;
            h[1] = 64;
            h[2] = 255;
        } else {
            // A dim grey copy of `a`, so the differences can be placed on the picture.
            const std::uint8_t g = std::uint8_t((int(pa[0]) + int(pa[1]) + int(pa[2])) / 12);
            h[0] = h[1] = h[2] = g;
        }
        h[3] = 255;
    }
    r.meanDiff = n ? double(sum) / double(3 * n) : 0.0;
    r.fractionOver = n ? double(r.pixelsOver) / double(n) : 0.0;
    return r;
}

} // namespace llum
