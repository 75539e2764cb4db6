// llum_lab's split view (llum/lab/SplitViews.h): the labels, the view under a column, the heat
// map and the composite that the viewer's screenshots and the page's picture both are.
#include "llum/lab/SplitViews.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>

using namespace llum;
using lab::SplitView;

namespace {

Scene sceneWith(std::initializer_list<NormalsMode> normals) {
    Scene s;
    s.shading = Shading::Flat;
    for (NormalsMode n : normals) {
        Object o;
        o.spec.normals = n;
        s.objects.push_back(o);
    }
    return s;
}

Image filled(int w, int h, glm::u8vec4 c) {
    Image im(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            im.set(x, y, c);
    return im;
}

} // namespace

TEST(LabSplit, EachViewIsLabelledAsBothFrontEndsShowIt) {
    Scene s = sceneWith({NormalsMode::Vertex, NormalsMode::Vertex});
    SplitView split;
    EXPECT_EQ(lab::viewLabels(split, s), "0: flat, vertex normals, phong R.v");
    split.enabled = true;
    split.heatMap = true;
    s.specular = SpecularModel::Blinn;
    EXPECT_EQ(lab::viewLabels(split, s), "0: gouraud, vertex normals, blinn N.H\n"
                                         "1: phong, vertex normals, blinn N.H\n"
                                         "2: difference |left - right|");
    s.objects[1].spec.normals = NormalsMode::Face;
    EXPECT_EQ(lab::viewLabel(split, s, 0), "0: gouraud, mixed normals, blinn N.H");
    EXPECT_EQ(lab::viewLabel(split, Scene{}, 1), "1: phong, phong R.v"); // no objects

    // The viewer's "yours" side and the reference beside it.
    split.yours = {false, true};
    EXPECT_EQ(lab::viewLabel(split, s, 1), "1: yours, no shaders open");
    EXPECT_EQ(lab::viewLabel(split, s, 1, {"a.vert + b.frag", "", ""}),
              "1: yours, a.vert + b.frag");
    EXPECT_EQ(lab::viewLabel(split, s, 1, {"a.vert + b.frag", "colorF@12", ""}),
              "1: yours, watch colorF@12");
    EXPECT_EQ(lab::viewLabel(split, s, 0, {"", "", "per-vertex"}),
              "0: gouraud (your stage), mixed normals, blinn N.H");
    EXPECT_EQ(lab::viewLabel(split, s, 0, {"", "", "per-fragment"}),
              "0: gouraud (yours is per-fragment), mixed normals, blinn N.H");
    // Without a split there are no sides: "yours" is not shown.
    split.enabled = false;
    EXPECT_EQ(lab::viewLabel(split, s, 0, {"a.vert + b.frag", "", "per-vertex"}),
              "0: flat, mixed normals, blinn N.H");
}

TEST(LabSplit, TheViewUnderAColumnAndEachViewsShading) {
    SplitView split;
    int x = 250;
    EXPECT_EQ(split.viewAt(x, 100), 0); // no split: one view, x as it was
    EXPECT_EQ(x, 250);
    split.enabled = true;
    x = 150;
    EXPECT_EQ(split.viewAt(x, 100), 1);
    EXPECT_EQ(x, 50);
    x = 250; // past the right side without a heat map: still the right side
    EXPECT_EQ(split.viewAt(x, 100), 1);
    EXPECT_EQ(x, 150);
    split.heatMap = true;
    x = 250;
    EXPECT_EQ(split.viewAt(x, 100), 2);
    EXPECT_EQ(x, 50);
    x = 30;
    EXPECT_EQ(split.viewAt(x, 0), 0); // no width yet
    EXPECT_EQ(x, 30);

    split.left = Shading::Flat;
    split.right = Shading::Gouraud;
    EXPECT_EQ(split.shading(0, Shading::Phong), Shading::Flat);
    EXPECT_EQ(split.shading(1, Shading::Phong), Shading::Gouraud);
    split.enabled = false;
    EXPECT_EQ(split.shading(1, Shading::Phong), Shading::Phong);
    split.enabled = true;
    split.yours = {true, false};
    EXPECT_TRUE(split.isYours(0));
    EXPECT_FALSE(split.isYours(1));
    EXPECT_FALSE(split.isYours(2));
    EXPECT_EQ(split.referenceShading(0), Shading::Gouraud); // the other side's
    split.yours = {true, true};
    EXPECT_EQ(split.referenceShading(0), Shading::Phong); // both yours: phong
}

TEST(LabSplit, TheHeatMapCarriesItsLegendOnlyWhereItFits) {
    // Every pixel differs by 5 in green: compareImages' heat map at threshold 0.
    for (int h : {10, 40}) {
        const Image a = filled(64, h, {10, 20, 30, 255}), b = filled(64, h, {10, 25, 30, 255});
        const ImageComparison c = compareImages(a, b, 0);
        const lab::HeatMapView v = lab::heatMapView(a, b);
        EXPECT_EQ(v.maxDiff, 5);
        ASSERT_EQ(v.image.width, 64);
        ASSERT_EQ(v.image.height, h);
        const int legendTop = h - HEAT_MAP_LEGEND_HEIGHT;
        int changed = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < 64; ++x) {
                if (y < legendTop || h < HEAT_MAP_LEGEND_HEIGHT)
                    EXPECT_EQ(v.image.at(x, y), c.heatMap.at(x, y)) << x << "," << y;
                else
                    changed += v.image.at(x, y) != c.heatMap.at(x, y);
            }
        if (h >= HEAT_MAP_LEGEND_HEIGHT)
            EXPECT_GT(changed, 60 * 4); // the bar is 8 rows of 60 columns
        else
            EXPECT_EQ(changed, 0);
    }
}

TEST(LabSplit, TheCompositeIsTheViewsOnTheBackgroundWithTheirLabelsClipped) {
    const glm::u8vec4 red(255, 0, 0, 255), green(0, 255, 0, 255), blue(0, 0, 255, 255);
    const Image a = filled(4, 3, red), b = filled(4, 3, green);
    // 9 x 4: a column and a row the views do not cover show the background.
    Image c = lab::composeViews({&a, &b}, 4, 9, 4, glm::vec3(0.0f, 0.0f, 1.0f));
    ASSERT_EQ(c.width, 9);
    ASSERT_EQ(c.height, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 9; ++x)
            EXPECT_EQ(c.at(x, y), y == 3 || x == 8 ? blue : x < 4 ? red : green) << x << "," << y;
    // A missing view (nullptr) is the background.
    c = lab::composeViews({&a, nullptr}, 4, 8, 3, glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(c.at(5, 1), blue);

    // Labels: a black box at (LABEL_X, LABEL_Y) of each view, white text in it, clipped to
    // its view; none for a single view.
    const Image wide = filled(20, 40, red), wide2 = filled(20, 40, green);
    c = lab::composeViews({&wide, &wide2}, 20, 40, 40, glm::vec3(0.0f), {"0: gouraud", "1: x"});
    const glm::u8vec4 black(0, 0, 0, 255);
    EXPECT_EQ(c.at(lab::LABEL_X, lab::LABEL_Y), black);      // the box's corner (its pad)
    EXPECT_EQ(c.at(20 + lab::LABEL_X, lab::LABEL_Y), black); // view 1's
    EXPECT_EQ(c.at(lab::LABEL_X - 1, lab::LABEL_Y), red);
    EXPECT_EQ(c.at(lab::LABEL_X, lab::LABEL_Y - 1), red);
    // "0: gouraud" is wider than view 0's 16 columns after LABEL_X: clipped at its edge.
    EXPECT_EQ(c.at(19, lab::LABEL_Y), black);
    EXPECT_EQ(c.at(20, lab::LABEL_Y + 1), green);
    int white = 0;
    for (int y = lab::LABEL_Y; y < 40; ++y)
        for (int x = 0; x < 20; ++x)
            white += c.at(x, y) == glm::u8vec4(255, 255, 255, 255);
    EXPECT_GT(white, 10);
    c = lab::composeViews({&wide}, 20, 20, 40, glm::vec3(0.0f), {"0: gouraud"});
    EXPECT_EQ(c.at(lab::LABEL_X, lab::LABEL_Y), red);
}

namespace {

// A renderer of one view that paints the view in a grey of its shading (none 0 .. phong 30).
Image paintShading(const Scene& s) {
    Image img(s.image.width, s.image.height);
    const auto g = std::uint8_t(10 * int(s.shading));
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            img.set(x, y, {g, g, g, 255});
    return img;
}

} // namespace

// Each side drawn with its shading, side by side; the heat map their difference; the scene's
// shading as it was afterwards, also when the renderer throws.
TEST(LabSplit, ASplitPictureIsItsSidesAndTheirHeatMap) {
    Scene scene;
    scene.image.width = 20;
    scene.image.height = 200; // tall enough for the legend
    scene.shading = Shading::Gouraud;
    lab::SplitView split;
    const lab::SplitPicture one = lab::drawSplit(scene, split, paintShading);
    EXPECT_EQ(one.image.width, 20);
    EXPECT_EQ(one.heatMax, -1);
    EXPECT_EQ(one.image.at(5, 5).r, 20); // gouraud
    split.enabled = true;
    split.left = Shading::Flat;
    split.right = Shading::Phong;
    split.heatMap = true;
    const lab::SplitPicture two = lab::drawSplit(scene, split, paintShading);
    EXPECT_EQ(two.image.width, 60);
    EXPECT_EQ(two.image.height, 200);
    EXPECT_EQ(two.image.at(5, 100).r, 10);      // flat
    EXPECT_EQ(two.image.at(20 + 5, 100).r, 30); // phong
    EXPECT_EQ(two.heatMax, 20);
    EXPECT_EQ(scene.shading, Shading::Gouraud);
    int calls = 0;
    EXPECT_THROW(lab::drawSplit(scene, split,
                                [&](const Scene& s) -> Image {
                                    if (++calls == 2)
                                        throw std::runtime_error("out of memory");
                                    return paintShading(s);
                                }),
                 std::runtime_error);
    EXPECT_EQ(scene.shading, Shading::Gouraud);
}
