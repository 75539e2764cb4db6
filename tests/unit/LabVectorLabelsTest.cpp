// The words beside an inspected point's arrows (lab::vectorLabels), with a font of fixed
// width: where each goes, what the values say, the colour at the pixel per vertex, and the
// line that says labels were left out of a view too small for them.
#include "llum/lab/VectorLabels.h"

#include "llum/lab/SplitViews.h"
#include "llum/scene/SceneLoader.h"
#include "llum/soft/Explain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace llum;

namespace {

constexpr float CHAR_W = 7.0f, LINE_H = 13.0f;

// A text's box in a font of 7 x 13 pixels a character.
glm::vec2 measure(const std::string& text) {
    std::size_t longest = 0, lines = 1, run = 0;
    for (char c : text) {
        if (c == '\n') {
            ++lines;
            run = 0;
        } else {
            longest = std::max(longest, ++run);
        }
    }
    return {CHAR_W * float(longest), LINE_H * float(lines)};
}

Scene scene(Shading shading, int width, int height) {
    Scene s = defaultScene();
    s.image.width = width;
    s.image.height = height;
    s.shading = shading;
    return s;
}

lab::InspectedPoint inspect(const Scene& s, int x, int y) {
    const PixelExplanation e = explainPixel(s, x, y);
    EXPECT_TRUE(e.hit);
    return *lab::InspectedPoint::from(e, s, 0);
}

} // namespace

TEST(LabVectorLabels, EachArrowIsNamedAtItsTipAndThePointSaysItsTerms) {
    const Scene s = scene(Shading::Phong, 640, 480);
    const lab::InspectedPoint p = inspect(s, 320, 240);
    const lab::VectorsLayout lay = lab::layoutVectors(p, s, 640, 480, 1, 0.3f);
    const lab::VectorLabels v =
        lab::vectorLabels(p, s, lay, 640, 480, 1, Language::English, measure, LINE_H);
    ASSERT_EQ(v.labels.size(), lay.arrows.size() + 1); // the arrows, then the point's values
    EXPECT_FALSE(v.swatch);
    EXPECT_EQ(v.legend, "");
    const float top = float(lab::LABEL_Y + 2 * lab::LABEL_PAD + 2) + LINE_H;
    for (std::size_t k = 0; k < lay.arrows.size(); ++k) {
        const lab::VectorsLayout::Arrow& a = lay.arrows[k];
        const lab::VectorLabel& l = v.labels[k];
        EXPECT_EQ(l.arrow, a.name[0]);
        EXPECT_EQ(l.box.size, measure(l.text));
        EXPECT_TRUE(l.box.shown);
        if (a.endOn())
            EXPECT_EQ(l.text.rfind(std::string(a.name) + " ", 0), 0u) << l.text;
        else
            EXPECT_EQ(l.text, a.name);
        EXPECT_GE(l.box.min.y, top); // below the corner's line and the view's label
    }
    // The values: each light's N.L and R.v, the diffuse and specular terms, ambient, I, as
    // `llum explain` computed them at that pixel.
    const lab::VectorLabel& values = v.labels.back();
    EXPECT_EQ(values.arrow, 0);
    const LightingExplanation f = explainPixel(s, 320, 240).fragment;
    char first[64];
    std::snprintf(first, sizeof first, "L0: N.L %.3f  R.v %.3f\n", f.lights[0].terms.NdotL,
                  f.lights[0].terms.RdotV);
    EXPECT_EQ(values.text.rfind(first, 0), 0u) << values.text;
    char total[64];
    std::snprintf(total, sizeof total, "\nI (%.2f, %.2f, %.2f)", f.total.x, f.total.y, f.total.z);
    EXPECT_EQ(values.text.substr(values.text.size() - std::string(total).size()), total);
    // Apart: no two shown boxes overlap.
    for (std::size_t i = 0; i < v.labels.size(); ++i)
        for (std::size_t j = i + 1; j < v.labels.size(); ++j) {
            const lab::LabelBox& a = v.labels[i].box;
            const lab::LabelBox& b = v.labels[j].box;
            const bool apart = a.min.x + a.size.x <= b.min.x || b.min.x + b.size.x <= a.min.x ||
                               a.min.y + a.size.y <= b.min.y || b.min.y + b.size.y <= a.min.y;
            EXPECT_TRUE(apart) << i << " and " << j;
        }
}

TEST(LabVectorLabels, PerVertexTheColourAtThePixelComesFirstWithItsSwatch) {
    const Scene s = scene(Shading::Gouraud, 640, 480);
    const lab::InspectedPoint p = inspect(s, 320, 240);
    ASSERT_TRUE(p.perVertex());
    const lab::VectorsLayout lay = lab::layoutVectors(p, s, 640, 480, 1, 0.3f);
    const lab::VectorLabels v =
        lab::vectorLabels(p, s, lay, 640, 480, 1, Language::English, measure, LINE_H);
    ASSERT_EQ(v.labels.size(), 1 + lay.arrows.size() + 3); // the colour, arrows, 3 vertices
    EXPECT_EQ(v.labels[0].text.rfind("    ", 0), 0u);      // room for the swatch
    EXPECT_TRUE(v.swatch);
    EXPECT_EQ(v.color, lab::relight(p, s).color);
    EXPECT_EQ(v.labels.back().text.rfind("vertex 2\n", 0), 0u) << v.labels.back().text;
}

TEST(LabVectorLabels, AViewTooSmallLeavesLabelsOutAndSaysSoBelowItsLabel) {
    const Scene s = scene(Shading::Gouraud, 160, 90);
    const lab::InspectedPoint p = inspect(s, 80, 45);
    const lab::VectorsLayout lay = lab::layoutVectors(p, s, 160, 90, 1, 0.3f);
    const lab::VectorLabels v =
        lab::vectorLabels(p, s, lay, 160, 90, 1, Language::English, measure, LINE_H);
    const std::size_t shown = std::count_if(v.labels.begin(), v.labels.end(),
                                            [](const lab::VectorLabel& l) { return l.box.shown; });
    ASSERT_LT(shown, v.labels.size());
    EXPECT_EQ(v.legend, lab::vectorsLegend(v.labels.size() - shown));
    const float top = float(lab::LABEL_Y + 2 * lab::LABEL_PAD + 2) + LINE_H;
    EXPECT_EQ(v.legendAt, glm::vec2(4.0f, top));
    for (const lab::VectorLabel& l : v.labels)
        if (l.box.shown) // placed again below the legend's line
            EXPECT_GE(l.box.min.y, top + LINE_H + 2.0f);
    EXPECT_EQ(v.swatch, v.labels[0].box.shown);
}
