#include "llum/io/ObjExport.h"

#include "llum/core/Error.h"
#include "llum/core/Normals.h"
#include "llum/io/ModelImport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace llum;

namespace {

fs::path scratch() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(LLUM_TEST_OUT_DIR) / "ObjExportTest" / info->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

struct Counts {
    int v = 0, vn = 0, f = 0, comments = 0;
};

Counts countLines(const std::string& text) {
    Counts c;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("v ", 0) == 0)
            ++c.v;
        else if (line.rfind("vn ", 0) == 0)
            ++c.vn;
        else if (line.rfind("f ", 0) == 0)
            ++c.f;
        else if (line.rfind("#", 0) == 0)
            ++c.comments;
    }
    return c;
}

bool sameBits(const glm::vec3& a, const glm::vec3& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

Mesh triangle() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    m.indices = {0, 1, 2};
    m.setMaterial(Material::defaults());
    return m;
}

} // namespace

TEST(ObjExport, ExactTextOfATriangle) {
    Mesh m = triangle();
    m.positions[1] = {0.1f, -2.5f, 1e-7f};
    // Three positions, each its own `vn` (equal normals of different positions stay apart).
    EXPECT_EQ(objText(m), "# written by llum 0.1.0: 3 v, 3 vn, 1 f\n"
                          "v 0 0 0\n"
                          "v 0.100000001 -2.5 1.00000001e-07\n"
                          "v 0 1 0\n"
                          "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
                          "f 1//1 2//2 3//3\n");
}

TEST(ObjExport, WithoutNormalsFacesCarryPositionsOnly) {
    Mesh m = triangle();
    m.normals.clear();
    EXPECT_EQ(objText(m), "# written by llum 0.1.0: 3 v, 0 vn, 1 f\n"
                          "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
}

TEST(ObjExport, SmoothedCubeHasOneVnPerWeldedVertex) {
    // The cube of two materials: 14 vertices on 8 positions.
    Mesh m = importModel(fs::path(LLUM_TEST_DATA_DIR) / "cube.obj").mesh;
    ASSERT_EQ(m.vertexCount(), 14u);
    computeVertexNormals(m, Weighting::Uniform);
    const std::string text = objText(m);
    const Counts c = countLines(text);
    EXPECT_EQ(c.v, 8);
    EXPECT_EQ(c.vn, 8);
    EXPECT_EQ(c.f, 12);
    EXPECT_EQ(text.rfind("# written by llum", 0), 0u);
}

TEST(ObjExport, FlatCubeSharesEqualNormalsOfAPositionByDefault) {
    Mesh m = importModel(fs::path(LLUM_TEST_DATA_DIR) / "cube.obj").mesh;
    const Mesh flat = expandFlat(m);
    ASSERT_EQ(flat.vertexCount(), 36u);
    const Counts c = countLines(objText(flat));
    EXPECT_EQ(c.v, 8);
    // Each of the 8 corners has the 3 normals of its faces; the two triangles of a square
    // share their normal at a shared corner, so it is written once: 8 * 3.
    EXPECT_EQ(c.vn, 24);
    EXPECT_EQ(c.f, 12);
}

TEST(ObjExport, FlatCubePerCornerHasOneVnPerTriangleCorner) {
    // SPEC §4: `llum normals --normals face` writes one vn per corner: 12 triangles * 3.
    const Mesh flat = expandFlat(importModel(fs::path(LLUM_TEST_DATA_DIR) / "cube.obj").mesh);
    const std::string text = objText(flat, ObjNormals::PerCorner);
    const Counts c = countLines(text);
    EXPECT_EQ(c.v, 8);
    EXPECT_EQ(c.vn, 36);
    EXPECT_EQ(c.f, 12);
    // Face t's corners use normals 3t+1, 3t+2, 3t+3.
    std::istringstream in(text);
    int t = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("f ", 0) != 0)
            continue;
        std::istringstream f(line.substr(2));
        for (int k = 1; k <= 3; ++k) {
            std::string corner;
            f >> corner;
            EXPECT_EQ(corner.substr(corner.find("//") + 2), std::to_string(3 * t + k)) << line;
        }
        ++t;
    }
    EXPECT_EQ(t, 12);
}

TEST(ObjExport, RoundTripIsBitExact) {
    // A wavy grid with awkward coordinates (tiny, huge, negative, non-decimal) and smoothed
    // normals: re-imported, every corner has the same position and normal, bit for bit.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> jitter(-1.0f, 1.0f);
    const int n = 24;
    Mesh m;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float scale = std::ldexp(1.0f, (i * 7 + j * 3) % 60 - 30);
            m.positions.emplace_back(scale * (i + jitter(rng)), scale * (j + jitter(rng)),
                                     scale * jitter(rng) / 3.0f);
        }
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const std::uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    m.setMaterial(Material::defaults());
    computeVertexNormals(m, Weighting::Uniform);

    const fs::path path = scratch() / "roundtrip.obj";
    writeObj(m, path);
    const ImportedModel back = importModel(path);
    ASSERT_TRUE(back.hasFileNormals);
    ASSERT_EQ(back.mesh.indices.size(), m.indices.size());
    EXPECT_EQ(back.mesh.vertexCount(), m.vertexCount());
    for (std::size_t c = 0; c < m.indices.size(); ++c) {
        const std::uint32_t a = m.indices[c], b = back.mesh.indices[c];
        ASSERT_TRUE(sameBits(m.positions[a], back.mesh.positions[b])) << "corner " << c;
        ASSERT_TRUE(sameBits(m.normals[a], back.mesh.normals[b])) << "corner " << c;
    }
}

TEST(ObjExport, WriteObjToAMissingFolderThrowsNamingThePath) {
    const fs::path path = scratch() / "no" / "such" / "dir" / "out.obj";
    try {
        writeObj(triangle(), path);
        FAIL() << "no exception";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path.parent_path()));
}
