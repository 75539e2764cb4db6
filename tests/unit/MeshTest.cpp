#include "llum/core/Mesh.h"

#include "llum/core/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using llum::Mesh;

namespace {

Mesh triangle() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2};
    return m;
}

// The ParseError's message, or "" when validate() accepts the mesh.
std::string validationError(const Mesh& m) {
    try {
        m.validate("test.obj");
    } catch (const llum::ParseError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(Mesh, ValidTriangleValidates) {
    EXPECT_EQ(validationError(triangle()), "");
}

TEST(Mesh, NaNCoordinateIsRejectedNamingTheVertex) {
    Mesh m = triangle();
    m.positions[1].y = std::numeric_limits<float>::quiet_NaN();
    const std::string error = validationError(m);
    EXPECT_NE(error.find("test.obj"), std::string::npos) << error;
    EXPECT_NE(error.find("vertex 2"), std::string::npos) << error;
}

TEST(Mesh, InfiniteCoordinateIsRejected) {
    Mesh m = triangle();
    m.positions[0].z = std::numeric_limits<float>::infinity();
    EXPECT_NE(validationError(m).find("vertex 1"), std::string::npos);
}

TEST(Mesh, OutOfRangeIndexIsRejectedNamingTheTriangle) {
    Mesh m = triangle();
    m.indices.insert(m.indices.end(), {0, 2, 3}); // vertex 4 of 3
    const std::string error = validationError(m);
    EXPECT_NE(error.find("triangle 2"), std::string::npos) << error;
    EXPECT_NE(error.find("vertex 4 of 3"), std::string::npos) << error;
}

TEST(Mesh, NoTrianglesIsRejected) {
    Mesh m = triangle();
    m.indices.clear();
    EXPECT_NE(validationError(m).find("no triangles"), std::string::npos);
}

TEST(Mesh, IndexCountNotAMultipleOfThreeIsRejected) {
    Mesh m = triangle();
    m.indices.push_back(0);
    EXPECT_NE(validationError(m).find("multiple of 3"), std::string::npos);
}

TEST(Mesh, AttributeSizeMismatchIsRejected) {
    Mesh m = triangle();
    m.normals = {{0, 0, 1}, {0, 0, 1}}; // 2 for 3 vertices
    EXPECT_NE(validationError(m).find("differ in size"), std::string::npos);
    m.normals.clear();
    m.positionIds = {0, 1};
    EXPECT_NE(validationError(m).find("differ in size"), std::string::npos);
}

TEST(Mesh, SetMaterialFillsEveryVertex) {
    Mesh m = triangle();
    llum::Material mat;
    mat.diffuse = {0.1f, 0.2f, 0.3f};
    mat.shininess = 7.0f;
    m.setMaterial(mat);
    ASSERT_EQ(m.diffuse.size(), 3u);
    ASSERT_EQ(m.shininess.size(), 3u);
    EXPECT_EQ(m.diffuse[2], glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(m.shininess[0], 7.0f);
    EXPECT_EQ(validationError(m), "");
}

TEST(Mesh, UniformMaterialIsFoundOnlyWhenEveryVertexHasTheSameBits) {
    Mesh m = triangle();
    llum::Material mat;
    mat.specular = {0.3f, 0.0f, 0.3f};
    mat.shininess = 12.0f;
    m.setMaterial(mat);
    ASSERT_TRUE(m.uniformMaterial().has_value());
    EXPECT_EQ(m.uniformMaterial()->specular, mat.specular);
    EXPECT_EQ(m.uniformMaterial()->shininess, 12.0f);
    m.shininess[2] = 13.0f; // one attribute of one vertex differs
    EXPECT_FALSE(m.uniformMaterial().has_value());
    m.shininess[2] = 12.0f;
    m.specular[1].y = -0.0f; // == 0.0f, but not the same bits
    EXPECT_FALSE(m.uniformMaterial().has_value());
    m.specular.pop_back(); // not ready to draw
    EXPECT_FALSE(m.uniformMaterial().has_value());
    EXPECT_FALSE(Mesh{}.uniformMaterial().has_value());
}

TEST(Mesh, AppendOffsetsIndicesAndCounts) {
    Mesh a = triangle();
    Mesh b = triangle();
    a.append(b);
    EXPECT_EQ(a.vertexCount(), 6u);
    EXPECT_EQ(a.triangleCount(), 2u);
    EXPECT_EQ(a.indices[3], 3u);
    EXPECT_EQ(a.indices[5], 5u);
    EXPECT_TRUE(a.positionIds.empty());
}

TEST(Mesh, AppendKeepsPositionIdsOnlyWhenBothSidesHaveThem) {
    Mesh a = triangle();
    a.positionIds = {0, 1, 1};
    Mesh b = triangle();
    b.positionIds = {0, 0, 1};
    a.append(b);
    ASSERT_EQ(a.positionIds.size(), 6u);
    // b's ids are offset past a's largest id (1), so the two never share a position.
    EXPECT_EQ(a.positionIds[3], 2u);
    EXPECT_EQ(a.positionIds[5], 3u);
    a.append(triangle()); // no ids on that side: ids become meaningless
    EXPECT_TRUE(a.positionIds.empty());
}
