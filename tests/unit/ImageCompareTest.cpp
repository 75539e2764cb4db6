#include "llum/core/ImageCompare.h"
#include "llum/core/BitmapFont.h"
#include "llum/core/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace llum;

TEST(ImageCompare, CountsPixelsOverTheThresholdAndDrawsThemInTheHeatMap) {
    Image a(10, 10), b(10, 10);
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        a.pixels[i] = b.pixels[i] = 100;
    EXPECT_EQ(compareImages(a, b, 2).maxDiff, 0);
    EXPECT_TRUE(compareImages(a, b, 2).passes(0.0, 0));
    b.set(3, 4, {103, 100, 100, 100}); // over 2
    b.set(5, 5, {100, 98, 100, 100});  // at 2: not over
    const ImageComparison c = compareImages(a, b, 2);
    EXPECT_EQ(c.maxDiff, 3);
    EXPECT_EQ(c.pixelsOver, 1u);
    EXPECT_DOUBLE_EQ(c.fractionOver, 0.01);
    EXPECT_DOUBLE_EQ(c.meanDiff, 5.0 / 300.0);
    EXPECT_TRUE(c.passes(0.01));
    EXPECT_FALSE(c.passes(0.009));
    EXPECT_FALSE(c.passes(0.01, 2));
    // The heat map shows each pixel's largest difference on the one scale, whatever the
    // threshold: d = 3 is at log2(4) / 8 = 1/4 of it, red at half strength; d = 2 at
    // log2(3) / 8; equal pixels are black.
    EXPECT_EQ(c.heatMap.at(3, 4), glm::u8vec4(128, 0, 0, 255));
    const int red2 = int(255.0 * 2.0 * std::log2(3.0) / 8.0 + 0.5);
    EXPECT_EQ(c.heatMap.at(5, 5), glm::u8vec4(red2, 0, 0, 255));
    EXPECT_EQ(c.heatMap.at(0, 0), glm::u8vec4(0, 0, 0, 255));
}

TEST(ImageCompare, TheHeatMapScaleGoesFromBlackThroughRedToYellow) {
    // t = log2(1 + d) / 8; red = min(1, 2t), green = max(0, 2t - 1), blue 0.
    for (int d : {0, 1, 2, 7, 15, 16, 100, 200, 254, 255}) {
        const double t = std::log2(1.0 + d) / 8.0;
        const int r = int(255.0 * std::min(1.0, 2.0 * t) + 0.5);
        const int g = int(255.0 * std::max(0.0, 2.0 * t - 1.0) + 0.5);
        EXPECT_EQ(heatMapColour(d), glm::u8vec4(r, g, 0, 255)) << "d = " << d;
    }
    EXPECT_EQ(heatMapColour(0), glm::u8vec4(0, 0, 0, 255));
    EXPECT_EQ(heatMapColour(15), glm::u8vec4(255, 0, 0, 255));
    EXPECT_EQ(heatMapColour(255), glm::u8vec4(255, 255, 0, 255));
    EXPECT_EQ(heatMapColour(-3), heatMapColour(0));
    EXPECT_EQ(heatMapColour(400), heatMapColour(255));
    // Larger differences are never darker.
    for (int d = 1; d <= 255; ++d) {
        const glm::u8vec4 a = heatMapColour(d - 1), b = heatMapColour(d);
        EXPECT_GE(int(b.r) + int(b.g), int(a.r) + int(a.g)) << d;
    }
}

TEST(ImageCompare, TheLegendIsDrawnBelowTheHeatMap) {
    Image heat(100, 10);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 100; ++x)
            heat.set(x, y, {1, 2, 3, 255});
    const Image out = withHeatMapLegend(heat, 2);
    ASSERT_EQ(out.width, 100);
    ASSERT_EQ(out.height, 10 + HEAT_MAP_LEGEND_HEIGHT);
    ASSERT_EQ(HEAT_MAP_LEGEND_HEIGHT, 28);
    EXPECT_EQ(out.at(50, 5), glm::u8vec4(1, 2, 3, 255)); // the heat map, unchanged
    // The bar (rows 3..10 of the legend) runs from the scale's black, two pixels in, to its
    // yellow, two pixels from the right edge.
    EXPECT_EQ(out.at(2, 10 + 6), glm::u8vec4(0, 0, 0, 255));
    EXPECT_EQ(out.at(97, 10 + 6), glm::u8vec4(255, 255, 0, 255));
    EXPECT_EQ(out.at(0, 10 + 6), glm::u8vec4(0, 0, 0, 255)); // the margin
    // Ticks below the bar at each 2^k - 1, evenly spaced: 0 at x = 2, 15 at the middle
    // (2 + 47.5, rounded away from zero), 255 at 97.
    const int ticksRow = 10 + 12;
    for (int x : {2, 50, 97})
        EXPECT_EQ(out.at(x, ticksRow), glm::u8vec4(160, 160, 160, 255)) << x;
    EXPECT_EQ(out.at(3, ticksRow), glm::u8vec4(0, 0, 0, 255));
    // The threshold (2: at log2(3) / 8 of the bar) is white above the bar.
    const int at = 2 + int(std::lround(std::log2(3.0) / 8.0 * 95.0));
    EXPECT_EQ(out.at(at, 10 + 1), glm::u8vec4(255, 255, 255, 255));
    EXPECT_EQ(out.at(at + 3, 10 + 1), glm::u8vec4(0, 0, 0, 255));
    // A narrow heat map gets a legend 64 pixels wide.
    EXPECT_EQ(withHeatMapLegend(Image(8, 8)).width, 64);
}

TEST(ImageCompare, TheLegendNumbersItsEndsAndItsMiddle) {
    const Image out = withHeatMapLegend(Image(100, 10));
    // "0", "15" and "255" under their ticks (x = 2, 50, 97: see above), centred on them and
    // kept inside the legend, in rows 16.. of the legend: the same pixels as BitmapFont draws
    // there on black.
    const BitmapFont font(1);
    const int top = 10 + 16;
    struct Label {
        std::string text;
        int left;
    };
    const int w0 = font.width("0"), w15 = font.width("15"), w255 = font.width("255");
    for (const Label& l : {Label{"0", std::max(0, 2 - w0 / 2)}, Label{"15", 50 - w15 / 2},
                           Label{"255", std::min(97 - w255 / 2, 100 - w255)}}) {
        Image expected(100, 12);
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 100; ++x)
                expected.set(x, y, {0, 0, 0, 255});
        font.draw(expected, l.left, 0, l.text, {0.8f, 0.8f, 0.8f});
        int lit = 0;
        for (int y = 0; y < 12; ++y)
            for (int x = l.left; x < l.left + font.width(l.text); ++x) {
                EXPECT_EQ(out.at(x, top + y), expected.at(x, y)) << l.text << " at " << x;
                lit += expected.at(x, y).r > 0;
            }
        EXPECT_GT(lit, 5) << l.text << " is drawn";
    }
}

TEST(ImageCompare, DifferentSizesThrow) {
    EXPECT_THROW(compareImages(Image(2, 2), Image(2, 3), 2), Error);
}

TEST(ImageCompare, CoveredPixelsAreThoseThatKeepTheirColourOverBothBackgrounds) {
    // 4x3, drawn by hand: the background is black in one, white in the other; the object
    // covers the left two columns (6 pixels), one of them lit black, one with another alpha.
    Image onBlack(4, 3), onWhite(4, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) {
            onBlack.set(x, y, {0, 0, 0, 255});
            onWhite.set(x, y, {255, 255, 255, 255});
        }
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 2; ++x) {
            onBlack.set(x, y, {10, 20, 30, 255});
            onWhite.set(x, y, {10, 20, 30, 255});
        }
    onBlack.set(0, 1, {0, 0, 0, 255}); // lit black: still covered
    onWhite.set(0, 1, {0, 0, 0, 255});
    onWhite.set(1, 2, {10, 20, 30, 7}); // alpha is not colour
    // A multisampled edge, half object and half background: 5 + 0.5 (255 - 5) on white.
    onBlack.set(2, 0, {5, 5, 5, 255});
    onWhite.set(2, 0, {130, 130, 130, 255});
    // One channel differs by one level: not the same colour.
    onBlack.set(3, 2, {40, 40, 40, 255});
    onWhite.set(3, 2, {40, 41, 40, 255});
    EXPECT_EQ(coveredPixels(onBlack, onWhite), 6u);
    EXPECT_EQ(coveredPixels(onBlack, onBlack), 12u);
    EXPECT_THROW(coveredPixels(onBlack, Image(3, 4)), Error);
}
