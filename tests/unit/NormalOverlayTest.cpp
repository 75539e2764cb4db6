// The viewer's normals overlay: each object's lines at its own length (half its mean edge, at
// most 5% of its diagonal, times TG's scale), not one length for the whole scene, so the
// demo's teapot is no hedgehog for the floor it stands on.
#include "llum/core/Primitives.h"
#include "llum/core/Scene.h"
#include "llum/scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace llum;

TEST(NormalOverlay, ARightTrianglesLengthByHand) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2};
    const MeshExtent e = meshExtent(m);
    // Edges 1, sqrt 2, 1: mean (2 + sqrt 2) / 3 = 1.138071; box 1 x 1 x 0: diagonal sqrt 2.
    EXPECT_NEAR(e.meanEdge, (2.0 + std::sqrt(2.0)) / 3.0, 1e-6);
    EXPECT_NEAR(e.diagonal, std::sqrt(2.0), 1e-6);
    // 5% of the diagonal, 0.0707107, is shorter than half the mean edge, 0.569036; TG scales
    // by 2 (det 8, cube root 2).
    EXPECT_NEAR(normalOverlayLength(e, glm::mat4(1.0f)), 0.0707107, 1e-6);
    EXPECT_NEAR(normalOverlayLength(e, glm::scale(glm::mat4(1.0f), glm::vec3(2.0f))), 0.1414214,
                1e-6);
    // A fine mesh: half its mean edge. Four triangles of edge 0.01 across a 1-wide box.
    Mesh fine;
    fine.positions = {{0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}, {1, 1, 0}};
    fine.indices = {0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
    // 8 triangles of edges 0.01, 0.01, 0.0141421: mean 0.0113807, half 0.00569036; 5% of
    // the diagonal sqrt 2 is 0.0707.
    EXPECT_NEAR(normalOverlayLength(meshExtent(fine), glm::mat4(1.0f)), 0.00569036, 1e-7);
    // A mirroring TG scales the same (|det|); a mesh with no edge gets 0.05.
    EXPECT_NEAR(normalOverlayLength(e, glm::scale(glm::mat4(1.0f), glm::vec3(-2.0f, 2.0f, 2.0f))),
                0.1414214, 1e-6);
    EXPECT_FLOAT_EQ(normalOverlayLength(MeshExtent{}, glm::mat4(1.0f)), 0.05f);
}

TEST(NormalOverlay, TheDemosTeapotHasItsOwnLengthNotTheFloors) {
    const Scene s = defaultScene();
    ASSERT_EQ(s.objects.size(), 2u);
    const Object& floor = s.objects[0];
    const Object& teapot = s.objects[1];
    ASSERT_TRUE(teapot.spec.primitive && *teapot.spec.primitive == Primitive::Teapot);
    // The teapot's mean edge in world units, worked out here from its world positions (its
    // TG scales uniformly), against the function's.
    double sum = 0.0;
    std::size_t n = 0;
    auto world = [&](std::uint32_t v) {
        return glm::dvec3(teapot.transform * glm::vec4(teapot.mesh.positions[v], 1.0f));
    };
    for (std::size_t t = 0; t + 2 < teapot.mesh.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            sum += glm::length(world(teapot.mesh.indices[t + std::size_t(k)]) -
                               world(teapot.mesh.indices[t + std::size_t((k + 1) % 3)]));
            ++n;
        }
    const double halfEdge = 0.5 * sum / double(n);
    const float own = normalOverlayLength(meshExtent(teapot.mesh), teapot.transform);
    EXPECT_NEAR(own, halfEdge, 1e-4 * halfEdge);
    // The scene-wide length it had (1.5% of the whole scene's box, the floor's) was longer
    // than the teapot's triangles' edges: each vertex's line reached its neighbours'.
    EXPECT_GT(sceneScale(s), 2.0 * halfEdge);
    EXPECT_LT(own, 0.5f * sceneScale(s));
    EXPECT_GT(normalOverlayLength(meshExtent(floor.mesh), floor.transform), own);
}
