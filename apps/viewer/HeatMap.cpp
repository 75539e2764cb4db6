#include "HeatMap.h"

#include <algorithm>
#include <cstdlib>

namespace llum::viewer {

int heatMap(const Image& a, const Image& b, Image& out, int saturation) {
    if (out.width != a.width || out.height != a.height)
        out = Image(a.width, a.height);
    int largest = 0;
    const std::size_t n = std::min(a.pixels.size(), b.pixels.size());
    for (std::size_t i = 0; i + 3 < n; i += 4) {
        int d = 0;
        for (std::size_t c = 0; c < 3; ++c)
            d = std::max(d, std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])));
        largest = std::max(largest, d);
        const float t = std::min(1.0f, float(d) / float(std::max(saturation, 1)));
        const float r = t <= 0.5f ? 2.0f * t : 1.0f;
        const float g = t <= 0.5f ? 0.0f : 2.0f * t - 1.0f;
        out.pixels[i] = std::uint8_t(255.0f * r + 0.5f);
        out.pixels[i + 1] = std::uint8_t(255.0f * g + 0.5f);
        out.pixels[i + 2] = 0;
        out.pixels[i + 3] = 255;
    }
    return largest;
}

} // namespace llum::viewer
