// llum_lab's inspected point (llum/lab/InspectedPoint.h): the viewer's arrows and the page's
// explain vectors are one layout; checked here against the projection done by hand of what
// `llum explain` computed at the pixel, and against the light moved afterwards.
#include "llum/lab/InspectedPoint.h"

#include "llum/scene/SceneLoader.h"
#include "llum/soft/Explain.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

using namespace llum;

namespace {

// P + length * d (eye space) to the picture's pixels, row 0 at the top, view `view` of views
// `w` wide: the projection matrix and the viewport map, written out.
glm::vec2 toPixel(const Scene& s, const glm::vec3& eye, int view) {
    const float w = float(s.image.width), h = float(s.image.height);
    const glm::vec4 c = s.camera.proj(w / h) * glm::vec4(eye, 1.0f);
    return {float(view) * w + (c.x / c.w + 1.0f) * 0.5f * w, (1.0f - c.y / c.w) * 0.5f * h};
}

Scene scene() {
    Scene s = defaultScene();
    s.image.width = 200;
    s.image.height = 100;
    s.shading = Shading::Phong;
    return s;
}

} // namespace

TEST(LabInspect, TheArrowsAreTheExplainedVectorsProjected) {
    const Scene s = scene();
    const PixelExplanation e = explainPixel(s, 100, 50);
    ASSERT_TRUE(e.hit);
    for (int view : {0, 1}) { // the right side of a split: the same, 200 pixels to the right
        const std::optional<lab::InspectedPoint> p = lab::InspectedPoint::from(e, s, view);
        ASSERT_TRUE(p);
        const float length = 0.3f;
        const lab::VectorsLayout l = lab::layoutVectors(*p, s, 400, 100, 2, length);
        ASSERT_TRUE(l.visible);
        const LightingExplanation& f = e.fragment;
        std::vector<std::pair<std::string, glm::vec3>> want = {{"N", f.normal}, {"v", f.view}};
        for (std::size_t i = 0; i < f.lights.size(); ++i) {
            want.push_back({"L" + std::to_string(i), f.lights[i].terms.L});
            want.push_back({"R" + std::to_string(i), f.lights[i].terms.R});
        }
        ASSERT_EQ(l.arrows.size(), want.size());
        const glm::vec2 from = toPixel(s, f.position, view);
        for (std::size_t k = 0; k < want.size(); ++k) {
            const lab::VectorsLayout::Arrow& a = l.arrows[k];
            EXPECT_EQ(std::string(a.name), want[k].first);
            EXPECT_NEAR(a.from.x, from.x, 1e-3f);
            EXPECT_NEAR(a.from.y, from.y, 1e-3f);
            const glm::vec2 to =
                toPixel(s, f.position + length * glm::normalize(want[k].second), view);
            EXPECT_NEAR(a.to.x, to.x, 1e-3f) << a.name;
            EXPECT_NEAR(a.to.y, to.y, 1e-3f) << a.name;
        }
    }
    // The background has no point.
    EXPECT_FALSE(lab::InspectedPoint::from(explainPixel(s, 0, 0), s, 0));
}

TEST(LabInspect, ThePointIsRelitWithTheLightsNow) {
    Scene s = scene();
    const PixelExplanation e = explainPixel(s, 100, 50);
    const std::optional<lab::InspectedPoint> p = lab::InspectedPoint::from(e, s, 0);
    ASSERT_TRUE(p);
    ASSERT_EQ(p->points.size(), 1u);
    // Relit as explained: the same L and colour.
    lab::PointLighting now = lab::relight(*p, s);
    ASSERT_EQ(now.lighting.size(), 1u);
    const glm::vec3 L0 = e.fragment.lights[0].terms.L;
    EXPECT_LT(glm::distance(now.lighting[0].lights[0].terms.L, L0), 1e-5f);
    EXPECT_LT(glm::distance(now.color, glm::clamp(e.fragment.total, 0.0f, 1.0f)), 1e-5f);
    // The light moved: L points from the point to where it is now, in eye space.
    s.lights[0].space = Space::World;
    s.lights[0].directional = false;
    s.lights[0].position = p->points[0] + glm::vec3(0.0f, 5.0f, 0.0f);
    now = lab::relight(*p, s);
    const glm::mat4 view = s.camera.view();
    const glm::vec3 want = glm::normalize(glm::vec3(view * glm::vec4(s.lights[0].position, 1.0f)) -
                                          glm::vec3(view * glm::vec4(p->points[0], 1.0f)));
    EXPECT_LT(glm::distance(now.lighting[0].lights[0].terms.L, want), 1e-5f);
    EXPECT_GT(glm::distance(want, L0), 0.1f); // it did move
}
