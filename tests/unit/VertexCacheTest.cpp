#include "llum/core/VertexCache.h"

#include "llum/core/Primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

using namespace llum;

namespace {

std::vector<std::array<std::uint32_t, 3>> triangles(const Mesh& m) {
    std::vector<std::array<std::uint32_t, 3>> t;
    for (std::size_t i = 0; i < m.indices.size(); i += 3)
        t.push_back({m.indices[i], m.indices[i + 1], m.indices[i + 2]});
    return t;
}

Mesh shuffledGrid(int n) {
    Mesh m = makeQuad(n);
    auto t = triangles(m);
    std::mt19937 rng(5);
    std::shuffle(t.begin(), t.end(), rng);
    m.indices.clear();
    for (const auto& tri : t)
        m.indices.insert(m.indices.end(), tri.begin(), tri.end());
    return m;
}

} // namespace

TEST(VertexCache, KeepsEveryTriangleAndItsCornerOrder) {
    Mesh m = shuffledGrid(40);
    auto before = triangles(m);
    optimizeTriangleOrder(m);
    auto after = triangles(m);
    ASSERT_EQ(after.size(), before.size());
    // Same triangles, each with its corners in the same order (winding and provoking vertex
    // kept): equal as sorted lists of corner triples.
    std::sort(before.begin(), before.end());
    std::sort(after.begin(), after.end());
    EXPECT_EQ(after, before);
}

TEST(VertexCache, LowersTheMissRatioOfAShuffledGrid) {
    Mesh m = shuffledGrid(60);
    const double before = averageCacheMissRatio(m);
    optimizeTriangleOrder(m);
    const double after = averageCacheMissRatio(m);
    EXPECT_GT(before, 2.0);
    EXPECT_LT(after, 0.9) << "Forsyth gets a grid to about 0.6-0.7";
}

TEST(VertexCache, TinyAndEmptyMeshesAreLeftAlone) {
    Mesh empty;
    optimizeTriangleOrder(empty);
    EXPECT_TRUE(empty.indices.empty());
    EXPECT_EQ(averageCacheMissRatio(empty), 0.0);
    Mesh one = makeQuad(1);
    one.indices.resize(3);
    const auto before = one.indices;
    optimizeTriangleOrder(one);
    EXPECT_EQ(one.indices, before);
}
