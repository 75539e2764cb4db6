// llum's C++ lighting (the CPU twin of shaders/lighting.glsl) against values worked out by
// hand from SPEC §2.
#include "llum/core/Lighting.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace llum;

namespace {

constexpr float EPS = 1e-5f;
const float S = std::sqrt(0.5f); // cos 45°

Material material(float ka, float kd, float ks, float n) {
    Material m;
    m.ambient = glm::vec3(ka);
    m.diffuse = glm::vec3(kd);
    m.specular = glm::vec3(ks);
    m.shininess = n;
    return m;
}

EyeLight point(glm::vec3 p, glm::vec3 color = glm::vec3(1), glm::vec3 att = {1, 0, 0}) {
    return {glm::vec4(p, 1), color, att};
}

} // namespace

TEST(Lighting, HeadOnLightGivesAmbientPlusFullDiffusePlusFullSpecular) {
    // P on the view axis, light at the eye: N.L = 1, R = N, R.v = 1.
    const EyeLight l = point({0, 0, 0});
    const glm::vec3 I = shade({0, 0, -2}, {0, 0, 1}, material(0.2f, 0.5f, 0.4f, 8), glm::vec3(0.1f),
                              std::span(&l, 1), SpecularModel::Phong);
    EXPECT_NEAR(I.r, 0.1f * 0.2f + 0.5f + 0.4f, EPS);
}

TEST(Lighting, FortyFiveDegreeLight) {
    // L = (S, 0, S); N.L = S; R = 2 (N.L) N - L = (-S, 0, S); v = (0, 0, 1): R.v = S; S^2 = 0.5.
    const EyeLight l = point({1, 0, -1});
    const LightTerms t =
        lightTerms({0, 0, -2}, {0, 0, 1}, material(0, 0.5f, 0.4f, 2), l, SpecularModel::Phong);
    EXPECT_NEAR(t.NdotL, S, EPS);
    EXPECT_NEAR(t.R.x, -S, EPS);
    EXPECT_NEAR(t.R.z, S, EPS);
    EXPECT_NEAR(t.RdotV, S, EPS);
    EXPECT_NEAR(t.diffuse.g, 0.5f * S, EPS);
    EXPECT_NEAR(t.specular.g, 0.4f * 0.5f, EPS);
}

TEST(Lighting, BlinnUsesTheHalfVector) {
    // H = normalize(L + v) is 22.5° from N: N.H = cos 22.5°, squared = (1 + cos 45°) / 2.
    const EyeLight l = point({1, 0, -1});
    const LightTerms t =
        lightTerms({0, 0, -2}, {0, 0, 1}, material(0, 0.5f, 0.4f, 2), l, SpecularModel::Blinn);
    EXPECT_NEAR(t.RdotV, std::cos(glm::radians(22.5f)), EPS);
    EXPECT_NEAR(t.specular.g, 0.4f * (1 + S) / 2, EPS);
}

TEST(Lighting, AttenuationScalesDiffuseAndSpecularNotAmbient) {
    // d = sqrt(2); attenuation 1 / (1 + 1 d + 0.5 d^2) = 1 / (2 + sqrt 2).
    const EyeLight l = point({1, 0, -1}, glm::vec3(1), {1, 1, 0.5f});
    const Material m = material(0.3f, 0.5f, 0.4f, 2);
    const float att = 1.0f / (2.0f + std::sqrt(2.0f));
    const LightTerms t = lightTerms({0, 0, -2}, {0, 0, 1}, m, l, SpecularModel::Phong);
    EXPECT_NEAR(t.attenuation, att, EPS);
    EXPECT_NEAR(t.diffuse.r, att * 0.5f * S, EPS);
    EXPECT_NEAR(t.specular.r, att * 0.4f * 0.5f, EPS);
    const glm::vec3 I =
        shade({0, 0, -2}, {0, 0, 1}, m, glm::vec3(0.5f), std::span(&l, 1), SpecularModel::Phong);
    EXPECT_NEAR(I.r, 0.5f * 0.3f + att * (0.5f * S + 0.2f), EPS);
}

TEST(Lighting, LightBehindTheSurfaceGivesNoDiffuseAndNoSpecular) {
    // A grazing light just behind the plane: N.L < 0 but R.v > 0 for this P.
    const EyeLight l = point({5, 0, -2.3f});
    const glm::vec3 P{1, 0, -2};
    const LightTerms t = lightTerms(P, {0, 0, 1}, material(0, 0.5f, 1, 1), l, SpecularModel::Phong);
    EXPECT_LT(t.NdotL, 0);
    EXPECT_GT(t.RdotV, 0.1f);
    EXPECT_EQ(t.diffuse, glm::vec3(0));
    EXPECT_EQ(t.specular, glm::vec3(0));
}

TEST(Lighting, ShininessZeroDisablesSpecular) {
    const EyeLight l = point({0, 0, 0});
    const LightTerms t =
        lightTerms({0, 0, -2}, {0, 0, 1}, material(0, 0.5f, 1, 0), l, SpecularModel::Phong);
    EXPECT_EQ(t.specular, glm::vec3(0)); // not pow(x, 0) = 1
    EXPECT_NEAR(t.diffuse.r, 0.5f, EPS);
}

TEST(Lighting, AmbientIsAddedOnceWithTwoLights) {
    const EyeLight ls[2] = {point({0, 0, 0}, glm::vec3(0.5f)), point({0, 0, 0}, glm::vec3(0.25f))};
    const glm::vec3 I = shade({0, 0, -2}, {0, 0, 1}, material(1, 0.4f, 0, 8), glm::vec3(0.2f),
                              std::span(ls, 2), SpecularModel::Phong);
    EXPECT_NEAR(I.r, 0.2f + 0.4f * 0.75f, EPS);
}

TEST(Lighting, DirectionalLightIsNotAttenuated) {
    const EyeLight l{glm::vec4(0, 0, 1, 0), glm::vec3(1), glm::vec3(1, 1, 1)};
    const LightTerms t =
        lightTerms({3, 2, -9}, {0, 0, 1}, material(0, 0.5f, 0, 8), l, SpecularModel::Phong);
    EXPECT_NEAR(t.NdotL, 1, EPS);
    EXPECT_NEAR(t.diffuse.r, 0.5f, EPS);
}

TEST(Lighting, WorldLightsAreTransformedByViewEyeLightsAreNot) {
    Scene s;
    Light world;
    world.position = {0, 0, 1};
    Light eye = world;
    eye.space = Space::Eye;
    Light dir;
    dir.directional = true;
    dir.direction = {2, 0, 0};
    s.lights = {world, eye, dir};
    // Eye at (3,0,0) looking at the origin: world +X is SCO +Z, world +Z is SCO -X.
    const glm::mat4 view = glm::lookAt(glm::vec3(3, 0, 0), glm::vec3(0), glm::vec3(0, 1, 0));
    const std::vector<EyeLight> e = eyeLights(s, view);
    ASSERT_EQ(e.size(), 3u);
    EXPECT_NEAR(e[0].position.x, -1, EPS);
    EXPECT_NEAR(e[0].position.z, -3, EPS);
    EXPECT_EQ(e[0].position.w, 1);
    EXPECT_EQ(glm::vec3(e[1].position), glm::vec3(0, 0, 1));
    EXPECT_NEAR(e[2].position.z, 1, EPS); // normalised, towards the light
    EXPECT_NEAR(e[2].position.x, 0, EPS);
    EXPECT_EQ(e[2].position.w, 0);
}
