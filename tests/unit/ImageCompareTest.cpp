#include "llum/ImageCompare.h"
#include "llum/Error.h"

#include <gtest/gtest.h>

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
    EXPECT_EQ(c.heatMap.at(3, 4).r, 255);                        // over: yellow to red
    EXPECT_EQ(c.heatMap.at(5, 5), glm::u8vec4(0, 64, 255, 255)); // within: blue
    EXPECT_EQ(c.heatMap.at(0, 0), glm::u8vec4(25, 25, 25, 255)); // equal: dim grey of a
}

TEST(ImageCompare, DifferentSizesThrow) {
    EXPECT_THROW(compareImages(Image(2, 2), Image(2, 3), 2), Error);
}
