#include "llum/core/Primitives.h"

#include "llum/core/Error.h"
#include "llum/core/Normals.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

using llum::Mesh;
using llum::Weighting;

namespace {

constexpr double PI = std::numbers::pi;

// Six times the signed volume, summed as tetrahedra from the origin: positive when the
// triangles of a closed mesh face outwards.
double signedVolume(const Mesh& m) {
    double sum = 0.0;
    for (std::size_t f = 0; f < m.triangleCount(); ++f) {
        const glm::dvec3 a(m.positions[m.indices[3 * f]]);
        const glm::dvec3 b(m.positions[m.indices[3 * f + 1]]);
        const glm::dvec3 c(m.positions[m.indices[3 * f + 2]]);
        sum += glm::dot(a, glm::cross(b, c));
    }
    return sum / 6.0;
}

// Sum over faces of dot(face normal, centroid).
double outwardness(const Mesh& m) {
    const auto normals = llum::faceNormals(m);
    double sum = 0.0;
    for (std::size_t f = 0; f < m.triangleCount(); ++f) {
        const glm::vec3 c = (m.positions[m.indices[3 * f]] + m.positions[m.indices[3 * f + 1]] +
                             m.positions[m.indices[3 * f + 2]]) /
                            3.0f;
        sum += glm::dot(normals[f], c);
    }
    return sum;
}

void expectReady(const Mesh& m, const std::string& what) {
    SCOPED_TRACE(what);
    EXPECT_TRUE(m.normals.empty()); // the scene computes them as it asks
    ASSERT_EQ(m.diffuse.size(), m.vertexCount());
    const llum::Material d = llum::Material::defaults();
    EXPECT_EQ(m.ambient.front(), d.ambient);
    EXPECT_EQ(m.diffuse.back(), d.diffuse);
    EXPECT_EQ(m.specular.front(), d.specular);
    EXPECT_EQ(m.shininess.back(), d.shininess);
    EXPECT_NO_THROW(m.validate(what));
}

void expectUnitNormals(const Mesh& source, const std::string& what) {
    for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle}) {
        SCOPED_TRACE(what + " weighting " + std::to_string(static_cast<int>(w)));
        Mesh m = source;
        llum::computeVertexNormals(m, w);
        ASSERT_EQ(m.normals.size(), m.vertexCount());
        for (const glm::vec3& n : m.normals) {
            ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
            ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
        }
    }
}

void expectRejected(const std::function<void()>& make, const std::string& word) {
    try {
        make();
        ADD_FAILURE() << "no ParseError; expected one naming " << word;
    } catch (const llum::ParseError& e) {
        EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
}

} // namespace

// ---- quad ----------------------------------------------------------------------------------

TEST(Quad, CountsFollowTheSubdivisions) {
    for (int n : {1, 2, 3, 10}) {
        const Mesh q = llum::makeQuad(n);
        EXPECT_EQ(q.vertexCount(), std::size_t(n + 1) * (n + 1));
        EXPECT_EQ(q.triangleCount(), std::size_t(2 * n * n));
        expectReady(q, "quad");
    }
}

TEST(Quad, CoversTheSquareFacingPlusZ) {
    const Mesh q = llum::makeQuad(4);
    glm::vec3 lo(10.0f), hi(-10.0f);
    for (const glm::vec3& p : q.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        EXPECT_EQ(p.z, 0.0f);
    }
    EXPECT_EQ(lo, glm::vec3(-1, -1, 0));
    EXPECT_EQ(hi, glm::vec3(1, 1, 0));
    for (const glm::vec3& n : llum::faceNormals(q))
        EXPECT_EQ(n, glm::vec3(0, 0, 1)); // counter-clockwise seen from +Z
    expectUnitNormals(q, "quad");
}

TEST(Quad, RejectsOutOfRangeSubdivisions) {
    expectRejected([] { llum::makeQuad(0); }, "subdivisions");
    expectRejected([] { llum::makeQuad(-3); }, "subdivisions");
    expectRejected([] { llum::makeQuad(4097); }, "subdivisions");
}

// ---- cube ----------------------------------------------------------------------------------

TEST(Cube, TwentyFourVerticesTwelveTrianglesOutward) {
    const Mesh c = llum::makeCube();
    EXPECT_EQ(c.vertexCount(), 24u);
    EXPECT_EQ(c.triangleCount(), 12u);
    expectReady(c, "cube");
    for (const glm::vec3& p : c.positions)
        EXPECT_EQ(glm::abs(p), glm::vec3(1.0f));
    EXPECT_DOUBLE_EQ(signedVolume(c), 8.0);
    // Every face normal points along its centroid: 12 faces, dot 1 each.
    EXPECT_NEAR(outwardness(c), 12.0, 1e-5);
    std::uint32_t count = 0;
    llum::weldIds(c, count);
    EXPECT_EQ(count, 8u);
    expectUnitNormals(c, "cube");
}

// ---- sphere --------------------------------------------------------------------------------

TEST(Sphere, CountsOnTheUnitSphere) {
    const Mesh s = llum::makeSphere(8, 4);
    EXPECT_EQ(s.vertexCount(), 5u * 9u);      // (stacks + 1) x (slices + 1)
    EXPECT_EQ(s.triangleCount(), 2u * 8 * 3); // one triangle per pole cell
    for (const glm::vec3& p : s.positions)
        EXPECT_NEAR(glm::length(p), 1.0f, 1e-6f);
    std::uint32_t count = 0;
    llum::weldIds(s, count);
    EXPECT_EQ(count, 2u + 8 * 3); // two poles and 3 rings of 8
    expectReady(s, "sphere");
}

TEST(Sphere, OutwardAndCloseToTheBallsVolume) {
    const Mesh s = llum::makeSphere(64, 32);
    const double v = signedVolume(s);
    EXPECT_GT(v, 0.0);
    EXPECT_NEAR(v, 4.0 / 3.0 * PI, 0.02 * 4.0 / 3.0 * PI);
    EXPECT_GT(outwardness(s), 0.0);
    for (const glm::vec3& n : llum::faceNormals(s))
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f); // no degenerate triangle at the poles
    expectUnitNormals(s, "sphere");
}

TEST(Sphere, SeamAndPolesAreSmooth) {
    Mesh s = llum::makeSphere(16, 8);
    llum::computeVertexNormals(s, Weighting::Uniform);
    const std::size_t cols = 17;
    for (std::size_t i = 0; i <= 8; ++i)
        EXPECT_EQ(s.normals[i * cols], s.normals[i * cols + 16]) << "stack " << i;
    for (std::size_t v = 0; v < s.vertexCount(); ++v)
        EXPECT_GT(glm::dot(s.normals[v], s.positions[v]), 0.99f) << "vertex " << v;
    // The poles point straight up and down.
    EXPECT_NEAR(s.normals.front().y, 1.0f, 1e-6f);
    EXPECT_NEAR(s.normals.back().y, -1.0f, 1e-6f);
}

TEST(Sphere, RejectsOutOfRangeArguments) {
    expectRejected([] { llum::makeSphere(2, 8); }, "slices");
    expectRejected([] { llum::makeSphere(8, 1); }, "stacks");
    expectRejected([] { llum::makeSphere(5000, 8); }, "slices");
}

// ---- icosphere -----------------------------------------------------------------------------

TEST(Icosphere, CountsPerLevel) {
    for (int level = 0; level <= 4; ++level) {
        const Mesh s = llum::makeIcosphere(level);
        const std::size_t p = std::size_t{1} << (2 * level); // 4^level
        EXPECT_EQ(s.triangleCount(), 20 * p) << "level " << level;
        EXPECT_EQ(s.vertexCount(), 10 * p + 2) << "level " << level; // Euler: V = F/2 + 2
        for (const glm::vec3& q : s.positions)
            EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
        expectReady(s, "icosphere");
    }
}

TEST(Icosphere, OutwardAndSmooth) {
    const Mesh s = llum::makeIcosphere(3);
    EXPECT_NEAR(signedVolume(s), 4.0 / 3.0 * PI, 0.03 * 4.0 / 3.0 * PI);
    // Every face of a convex solid around the origin faces away from it.
    const auto normals = llum::faceNormals(s);
    for (std::size_t f = 0; f < s.triangleCount(); ++f)
        EXPECT_GT(glm::dot(normals[f], s.positions[s.indices[3 * f]]), 0.9f);
    expectUnitNormals(s, "icosphere");
}

TEST(Icosphere, RejectsOutOfRangeLevels) {
    expectRejected([] { llum::makeIcosphere(-1); }, "subdivisions");
    expectRejected([] { llum::makeIcosphere(9); }, "subdivisions");
}

// ---- torus ---------------------------------------------------------------------------------

TEST(Torus, CountsVolumeAndOrientation) {
    const Mesh t = llum::makeTorus(0.7f, 0.3f, 48, 24);
    EXPECT_EQ(t.vertexCount(), 49u * 25u);
    EXPECT_EQ(t.triangleCount(), 2u * 48 * 24);
    expectReady(t, "torus");
    const double volume = 2.0 * PI * PI * 0.7 * 0.3 * 0.3; // Pappus: 2 pi R x pi r^2
    EXPECT_NEAR(signedVolume(t), volume, 0.02 * volume);
    std::uint32_t count = 0;
    llum::weldIds(t, count);
    EXPECT_EQ(count, 48u * 24u); // both seams close
    Mesh smooth = t;
    llum::computeVertexNormals(smooth, Weighting::Angle);
    for (std::size_t v = 0; v < t.vertexCount(); ++v) {
        // Outward from the tube's centre line, the circle of radius 0.7 in the XZ plane.
        const glm::vec3 p = t.positions[v];
        const glm::vec3 centre = 0.7f * glm::normalize(glm::vec3(p.x, 0.0f, p.z));
        EXPECT_GT(glm::dot(smooth.normals[v], glm::normalize(p - centre)), 0.99f);
    }
    expectUnitNormals(t, "torus");
}

TEST(Torus, RejectsOutOfRangeArguments) {
    expectRejected([] { llum::makeTorus(0.0f, 0.3f); }, "major");
    expectRejected([] { llum::makeTorus(0.5f, 0.5f); }, "minor");
    expectRejected([] { llum::makeTorus(0.7f, -0.1f); }, "minor");
    expectRejected([] { llum::makeTorus(0.7f, 0.3f, 2, 24); }, "rings");
    expectRejected([] { llum::makeTorus(0.7f, 0.3f, 48, 2); }, "sides");
}

// ---- teapot --------------------------------------------------------------------------------

TEST(Teapot, CountsAndBoundingBox) {
    const int t = 6;
    const Mesh m = llum::makeTeapot(t);
    EXPECT_EQ(m.vertexCount(), 32u * (t + 1) * (t + 1));
    EXPECT_EQ(m.triangleCount(), 32u * 2 * t * t);
    expectReady(m, "teapot");
    glm::vec3 lo(10.0f), hi(-10.0f);
    for (const glm::vec3& p : m.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    for (int k = 0; k < 3; ++k) {
        EXPECT_GE(lo[k], -1.0f);
        EXPECT_LE(hi[k], 1.0f);
        EXPECT_NEAR(lo[k] + hi[k], 0.0f, 1e-5f) << "centred on axis " << k;
    }
    // The widest extent is along X (handle to spout), scaled to exactly [-1, 1]. Y is up: the depth
    // (4.0 in the data) exceeds the height (3.15).
    EXPECT_NEAR(hi.x - lo.x, 2.0f, 1e-5f);
    EXPECT_NEAR((hi.y - lo.y) / (hi.z - lo.z), 3.15f / 4.0f, 1e-3f);
    EXPECT_LT(hi.z - lo.z, hi.x - lo.x);
    // The first point of the first lid patch is the top of the knob.
    EXPECT_EQ(m.positions[20 * (t + 1) * (t + 1)].y, hi.y);
}

// Share of the usable faces of patches [first, last] (one-based, as in the data set) for
// which `good` holds.
double shareOfFaces(const Mesh& m, int t, int first, int last,
                    const std::function<bool(glm::vec3 normal, glm::vec3 corner)>& good) {
    const std::size_t perPatch = 2 * t * t;
    const auto normals = llum::faceNormals(m);
    std::size_t yes = 0, usable = 0;
    for (std::size_t f = (first - 1) * perPatch; f < last * perPatch; ++f) {
        if (normals[f] == glm::vec3(0.0f))
            continue;
        ++usable;
        yes += good(normals[f], m.positions[m.indices[3 * f]]);
    }
    return static_cast<double>(yes) / static_cast<double>(usable);
}

TEST(Teapot, FacesPointOutwards) {
    const int t = 8;
    const Mesh m = llum::makeTeapot(t);
    EXPECT_GT(signedVolume(m), 0.0);
    // The body (patches 5-12) is a surface of revolution about a vertical axis, the mean of
    // its vertices: every face points away from that axis.
    glm::vec3 axis(0.0f);
    const std::size_t perPatchVertices = std::size_t(t + 1) * (t + 1);
    for (std::size_t v = 4 * perPatchVertices; v < 12 * perPatchVertices; ++v)
        axis += m.positions[v];
    axis /= 8.0f * perPatchVertices;
    auto awayFromAxis = [axis](glm::vec3 n, glm::vec3 p) {
        return n.x * (p.x - axis.x) + n.z * (p.z - axis.z) > 0.0f;
    };
    EXPECT_EQ(shareOfFaces(m, t, 5, 12, awayFromAxis), 1.0);
    EXPECT_GT(shareOfFaces(m, t, 21, 24, awayFromAxis), 0.9); // the knob
    // The lid (25-28) faces up, the bottom (29-32) down.
    EXPECT_GT(shareOfFaces(m, t, 25, 28, [](glm::vec3 n, glm::vec3) { return n.y > 0; }), 0.9);
    EXPECT_GT(shareOfFaces(m, t, 29, 32, [](glm::vec3 n, glm::vec3) { return n.y < 0; }), 0.9);
    expectUnitNormals(m, "teapot");
}

TEST(Teapot, PatchSeamsWeld) {
    Mesh m = llum::makeTeapot(4);
    std::uint32_t count = 0;
    llum::weldIds(m, count);
    // Each patch boundary is shared, so the weld removes far more than a few vertices.
    EXPECT_LT(count, m.vertexCount() * 3 / 4);
    llum::computeVertexNormals(m, Weighting::Uniform);
    // The top of the knob and the centre of the bottom are one welded point each, where
    // many patches meet: their normals are vertical.
    const glm::vec3 top = m.positions[20 * 25];
    const glm::vec3 bottom = m.positions[28 * 25];
    int atTop = 0, atBottom = 0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        if (m.positions[v] == top) {
            EXPECT_NEAR(m.normals[v].y, 1.0f, 1e-4f);
            ++atTop;
        }
        if (m.positions[v] == bottom) {
            EXPECT_NEAR(m.normals[v].y, -1.0f, 1e-4f);
            ++atBottom;
        }
    }
    EXPECT_EQ(atTop, 4 * 5); // a whole edge of each of the 4 knob patches
    EXPECT_EQ(atBottom, 4 * 5);
}

TEST(Teapot, RejectsOutOfRangeTessellation) {
    expectRejected([] { llum::makeTeapot(0); }, "tessellation");
    expectRejected([] { llum::makeTeapot(100000); }, "tessellation");
}

TEST(PrimitiveTable, NamesLimitsAndBuildersInOneTable) {
    using namespace llum;
    EXPECT_EQ(primitiveNames(), "quad, cube, sphere, icosphere, torus, teapot");
    for (const PrimitiveInfo& info : primitives()) {
        EXPECT_EQ(&primitiveInfo(info.primitive), &info);
        EXPECT_EQ(findPrimitive(info.name), info.primitive);
        for (const PrimitiveParameter& p : info.parameters) {
            EXPECT_LE(p.min, p.defaultValue) << info.name << " " << p.name;
            EXPECT_LE(p.defaultValue, p.max) << info.name << " " << p.name;
            EXPECT_LE(p.sliderMax, p.max) << info.name << " " << p.name;
            EXPECT_EQ(findParameter(info.primitive, p.name), &p);
        }
    }
    EXPECT_FALSE(findPrimitive("cone").has_value());
    EXPECT_EQ(findParameter(Primitive::Cube, "subdivisions"), nullptr);
    // The icosphere's levels default to 2; the rest to PrimitiveShape's defaults.
    EXPECT_EQ(findParameter(Primitive::Icosphere, "subdivisions")->defaultValue, 2);
    EXPECT_EQ(findParameter(Primitive::Quad, "subdivisions")->max, 1024);
    // The builders are the make* functions.
    PrimitiveShape shape;
    shape.slices = 7;
    shape.stacks = 3;
    EXPECT_EQ(makePrimitive(Primitive::Sphere, shape).positions, makeSphere(7, 3).positions);
    EXPECT_EQ(makePrimitive(Primitive::Cube, shape).indices, makeCube().indices);
}
