// `explain` against the CPU renderer's own image, and its terms against its total.
#include "llum/soft/Explain.h"
#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"
#include "llum/soft/SoftRenderer.h"

#include <gtest/gtest.h>

using namespace llum;

namespace {

Scene litQuad(Shading shading) {
    Scene s;
    s.camera.eye = {0.3f, -0.4f, 2.5f};
    s.image.width = 64;
    s.image.height = 48;
    s.shading = shading;
    s.ambient = glm::vec3(0.2f, 0.25f, 0.3f);
    Light a, b;
    a.position = {0.4f, 0.2f, 0.7f};
    b.position = {-1.0f, 0.5f, -2.0f}; // behind the quad: no diffuse, no specular
    b.color = {0.5f, 0.6f, 0.7f};
    s.lights = {a, b};
    Object o;
    o.mesh = makeQuad(3);
    computeVertexNormals(o.mesh, Weighting::Uniform);
    Material m;
    m.ambient = {0.3f, 0.2f, 0.1f};
    m.diffuse = {0.6f, 0.4f, 0.2f};
    m.specular = glm::vec3(0.4f);
    m.shininess = 12.0f;
    o.mesh.setMaterial(m);
    s.objects.push_back(std::move(o));
    return s;
}

void expectVecNear(const glm::vec3& a, const glm::vec3& b, float tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

} // namespace

TEST(Explain, PhongTermsAddUpToTheColourTheRendererWrote) {
    const Scene s = litQuad(Shading::Phong);
    const Image img = SoftRenderer().render(s);
    for (auto [x, y] : {std::pair{32, 24}, std::pair{20, 30}, std::pair{45, 10}}) {
        const PixelExplanation e = explainPixel(s, x, y);
        ASSERT_TRUE(e.hit);
        EXPECT_EQ(e.rgba8, img.at(x, y));
        glm::vec3 sum = e.fragment.ambient;
        for (const LightExplanation& l : e.fragment.lights)
            sum += l.terms.diffuse + l.terms.specular;
        expectVecNear(sum, e.color, 1e-6f);
        expectVecNear(e.fragment.total, e.color, 1e-6f);
        EXPECT_NEAR(e.perspectiveWeights.x + e.perspectiveWeights.y + e.perspectiveWeights.z, 1,
                    1e-5f);
        ASSERT_EQ(e.fragment.lights.size(), 2u);
        EXPECT_NE(e.fragment.lights[1].diffuseZero.find("N.L"), std::string::npos);
        EXPECT_NE(e.fragment.lights[1].specularZero.find("back-facing"), std::string::npos);
        const std::string text = explanationText(e, s);
        EXPECT_NE(text.find("specular_1"), std::string::npos) << text;
        EXPECT_NE(text.find("renormalised"), std::string::npos) << text;
    }
}

TEST(Explain, GouraudIsTheWeightedSumOfTheVertexColoursAndFlatTheProvokingOne) {
    for (Shading sh : {Shading::Gouraud, Shading::Flat}) {
        const Scene s = litQuad(sh);
        const Image img = SoftRenderer().render(s);
        const PixelExplanation e = explainPixel(s, 27, 19);
        ASSERT_TRUE(e.hit);
        EXPECT_EQ(e.rgba8, img.at(27, 19));
        for (int k = 0; k < 3; ++k)
            expectVecNear(e.vertexLighting[k].total, e.vertexColors[k], 1e-6f);
        const glm::vec3 w = e.perspectiveWeights;
        const glm::vec3 expected =
            sh == Shading::Flat
                ? e.vertexColors[2]
                : w[0] * e.vertexColors[0] + w[1] * e.vertexColors[1] + w[2] * e.vertexColors[2];
        expectVecNear(e.color, expected, 1e-6f);
    }
}

TEST(Explain, ShininessZeroAndTheBackgroundAreExplained) {
    Scene s = litQuad(Shading::Phong);
    s.objects[0].mesh.setMaterial(Material{glm::vec3(0.1f), glm::vec3(0.5f), glm::vec3(1), 0});
    const PixelExplanation e = explainPixel(s, 32, 24);
    EXPECT_NE(e.fragment.lights[0].specularZero.find("n = 0"), std::string::npos);
    const PixelExplanation bg = explainPixel(s, 0, 0);
    EXPECT_FALSE(bg.hit);
    EXPECT_EQ(bg.rgba8, glm::u8vec4(0, 0, 0, 255));
    EXPECT_NE(explanationJson(e, s).find("\"specular_zero\""), std::string::npos);
}

TEST(Explain, FlatIsLitWithTheFaceNormalUnlessTheSceneAsksForTheProvokingVertexsOwn) {
    // The quad's vertex normals bent outwards (a bump), its faces' normal still +Z.
    Scene s = litQuad(Shading::Flat);
    Mesh& m = s.objects[0].mesh;
    for (std::size_t i = 0; i < m.vertexCount(); ++i)
        m.normals[i] =
            glm::normalize(glm::vec3(0.6f * m.positions[i].x, 0.6f * m.positions[i].y, 1));
    const glm::mat3 toEye = glm::mat3(s.camera.view()); // TG is the identity, view a rotation
    for (FlatNormal rule : {FlatNormal::Face, FlatNormal::Provoking}) {
        s.flatNormal = rule;
        const PixelExplanation e = explainPixel(s, 27, 19);
        ASSERT_TRUE(e.hit);
        EXPECT_EQ(e.rgba8, SoftRenderer().render(s).at(27, 19));
        const int k = e.provoking;
        const std::uint32_t v = m.indices[3 * std::size_t(e.triangle) + std::size_t(k)];
        EXPECT_EQ(e.vertices[std::size_t(k)], v); // the mesh's own index, not a faceted copy's
        const glm::vec3 expected =
            glm::normalize(toEye * (rule == FlatNormal::Face ? glm::vec3(0, 0, 1) : m.normals[v]));
        expectVecNear(e.vertexLighting[std::size_t(k)].normal, expected, 1e-5f);
        expectVecNear(e.color, e.vertexColors[std::size_t(k)], 1e-6f);
        const std::string text = explanationText(e, s);
        const std::string json = explanationJson(e, s);
        if (rule == FlatNormal::Face) {
            EXPECT_NE(text.find("lit with the triangle's face normal"), std::string::npos) << text;
            EXPECT_NE(json.find("\"flat_normal\": \"face\""), std::string::npos) << json;
        } else {
            EXPECT_NE(text.find("lit with that vertex's own normal"), std::string::npos) << text;
            EXPECT_NE(json.find("\"flat_normal\": \"provoking\""), std::string::npos) << json;
        }
    }
}
