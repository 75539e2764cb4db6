// What a click on the page's picture explains (llum/lab/PictureClicks.h): the view the pixel is
// in, in that view's pixels, and the heat map's difference read from the picture.
#include "llum/lab/PictureClicks.h"

#include "llum/scene/SceneLoader.h"
#include "llum/soft/Explain.h"

#include <gtest/gtest.h>

using namespace llum;
using namespace llum::lab;

namespace {

Scene smallScene() {
    Scene s = defaultScene();
    s.image.width = 40;
    s.image.height = 30;
    return s;
}

} // namespace

TEST(LabPictureClicks, ASplitsPixelIsExplainedInItsViewWithItsShading) {
    const Scene scene = smallScene();
    SplitView split;
    split.enabled = true;
    split.left = Shading::Flat;
    split.right = Shading::Phong;
    const Image picture(80, 30);
    Scene right = scene;
    right.shading = Shading::Phong;
    EXPECT_EQ(explainPicture(scene, split, picture, 40 + 20, 15, {}),
              "view 1, pixel (20, 15):\n" + explanationText(explainPixel(right, 20, 15), right));
    EXPECT_EQ(viewScene(scene, split, 0).shading, Shading::Flat);
    split.enabled = false;
    EXPECT_EQ(explainPicture(scene, split, picture, 20, 15, {}),
              explanationText(explainPixel(scene, 20, 15), scene));
}

TEST(LabPictureClicks, TheHeatMapsPixelIsTheLargestChannelDifference) {
    const Scene scene = smallScene();
    SplitView split;
    split.enabled = true;
    split.heatMap = true;
    Image picture(120, 30);
    picture.set(5, 7, {10, 20, 30, 255});
    picture.set(45, 7, {15, 5, 31, 255});
    EXPECT_EQ(explainPicture(scene, split, picture, 85, 7, {}),
              "view 2 (the heat map), pixel (5, 7): the largest channel difference |left - right| "
              "is 15/255 (left 10 20 30, right 15 5 31)\n");
    EXPECT_TRUE(pictureVectors(scene, split, 85, 7, {}).empty());
}

// The arrows start where the clicked point is: N first, from the pixel's centre's point.
TEST(LabPictureClicks, TheVectorsAreSixNumbersEachAndStartAtTheClick) {
    const Scene scene = smallScene();
    const SplitView split;
    const std::vector<float> v = pictureVectors(scene, split, 20, 15, {});
    ASSERT_FALSE(v.empty());
    ASSERT_EQ(v.size() % 6, 0u);
    EXPECT_EQ(v[0], 0.0f);  // N
    EXPECT_EQ(v[1], -1.0f); // no light
    EXPECT_NEAR(v[2], 20.5f, 1.0f);
    EXPECT_NEAR(v[3], 15.5f, 1.0f);
    EXPECT_TRUE(pictureVectors(scene, split, 0, 0, {}).empty()); // the background
    EXPECT_FLOAT_EQ(vectorLength(scene), 5.0f * sceneScale(scene));
}
