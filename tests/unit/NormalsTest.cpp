#include "llum/core/Normals.h"

#include "llum/core/Primitives.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <tuple>

using llum::FALLBACK_NORMAL;
using llum::Mesh;
using llum::Weighting;

namespace {

constexpr float EPS = 1e-6f;

void expectNear(const glm::vec3& actual, const glm::vec3& expected, float eps = EPS) {
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}

Mesh meshOf(std::vector<glm::vec3> positions, std::vector<std::uint32_t> indices) {
    Mesh m;
    m.positions = std::move(positions);
    m.indices = std::move(indices);
    return m;
}

constexpr Weighting ALL_WEIGHTINGS[] = {Weighting::Uniform, Weighting::Area, Weighting::Angle};

} // namespace

// ---- faceNormal ----------------------------------------------------------------------------

TEST(FaceNormal, CounterClockwiseInXYFacesPlusZ) {
    expectNear(llum::faceNormal({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), {0, 0, 1});
    expectNear(llum::faceNormal({0, 0, 0}, {0, 1, 0}, {1, 0, 0}), {0, 0, -1});
}

TEST(FaceNormal, TiltedTriangleIsUnitAndPerpendicular) {
    // The plane x + y + z = 1 cut by the axes, counter-clockwise seen from (1,1,1).
    const float k = 1.0f / std::sqrt(3.0f);
    expectNear(llum::faceNormal({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), {k, k, k});
    // Scaled and translated: the same direction.
    expectNear(llum::faceNormal({5, 2, 2}, {2, 5, 2}, {2, 2, 5}), {k, k, k});
}

TEST(FaceNormal, DegenerateTrianglesGiveZero) {
    const glm::vec3 zero(0.0f);
    EXPECT_EQ(llum::faceNormal({1, 2, 3}, {1, 2, 3}, {1, 2, 3}), zero);     // zero area
    EXPECT_EQ(llum::faceNormal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), zero);     // collinear
    EXPECT_EQ(llum::faceNormal({0, 0, 0}, {0, 0, 0}, {0, 1, 0}), zero);     // repeated vertex
    EXPECT_EQ(llum::faceNormal({0, 0, 0}, {1, 0, 0}, {3, 1e-9f, 0}), zero); // sliver
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(llum::faceNormal({0, 0, 0}, {1, 0, nan}, {0, 1, 0}), zero);
}

TEST(FaceNormal, FaceNormalsOfAMeshMatchEachTriangle) {
    const Mesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 0}},
                          {0, 1, 2, 0, 3, 1, 0, 1, 4});
    const auto n = llum::faceNormals(m);
    ASSERT_EQ(n.size(), 3u);
    expectNear(n[0], {0, 0, 1});
    expectNear(n[1], {0, 1, 0}); // (0,0,1) x (1,0,0) = (0,1,0)
    EXPECT_EQ(n[2], glm::vec3(0.0f));
}

// ---- vertex normals --------------------------------------------------------------------------

// makeCube's +X, +Y and +Z faces meet at (1,1,1). Each face's diagonal runs from its corner
// (-1,-1) to its corner (1,1) in its own (u, v) axes: only on +Z does that diagonal end at
// (1,1,1), so two +Z triangles touch the corner, one +X and one +Y. The corner angle is 90
// degrees on +X and +Y, and 45 + 45 on +Z.
TEST(VertexNormals, CubeCornerUniformCountsTrianglesNotFaces) {
    Mesh cube = llum::makeCube();
    llum::computeVertexNormals(cube, Weighting::Uniform);
    const glm::vec3 expected = glm::vec3(1, 1, 2) / std::sqrt(6.0f);
    int corners = 0;
    for (std::size_t v = 0; v < cube.vertexCount(); ++v) {
        if (cube.positions[v] == glm::vec3(1, 1, 1)) {
            expectNear(cube.normals[v], expected);
            ++corners;
        }
    }
    EXPECT_EQ(corners, 3); // one vertex per face, welded
}

TEST(VertexNormals, CubeCornerAreaWeightsTwoTrianglesOfAreaTwo) {
    Mesh cube = llum::makeCube();
    llum::computeVertexNormals(cube, Weighting::Area);
    // +X: 2, +Y: 2, +Z: 2 + 2: the same direction as the uniform sum here.
    const glm::vec3 expected = glm::vec3(2, 2, 4) / std::sqrt(24.0f);
    for (std::size_t v = 0; v < cube.vertexCount(); ++v)
        if (cube.positions[v] == glm::vec3(1, 1, 1))
            expectNear(cube.normals[v], expected);
}

TEST(VertexNormals, CubeCornerAngleIsSymmetric) {
    Mesh cube = llum::makeCube();
    llum::computeVertexNormals(cube, Weighting::Angle);
    const float k = 1.0f / std::sqrt(3.0f);
    for (std::size_t v = 0; v < cube.vertexCount(); ++v) {
        const glm::vec3 p = cube.positions[v];
        expectNear(cube.normals[v], p * k); // every corner, by symmetry
    }
}

// At the origin: a large triangle facing +Z (area 50, corner angle 90 degrees) and a small
// one facing +Y (area 1/2, corner angle 45 degrees).
TEST(VertexNormals, WeightingsDifferAsComputedByHand) {
    const Mesh base =
        meshOf({{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {1, 0, 1}, {1, 0, 0}}, {0, 1, 2, 0, 3, 4});
    Mesh m = base;
    llum::computeVertexNormals(m, Weighting::Uniform);
    expectNear(m.normals[0], glm::vec3(0, 1, 1) / std::sqrt(2.0f));
    m = base;
    llum::computeVertexNormals(m, Weighting::Area);
    expectNear(m.normals[0], glm::vec3(0, 0.5f, 50) / std::sqrt(0.25f + 2500.0f));
    m = base;
    llum::computeVertexNormals(m, Weighting::Angle);
    expectNear(m.normals[0], glm::vec3(0, 1, 2) / std::sqrt(5.0f)); // pi/4 and pi/2
    // Vertices on one face only get that face's normal.
    expectNear(m.normals[2], {0, 0, 1});
    expectNear(m.normals[3], {0, 1, 0});
}

TEST(VertexNormals, DegenerateTrianglesContributeNothing) {
    // Triangle 0 faces +Z; the others through vertex 0 are degenerate.
    const Mesh base = meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {0, 0, 0}},
                             {0, 1, 2,   // real
                              0, 1, 3,   // collinear
                              0, 0, 2,   // repeated vertex
                              0, 4, 4}); // zero area (4 is at 0's position)
    for (Weighting w : ALL_WEIGHTINGS) {
        Mesh m = base;
        llum::computeVertexNormals(m, w);
        ASSERT_EQ(m.normals.size(), 5u);
        expectNear(m.normals[0], {0, 0, 1});
        expectNear(m.normals[4], {0, 0, 1});      // welded with vertex 0
        EXPECT_EQ(m.normals[3], FALLBACK_NORMAL); // only on a degenerate triangle
    }
}

TEST(VertexNormals, IsolatedVertexGetsTheFallback) {
    Mesh m = meshOf({{0, 0, 0}, {0, 1, 0}, {0, 0, 1}, {5, 5, 5}}, {0, 1, 2});
    llum::computeVertexNormals(m, Weighting::Uniform);
    expectNear(m.normals[0], {1, 0, 0});
    EXPECT_EQ(m.normals[3], FALLBACK_NORMAL);
}

TEST(VertexNormals, OppositeFacesCancelToTheFallbackNotNaN) {
    // The same triangle twice, once each way round: the sums cancel exactly.
    Mesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0, 2, 1});
    for (Weighting w : ALL_WEIGHTINGS) {
        llum::computeVertexNormals(m, w);
        for (const glm::vec3& n : m.normals)
            EXPECT_EQ(n, FALLBACK_NORMAL);
    }
}

// ---- welding ---------------------------------------------------------------------------------

// Two triangles with their own vertices: 0 (0,0,0) 1 (1,0,0) 2 (0,1,0) facing +Z, and
// 3 (1,0,0) 4 (-0,0,-0) 5 (0,0,1) facing +Y. They share the edge (0,0,0)-(1,0,0).
Mesh twoTriangles() {
    return meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {-0.0f, 0, -0.0f}, {0, 0, 1}},
                  {0, 1, 2, 3, 4, 5});
}

TEST(Weld, ExactPositionsShareAnId) {
    std::uint32_t count = 0;
    const auto ids = llum::weldIds(twoTriangles(), count);
    EXPECT_EQ(count, 4u);
    EXPECT_EQ(ids, (std::vector<std::uint32_t>{0, 1, 2, 1, 0, 3})); // -0 welds with +0
}

TEST(Weld, DuplicatedPositionsShareOneNormal) {
    Mesh m = twoTriangles();
    llum::computeVertexNormals(m, Weighting::Uniform);
    const glm::vec3 shared = glm::vec3(0, 1, 1) / std::sqrt(2.0f);
    for (int v : {0, 1, 3, 4})
        expectNear(m.normals[v], shared);
    expectNear(m.normals[2], {0, 0, 1});
    expectNear(m.normals[5], {0, 1, 0});
}

TEST(Weld, NearlyEqualPositionsDoNotWeld) {
    Mesh m = twoTriangles();
    m.positions[3].x = std::nextafter(1.0f, 2.0f);
    std::uint32_t count = 0;
    const auto ids = llum::weldIds(m, count);
    EXPECT_EQ(count, 5u);
    EXPECT_NE(ids[1], ids[3]);
}

TEST(Weld, PositionIdsOfOnePositionAreMerged) {
    Mesh m = twoTriangles();
    m.positionIds = {0, 1, 2, 3, 4, 5}; // the source lists (0,0,0) and (1,0,0) twice
    std::uint32_t count = 0;
    EXPECT_EQ(llum::weldIds(m, count), (std::vector<std::uint32_t>{0, 1, 2, 1, 0, 3}));
    EXPECT_EQ(count, 4u);
    llum::computeVertexNormals(m, Weighting::Uniform);
    const glm::vec3 shared = glm::vec3(0, 1, 1) / std::sqrt(2.0f);
    for (int v : {0, 1, 3, 4})
        expectNear(m.normals[v], shared);
    expectNear(m.normals[2], {0, 0, 1});
    expectNear(m.normals[5], {0, 1, 0});
}

TEST(Weld, PositionIdsAreRespected) {
    Mesh m = twoTriangles();

    // Ids are renumbered densely in order of first appearance.
    m.positionIds = {10, 5, 10, 7, 5, 9};
    std::uint32_t count = 0;
    EXPECT_EQ(llum::weldIds(m, count), (std::vector<std::uint32_t>{0, 1, 0, 2, 1, 3}));
    EXPECT_EQ(count, 4u);
}

TEST(Weld, SparsePositionIdsWork) {
    Mesh m = twoTriangles();
    m.positionIds = {4000000000u, 7, 3000000000u, 7, 4000000000u, 1};
    std::uint32_t count = 0;
    EXPECT_EQ(llum::weldIds(m, count), (std::vector<std::uint32_t>{0, 1, 2, 1, 0, 3}));
    llum::computeVertexNormals(m, Weighting::Uniform);
    expectNear(m.normals[0], glm::vec3(0, 1, 1) / std::sqrt(2.0f));
    expectNear(m.normals[2], {0, 0, 1});
}

// Large enough to take the multi-threaded, bucketed paths.
TEST(Weld, LargeTriangleSoupWeldsLikeAMap) {
    const Mesh grid = llum::makeQuad(300);
    const Mesh soup = llum::expandFlat(grid); // 540000 vertices, 6 copies of most positions
    std::uint32_t count = 0;
    const auto ids = llum::weldIds(soup, count);
    ASSERT_EQ(ids.size(), soup.vertexCount());
    EXPECT_EQ(count, 301u * 301u);
    std::map<std::tuple<float, float, float>, std::uint32_t> seen;
    std::uint32_t next = 0;
    for (std::size_t v = 0; v < soup.vertexCount(); ++v) {
        const glm::vec3 p = soup.positions[v];
        auto [it, inserted] = seen.try_emplace({p.x, p.y, p.z}, next);
        next += inserted;
        ASSERT_EQ(ids[v], it->second) << "vertex " << v;
    }

    Mesh smooth = soup;
    llum::computeVertexNormals(smooth, Weighting::Angle);
    for (const glm::vec3& n : smooth.normals)
        ASSERT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(VertexNormals, FineSphereNormalsApproachThePosition) {
    // 20480 triangles run on one thread, 81920 on several: both must give the sphere's normal.
    for (int level : {5, 6}) {
        Mesh s = llum::makeIcosphere(level);
        for (Weighting w : ALL_WEIGHTINGS) {
            llum::computeVertexNormals(s, w);
            for (std::size_t v = 0; v < s.vertexCount(); ++v)
                ASSERT_GT(glm::dot(s.normals[v], s.positions[v]), 0.9999f)
                    << "level " << level << " vertex " << v;
        }
    }
}

TEST(VertexNormals, LargeSoupWeldsIntoTheSmoothSphere) {
    // Three vertices per triangle (245760 of them): the weld (multi-threaded here) must join
    // them back into the sphere, and the result must equal the indexed sphere's.
    Mesh indexed = llum::makeIcosphere(6);
    Mesh soup = llum::expandFlat(indexed);
    soup.normals.clear();
    llum::computeVertexNormals(indexed, Weighting::Uniform);
    llum::computeVertexNormals(soup, Weighting::Uniform);
    for (std::size_t c = 0; c < soup.vertexCount(); ++c) {
        const glm::vec3 expected = indexed.normals[indexed.indices[c]];
        ASSERT_NEAR(glm::dot(soup.normals[c], expected), 1.0f, 1e-5f) << "corner " << c;
    }
}

// ---- expandFlat ------------------------------------------------------------------------------

TEST(ExpandFlat, ThreeVerticesPerTriangleWithTheFaceNormal) {
    const Mesh cube = llum::makeCube();
    const Mesh flat = llum::expandFlat(cube);
    ASSERT_EQ(flat.vertexCount(), 36u);
    ASSERT_EQ(flat.triangleCount(), 12u);
    ASSERT_EQ(flat.normals.size(), 36u);
    ASSERT_EQ(flat.diffuse.size(), 36u);
    for (std::size_t f = 0; f < 12; ++f) {
        for (std::size_t k = 0; k < 3; ++k) {
            EXPECT_EQ(flat.indices[3 * f + k], 3 * f + k);
            EXPECT_EQ(flat.positions[3 * f + k], cube.positions[cube.indices[3 * f + k]]);
        }
        // A cube face's normal is its centroid's dominant axis.
        const glm::vec3 c =
            (flat.positions[3 * f] + flat.positions[3 * f + 1] + flat.positions[3 * f + 2]);
        glm::vec3 axis(0.0f);
        const int i = std::abs(c.x) > 2 ? 0 : (std::abs(c.y) > 2 ? 1 : 2);
        axis[i] = c[i] > 0 ? 1.0f : -1.0f;
        for (std::size_t k = 0; k < 3; ++k)
            expectNear(flat.normals[3 * f + k], axis);
    }
    EXPECT_NO_THROW(flat.validate("flat"));
}

TEST(ExpandFlat, DegenerateTriangleGetsTheFallback) {
    const Mesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0, 1, 2});
    const Mesh flat = llum::expandFlat(m);
    for (const glm::vec3& n : flat.normals)
        EXPECT_EQ(n, FALLBACK_NORMAL);
}
