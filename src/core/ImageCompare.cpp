#include "llum/core/ImageCompare.h"

#include "llum/core/BitmapFont.h"
#include "llum/core/Error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace llum {

namespace {

constexpr int BAR_HEIGHT = 16;    // the bar, its ticks and the threshold's mark
constexpr int LABELS_HEIGHT = 12; // one line of stb_easy_font at scale 1
constexpr int LEGEND_HEIGHT = BAR_HEIGHT + LABELS_HEIGHT;
static_assert(LEGEND_HEIGHT == HEAT_MAP_LEGEND_HEIGHT);
constexpr int LABEL_GAP = 4; // the least room between two numbers
const glm::vec3 LABEL_COLOUR{0.8f, 0.8f, 0.8f};
constexpr int LEGEND_MIN_WIDTH = 64;

// Where a difference d falls on the scale: 0 at d = 0, 1 at d = 255.
float scalePosition(int d) {
    return std::log2(1.0f + float(std::clamp(d, 0, 255))) / 8.0f;
}

// Black, through red at t = 0.5, to yellow at t = 1.
glm::u8vec4 scaleColour(float t) {
    const float r = std::min(1.0f, 2.0f * t);
    const float g = std::max(0.0f, 2.0f * t - 1.0f);
    return {std::uint8_t(255.0f * r + 0.5f), std::uint8_t(255.0f * g + 0.5f), 0, 255};
}

} // namespace

glm::u8vec4 heatMapColour(int d) {
    static const std::array<glm::u8vec4, 256> table = [] {
        std::array<glm::u8vec4, 256> t{};
        for (int i = 0; i < 256; ++i)
            t[std::size_t(i)] = scaleColour(scalePosition(i));
        return t;
    }();
    return table[std::size_t(std::clamp(d, 0, 255))];
}

namespace {

void requireSameSize(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw Error("the images differ in size: " + std::to_string(a.width) + "x" +
                    std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                    std::to_string(b.height));
}

} // namespace

std::uint64_t coveredPixels(const Image& onBlack, const Image& onWhite) {
    requireSameSize(onBlack, onWhite);
    std::uint64_t n = 0;
    for (std::size_t p = 0; p + 3 < onBlack.pixels.size(); p += 4)
        n += onBlack.pixels[p] == onWhite.pixels[p] &&
             onBlack.pixels[p + 1] == onWhite.pixels[p + 1] &&
             onBlack.pixels[p + 2] == onWhite.pixels[p + 2];
    return n;
}

ImageComparison compareImages(const Image& a, const Image& b, int threshold) {
    requireSameSize(a, b);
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
        if (d > threshold)
            ++r.pixelsOver;
        const glm::u8vec4 h = heatMapColour(d);
        std::copy_n(&h[0], 4, &r.heatMap.pixels[4 * p]);
    }
    r.meanDiff = n ? double(sum) / double(3 * n) : 0.0;
    r.fractionOver = n ? double(r.pixelsOver) / double(n) : 0.0;
    return r;
}

void drawHeatMapLegend(Image& image, int x, int y, int width, int threshold) {
    // Rows 3..10: the bar; 11..14: the ticks; the threshold's tick, white, in rows 0..2 and
    // 11..15, above and below the bar.
    const int n = width - 4; // a two-pixel margin each side, so the end ticks show
    if (n < 2)
        return;
    auto put = [&](int px, int py, glm::u8vec4 c) {
        if (px >= 0 && py >= 0 && px < image.width && py < image.height)
            image.set(px, py, c);
    };
    for (int i = 0; i < n; ++i) {
        const glm::u8vec4 c = scaleColour(float(i) / float(n - 1));
        for (int row = 3; row <= 10; ++row)
            put(x + 2 + i, y + row, c);
    }
    auto column = [&](int d) { return x + 2 + int(std::lround(scalePosition(d) * float(n - 1))); };
    for (int d = 0; d <= 255; d = 2 * d + 1)
        for (int row = 11; row <= 14; ++row)
            put(column(d), y + row, {160, 160, 160, 255});
    if (threshold >= 0)
        for (int row = 0; row < BAR_HEIGHT; ++row)
            if (row < 3 || row > 10)
                put(column(threshold), y + row, {255, 255, 255, 255});
    // The ticks' numbers below them, centred on their tick and kept inside the legend: the
    // ends and the middle first, then the others where they fit without touching a neighbour.
    const BitmapFont font(1);
    std::vector<std::pair<int, int>> taken; // [left, right) of each number drawn
    for (int d : {0, 255, 15, 3, 63, 1, 7, 31, 127}) {
        const std::string text = std::to_string(d);
        const int w = font.width(text);
        const int left = std::clamp(column(d) - w / 2, x, x + width - w);
        const bool fits =
            left >= x && std::none_of(taken.begin(), taken.end(), [&](std::pair<int, int> t) {
                return left < t.second + LABEL_GAP && t.first < left + w + LABEL_GAP;
            });
        if (!fits)
            continue;
        font.draw(image, left, y + BAR_HEIGHT, text, LABEL_COLOUR);
        taken.emplace_back(left, left + w);
    }
}

Image withHeatMapLegend(const Image& heatMap, int threshold) {
    Image out(std::max(heatMap.width, LEGEND_MIN_WIDTH), heatMap.height + LEGEND_HEIGHT);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            out.set(x, y, {0, 0, 0, 255});
    for (int y = 0; y < heatMap.height; ++y)
        for (int x = 0; x < heatMap.width; ++x)
            out.set(x, y, heatMap.at(x, y));
    drawHeatMapLegend(out, 0, heatMap.height, out.width, threshold);
    return out;
}

} // namespace llum
