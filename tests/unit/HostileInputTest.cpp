// Hostile and degenerate model files: each one a clear error naming the file, or a mesh
// with finite unit normals everywhere. docs/robustness.md lists every case and its test.
#include "llum/core/Error.h"
#include "llum/core/Image.h"
#include "llum/core/Normals.h"
#include "llum/io/ModelImport.h"
#include "llum/io/Png.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace llum;

namespace {

fs::path scratchFile(const std::string& name, const std::string& bytes) {
    const fs::path dir = fs::path(LLUM_TEST_OUT_DIR) / "HostileInputTest";
    fs::create_directories(dir);
    const fs::path path = dir / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

// The message of the llum::Error importModel throws, or "" when it does not.
std::string importError(const fs::path& path) {
    try {
        importModel(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

void expectFiniteUnitNormals(const Mesh& m) {
    ASSERT_EQ(m.normals.size(), m.vertexCount());
    for (const glm::vec3& n : m.normals) {
        ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    }
}

const std::string PLY_HEADER_1E9 = "element vertex 1000000000\nproperty float x\nproperty float y\n"
                                   "property float z\nelement face 1000000000\n"
                                   "property list uchar int vertex_indices\nend_header\n";

} // namespace

TEST(HostileInput, PlyHeaderPromisingABillionElementsIsRefusedBeforeReading) {
    for (const char* format : {"ascii", "binary_little_endian"}) {
        const fs::path p = scratchFile(std::string("billion-") + format + ".ply",
                                       "ply\nformat " + std::string(format) + " 1.0\n" +
                                           PLY_HEADER_1E9 + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
        const std::string e = importError(p);
        EXPECT_NE(e.find(p.string()), std::string::npos) << e;
        EXPECT_NE(e.find("declares 1000000000 vertex elements"), std::string::npos) << e;
    }
}

TEST(HostileInput, PlyCountsTheBodyCannotHoldAreATruncatedFile) {
    // 1000 binary vertices need 12000 bytes; the body has 12.
    const fs::path p = scratchFile("truncated.ply", "ply\nformat binary_little_endian 1.0\n"
                                                    "element vertex 1000\nproperty float x\n"
                                                    "property float y\nproperty float z\n"
                                                    "end_header\n" +
                                                        std::string(12, '\0'));
    const std::string e = importError(p);
    EXPECT_NE(e.find("declares 1000 vertex elements"), std::string::npos) << e;
    EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST(HostileInput, OffHeaderPromisingABillionFacesIsRefused) {
    const fs::path p =
        scratchFile("billion.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    const std::string e = importError(p);
    EXPECT_NE(e.find("declares 1000000000 faces"), std::string::npos) << e;
}

TEST(HostileInput, DevicesAndFifosAreNotReadNorWaitedFor) {
    EXPECT_NE(importError("/dev/zero").find("/dev/zero: cannot read: not a regular file"),
              std::string::npos);
    const fs::path fifo = fs::path(LLUM_TEST_OUT_DIR) / "HostileInputTest" / "fifo.obj";
    fs::create_directories(fifo.parent_path());
    fs::remove(fifo);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(importError(fifo).find("not a regular file"),
              std::string::npos); // no writer: no hang
    fs::remove(fifo);
}

TEST(HostileInput, AFileWithVerticesButNoTrianglesIsAnError) {
    const fs::path p = scratchFile("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    EXPECT_NE(importError(p).find("no triangles"), std::string::npos) << importError(p);
}

TEST(HostileInput, InfiniteAndNanCoordinatesAreErrorsNamingTheLine) {
    for (const char* bad : {"inf", "nan", "1e39"}) {
        const fs::path p =
            scratchFile(std::string("bad-") + bad + ".obj",
                        "v 0 0 0\nv 1 0 0\nv 0 " + std::string(bad) + " 0\nf 1 2 3\n");
        const std::string e = importError(p);
        EXPECT_NE(e.find(p.string()), std::string::npos) << bad << ": " << e;
        EXPECT_NE(e.find(":3"), std::string::npos) << bad << ": " << e;
    }
}

TEST(HostileInput, HugeCoordinatesGiveFiniteUnitNormals) {
    // 1e30: a float cross product would overflow to infinity.
    const fs::path p = scratchFile("huge.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1e30 0\nv 1e30 1e30 1e30\n"
                                               "f 1 2 3\nf 2 4 3\n");
    ImportedModel m = importModel(p);
    computeVertexNormals(m.mesh, Weighting::Uniform);
    expectFiniteUnitNormals(m.mesh);
    EXPECT_NEAR(m.mesh.normals[0].z, 1.0f, 1e-6f); // the first triangle alone: +Z
}

TEST(HostileInput, NonManifoldAndRepeatedGeometryGiveFiniteUnitNormals) {
    // Three triangles on one edge (non-manifold), a triangle repeated, one with a repeated
    // vertex and a collinear one: all welded on shared positions.
    const fs::path p =
        scratchFile("nonmanifold.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                                       "v 2 0 0\n"
                                       "f 1 2 3\nf 2 1 4\nf 1 2 5\nf 1 2 3\n"
                                       "f 1 1 2\nf 1 2 6\n");
    for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle}) {
        ImportedModel m = importModel(p);
        computeVertexNormals(m.mesh, w);
        expectFiniteUnitNormals(m.mesh);
        const Mesh flat = expandFlat(m.mesh);
        expectFiniteUnitNormals(flat);
    }
}

TEST(HostileInput, IndicesOutOfRangeAreErrorsNotCrashes) {
    for (const char* face : {"f 1 2 9", "f 1 2 -9", "f 0 1 2", "f 1 2 99999999999"}) {
        const fs::path p =
            scratchFile("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n" + std::string(face) + "\n");
        const std::string e = importError(p);
        EXPECT_NE(e.find("range.obj"), std::string::npos) << face << ": " << e;
    }
}

TEST(HostileInput, InputsTheFuzzersFoundAreReadOrRefusedCleanly) {
    // tests/data/fuzz/: each input a fuzz run stopped on. assimp-3ds-leak.3ds made Assimp
    // leak (its bug, suppressed in the fuzz runs); llum must give a mesh or one llum::Error.
    const fs::path dir = fs::path(LLUM_TEST_DATA_DIR) / "fuzz";
    int inputs = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        ++inputs;
        try {
            ImportedModel m = importModel(entry.path());
            computeVertexNormals(m.mesh, Weighting::Uniform);
            expectFiniteUnitNormals(m.mesh);
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(entry.path().filename().string()),
                      std::string::npos)
                << e.what();
        }
    }
    EXPECT_GE(inputs, 1);
}

TEST(HostileInput, AnImageThatIsNeitherPngNorJpegIsAnErrorNamingTheFile) {
    // Both found by PngReadFuzz, both PNM headers: "P6G" then PNG bytes, which stb's PNM reader
    // read as a 0x0 image, and one on which the older stb that libdraco carries (and exports:
    // it answered the call in the fuzz build) read out of bounds. llum reads PNG and JPEG only.
    for (const char* name : {"pnm-zero-size.png", "pnm-libdraco-segv.png"}) {
        const fs::path path = fs::path(LLUM_TEST_DATA_DIR) / "fuzz-png" / name;
        try {
            readPng(path);
            ADD_FAILURE() << name << " must be refused";
        } catch (const IoError& e) {
            EXPECT_NE(
                std::string(e.what()).find(
                    std::string(name) + ": cannot read image: it is neither a PNG nor a JPEG file"),
                std::string::npos)
                << e.what();
        }
    }
}

TEST(HostileInput, AFileThatSendsAssimpIntoAnEndlessLoopIsAnErrorNotAHang) {
    // Found by ModelImportFuzz: Assimp 5.2 never returns on this ASCII PLY. Assimp reads in a
    // child process that is killed after LLUM_IMPORT_TIMEOUT seconds.
    setenv("LLUM_IMPORT_TIMEOUT", "2", 1);
    const std::string e =
        importError(fs::path(LLUM_TEST_DATA_DIR) / "fuzz-hang" / "assimp-ply-hang.ply");
    unsetenv("LLUM_IMPORT_TIMEOUT");
    EXPECT_NE(
        e.find("assimp-ply-hang.ply: cannot import: the importer (Assimp) took more than 2 s"),
        std::string::npos)
        << e;
}

TEST(HostileInput, AFileThatCrashesAssimpIsAnErrorNotACrash) {
    const std::string e =
        importError(fs::path(LLUM_TEST_DATA_DIR) / "fuzz" / "assimp-ply-segv.ply");
    EXPECT_NE(e.find("assimp-ply-segv.ply: cannot import: the importer (Assimp) crashed"),
              std::string::npos)
        << e;
}
