// The facts exact culling rests on (llum/core/SurfaceFacts.h), on meshes built by hand.
#include "llum/core/SurfaceFacts.h"
#include "llum/core/Primitives.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <utility>

using namespace llum;

namespace {

// A tetrahedron with counter-clockwise faces seen from outside.
Mesh tetrahedron(glm::vec3 offset = glm::vec3(0)) {
    Mesh m;
    m.positions = {glm::vec3(0, 0, 0) + offset, glm::vec3(1, 0, 0) + offset,
                   glm::vec3(0, 1, 0) + offset, glm::vec3(0, 0, 1) + offset};
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    return m;
}

void flip(Mesh& m, std::size_t triangle) {
    std::swap(m.indices[3 * triangle], m.indices[3 * triangle + 1]);
}

TEST(SurfaceFacts, AClosedOutwardTetrahedron) {
    const SurfaceFacts f = surfaceFacts(tetrahedron());
    EXPECT_TRUE(f.closed);
    EXPECT_TRUE(f.oriented);
    EXPECT_TRUE(f.outward);
    EXPECT_TRUE(f.backFacesHiddenFromOutside());
    for (const glm::vec3& p : tetrahedron().positions)
        EXPECT_LE(glm::length(p - f.center), f.radius);
}

TEST(SurfaceFacts, InsideOutIsClosedAndOrientedButNotOutward) {
    Mesh m = tetrahedron();
    for (std::size_t t = 0; t < 4; ++t)
        flip(m, t);
    const SurfaceFacts f = surfaceFacts(m);
    EXPECT_TRUE(f.closed);
    EXPECT_TRUE(f.oriented);
    EXPECT_FALSE(f.outward);
}

TEST(SurfaceFacts, OneFlippedFaceIsNotOriented) {
    Mesh m = tetrahedron();
    flip(m, 2);
    const SurfaceFacts f = surfaceFacts(m);
    EXPECT_TRUE(f.closed);
    EXPECT_FALSE(f.oriented);
    EXPECT_FALSE(f.backFacesHiddenFromOutside());
}

TEST(SurfaceFacts, AMissingFaceIsOpen) {
    Mesh m = tetrahedron();
    m.indices.resize(9);
    const SurfaceFacts f = surfaceFacts(m);
    EXPECT_FALSE(f.closed);
    EXPECT_FALSE(f.backFacesHiddenFromOutside());
    EXPECT_FALSE(surfaceFacts(makeQuad(3)).closed);
}

TEST(SurfaceFacts, AnEdgeOfThreeFacesIsNotClosed) {
    Mesh m = tetrahedron();
    m.positions.push_back({-1, -1, -1});
    // A fin on edge 0-1, both sides: four faces meet there.
    m.indices.insert(m.indices.end(), {0, 1, 4, 1, 0, 4});
    EXPECT_FALSE(surfaceFacts(m).closed);
}

TEST(SurfaceFacts, SplitVerticesAreWeldedByPosition) {
    // The cube's 24 vertices (4 per face): closed once welded.
    EXPECT_TRUE(surfaceFacts(makeCube()).outward);
    // A triangle soup of the tetrahedron.
    const Mesh t = tetrahedron();
    Mesh soup;
    for (std::uint32_t i : t.indices) {
        soup.indices.push_back(std::uint32_t(soup.positions.size()));
        soup.positions.push_back(t.positions[i]);
    }
    EXPECT_TRUE(surfaceFacts(soup).outward);
}

TEST(SurfaceFacts, EveryComponentMustBeOutward) {
    Mesh m = tetrahedron();
    Mesh small = tetrahedron(glm::vec3(5, 0, 0));
    for (std::size_t t = 0; t < 4; ++t)
        flip(small, t);
    m.append(small);
    // Seen from outside, the small inside-out one shows its back faces, though the total
    // volume of the two is positive.
    const SurfaceFacts f = surfaceFacts(m);
    EXPECT_TRUE(f.oriented);
    EXPECT_FALSE(f.outward);
    Mesh two = tetrahedron();
    two.append(tetrahedron(glm::vec3(5, 0, 0)));
    EXPECT_TRUE(surfaceFacts(two).outward);
}

TEST(SurfaceFacts, AFlatTwoLayerSheetEnclosesNothing) {
    // One triangle, both windings: every edge twice, once each way, and no volume (its two
    // layers tie in depth, so culling one would change the picture).
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2, 1, 0, 2};
    const SurfaceFacts f = surfaceFacts(m);
    EXPECT_TRUE(f.closed);
    EXPECT_TRUE(f.oriented);
    EXPECT_FALSE(f.outward);
    // The quad and its flipped copy: the diagonal is shared by four triangles.
    Mesh q = makeQuad(1);
    Mesh back = q;
    for (std::size_t t = 0; t < back.triangleCount(); ++t)
        flip(back, t);
    q.append(back);
    EXPECT_FALSE(surfaceFacts(q).backFacesHiddenFromOutside());
}

TEST(SurfaceFacts, DegenerateTrianglesAreLeftOut) {
    Mesh m = tetrahedron();
    m.indices.insert(m.indices.end(), {0, 0, 1}); // covers no pixel
    EXPECT_TRUE(surfaceFacts(m).outward);
    EXPECT_FALSE(surfaceFacts(Mesh{}).closed);
}

} // namespace
