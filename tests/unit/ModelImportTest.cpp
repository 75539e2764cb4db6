#include "llum/io/ModelImport.h"
#include "TestData.h"

#include "llum/core/Error.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <dlfcn.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using namespace llum;

namespace {

fs::path data(const std::string& name) {
    return fs::path(LLUM_TEST_DATA_DIR) / name;
}

/// A fresh folder for this test's generated files.
fs::path scratch() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(LLUM_TEST_OUT_DIR) / "ModelImportTest" /
                         (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

fs::path writeText(const std::string& name, const std::string& text) {
    const fs::path path = scratch() / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

/// Runs importModel and returns the message of the E it throws ("" if none).
template <class E> std::string importError(const fs::path& path) {
    try {
        importModel(path);
    } catch (const E& e) {
        return e.what();
    }
    return "";
}

bool sameBits(const glm::vec3& a, const glm::vec3& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

void expectMaterial(const Mesh& m, std::uint32_t v, const Material& want) {
    EXPECT_EQ(m.ambient[v], want.ambient) << "vertex " << v;
    EXPECT_EQ(m.diffuse[v], want.diffuse) << "vertex " << v;
    EXPECT_EQ(m.specular[v], want.specular) << "vertex " << v;
    EXPECT_EQ(m.shininess[v], want.shininess) << "vertex " << v;
}

const Material RED{{0.1f, 0.0f, 0.0f}, {0.8f, 0.1f, 0.1f}, {0.5f, 0.5f, 0.5f}, 64.0f};
const Material BLUE{{0.0f, 0.0f, 0.1f}, {0.1f, 0.2f, 0.9f}, {1.0f, 1.0f, 1.0f}, 8.0f};

} // namespace

TEST(ObjImport, CubeWithTwoMaterialsSplitsVerticesBetweenThem) {
    const ImportedModel model = importModel(data("cube.obj"));
    const Mesh& m = model.mesh;
    EXPECT_TRUE(model.hasFileMaterials);
    EXPECT_FALSE(model.hasFileNormals);
    EXPECT_TRUE(m.normals.empty());
    // Counted in the file's comment: 8 positions, 14 (position, material) vertices.
    ASSERT_EQ(m.vertexCount(), 14u);
    ASSERT_EQ(m.triangleCount(), 12u);
    ASSERT_EQ(m.positionIds.size(), 14u);
    EXPECT_EQ(std::set<std::uint32_t>(m.positionIds.begin(), m.positionIds.end()).size(), 8u);

    // Three red quads first (6 triangles), then three blue ones; no vertex serves both.
    std::set<std::uint32_t> red, blue;
    for (std::size_t t = 0; t < 12; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = m.indices[3 * t + k];
            expectMaterial(m, v, t < 6 ? RED : BLUE);
            (t < 6 ? red : blue).insert(v);
        }
    EXPECT_EQ(red.size(), 7u);
    EXPECT_EQ(blue.size(), 7u);
    for (std::uint32_t v : red)
        EXPECT_FALSE(blue.count(v)) << "vertex " << v << " is shared by both materials";

    // Vertices with one id share one position; (1,1,1) (`v` 7) touches only red faces.
    for (std::size_t i = 0; i < 14; ++i)
        for (std::size_t j = 0; j < 14; ++j)
            if (m.positionIds[i] == m.positionIds[j])
                EXPECT_TRUE(sameBits(m.positions[i], m.positions[j]));
    int atCorner7 = 0;
    for (std::size_t i = 0; i < 14; ++i)
        if (m.positionIds[i] == 6) {
            ++atCorner7;
            EXPECT_EQ(m.positions[i], glm::vec3(1, 1, 1));
        }
    EXPECT_EQ(atCorner7, 1);

    // The quads are fanned keeping their winding: the first one faces +Z.
    const glm::vec3 n = glm::cross(m.positions[m.indices[1]] - m.positions[m.indices[0]],
                                   m.positions[m.indices[2]] - m.positions[m.indices[0]]);
    EXPECT_GT(n.z, 0.0f);
    EXPECT_EQ(n.x, 0.0f);
    EXPECT_EQ(n.y, 0.0f);
}

TEST(ObjImport, FileNormalsAreKeptPerCorner) {
    const ImportedModel model = importModel(data("normals.obj"));
    const Mesh& m = model.mesh;
    EXPECT_TRUE(model.hasFileNormals);
    EXPECT_FALSE(model.hasFileMaterials);
    ASSERT_EQ(m.vertexCount(), 5u);
    ASSERT_EQ(m.triangleCount(), 2u);
    ASSERT_EQ(m.normals.size(), 5u);
    // Corners in file order: 1//1 2//1 3//2 | 1//1 3//1 4//1.
    const glm::vec3 want[6] = {{0, 0, 1}, {0, 0, 1}, {0.6f, 0, 0.8f},
                               {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    for (int c = 0; c < 6; ++c)
        EXPECT_EQ(m.normals[m.indices[c]], want[c]) << "corner " << c;
    EXPECT_EQ(m.indices[0], m.indices[3]);      // 1//1 twice: one vertex
    EXPECT_NE(m.indices[2], m.indices[4]);      // 3//2 and 3//1: two vertices...
    EXPECT_EQ(m.positionIds[m.indices[2]], 2u); // ...with the file's position 3
    EXPECT_EQ(m.positionIds[m.indices[4]], 2u);
    for (std::size_t v = 0; v < 5; ++v)
        expectMaterial(m, static_cast<std::uint32_t>(v), Material::defaults());
}

TEST(ObjImport, NormalsOnSomeCornersOnlyAreDropped) {
    const auto path = writeText("partial.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                                               "f 1//1 2//1 3//1\nf 1 3 4\n");
    const ImportedModel model = importModel(path);
    EXPECT_FALSE(model.hasFileNormals);
    EXPECT_TRUE(model.mesh.normals.empty());
    EXPECT_EQ(model.mesh.vertexCount(), 4u);
    EXPECT_EQ(model.mesh.triangleCount(), 2u);
}

TEST(ObjImport, PolygonsAreFanned) {
    const auto path = writeText("pentagon.obj", "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\n"
                                                "f 1 2 3 4 5\n");
    const Mesh m = importModel(path).mesh;
    EXPECT_EQ(m.vertexCount(), 5u);
    ASSERT_EQ(m.triangleCount(), 3u);
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
}

TEST(ObjImport, RelativeIndicesAndUnusedPositions) {
    const auto path = writeText("relative.obj", "v 9 9 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                "f -3 -2 -1\n");
    const Mesh m = importModel(path).mesh;
    ASSERT_EQ(m.vertexCount(), 3u); // the unused `v 9 9 9` makes no vertex
    EXPECT_EQ(m.positions[0], glm::vec3(0, 0, 0));
    EXPECT_EQ(m.positionIds, (std::vector<std::uint32_t>{1, 2, 3}));
}

TEST(ObjImport, MissingMtlFallsBackToTheDefaultMaterial) {
    const auto path = writeText("nomtl.obj", "mtllib absent.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                             "usemtl red\nf 1 2 3\n");
    const ImportedModel model = importModel(path);
    EXPECT_FALSE(model.hasFileMaterials);
    for (std::uint32_t v = 0; v < 3; ++v)
        expectMaterial(model.mesh, v, Material::defaults());
}

TEST(ObjImport, NanCoordinateIsAnErrorWithItsLine) {
    const std::string e = importError<ParseError>(data("nan.obj"));
    EXPECT_NE(e.find("nan.obj:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("not a finite number"), std::string::npos) << e;
}

TEST(ObjImport, InfiniteCoordinatesAreErrors) {
    for (const char* v : {"v inf 0 0", "v 0 -INF 0", "v 1e999 0 0", "v 0 0 -nan"}) {
        const auto path = writeText("inf.obj", std::string(v) + "\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        const std::string e = importError<ParseError>(path);
        EXPECT_NE(e.find("inf.obj:1: '"), std::string::npos) << v << ": " << e;
        EXPECT_NE(e.find("' is not a finite number"), std::string::npos) << v << ": " << e;
    }
    // Underflow is no error: the value is as near zero as a float gets.
    const auto tiny = writeText("tiny.obj", "v 1e-60 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(importModel(tiny).mesh.positions[0], glm::vec3(0, 0, 0));
}

// The OBJ reader reads numbers in std::from_chars's grammar (ObjReader.cpp's isFloatText, then
// strtof: the web build's libc++ has no float from_chars), whatever more strtof would take.
TEST(ObjImport, CoordinatesAreReadInFromCharsGrammar) {
    const auto good = writeText("good.obj", "v .5 5. +1.5e+2\nv -2E-1 1e0 0\nv 0 1 0\nf 1 2 3\n");
    const Mesh mesh = importModel(good).mesh;
    EXPECT_EQ(mesh.positions[0], glm::vec3(0.5f, 5.0f, 150.0f));
    EXPECT_EQ(mesh.positions[1], glm::vec3(-0.2f, 1.0f, 0.0f));
    for (const char* v : {"0x10", "1e", "1e+", ".", "-", "1.5f", "1,5", "nan(x", "--1"}) {
        const auto path =
            writeText("number.obj", std::string("v ") + v + " 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        EXPECT_NE(importError<ParseError>(path).find(std::string("'") + v + "' is not a number"),
                  std::string::npos)
            << v;
    }
}

TEST(ObjImport, MalformedFilesAreErrors) {
    const std::string zero = importError<ParseError>(data("malformed.obj"));
    EXPECT_NE(zero.find("malformed.obj:4: `f` refers to vertex 0"), std::string::npos) << zero;

    const auto word = writeText("word.obj", "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_NE(importError<ParseError>(word).find("word.obj:2: 'zero' is not a number"),
              std::string::npos);
    const auto corner = writeText("corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n");
    EXPECT_NE(importError<ParseError>(corner).find("corner.obj:4: '3x' is not a face corner"),
              std::string::npos);

    const auto shortV = writeText("short.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_NE(importError<ParseError>(shortV).find("short.obj:1: `v` needs three"),
              std::string::npos);
    const auto shortVn = writeText("shortvn.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1\n"
                                                  "f 1//1 2//1 3//1\n");
    EXPECT_NE(importError<ParseError>(shortVn).find("shortvn.obj:4:"), std::string::npos);
    const auto twoSided = writeText("edge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\nf 1 2 3\n");
    EXPECT_NE(importError<ParseError>(twoSided).find("edge.obj:4: a face needs at least three"),
              std::string::npos);
}

TEST(ObjImport, IndicesOutOfRangeAreErrorsNotCrashes) {
    const std::string header = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n";
    for (const char* face : {"f 1 2 9", "f 1 2 3 4 9", "f 1 2 3 4 5 6 7 99", "f -1 -2 -9",
                             "f 1//1 2//2 3//1", "f 1 2 1000000000000"}) {
        const auto path = writeText("range.obj", header + "f 1 2 3\n" + face + "\n");
        const std::string e = importError<ParseError>(path);
        EXPECT_NE(e.find("range.obj:7: `f` refers to "), std::string::npos) << face << ": " << e;
        EXPECT_NE(e.find("which does not exist"), std::string::npos) << face << ": " << e;
    }
}

TEST(ObjImport, NoTrianglesIsAnError) {
    for (const char* text : {"", "# nothing\n", "v 0 0 0\nv 1 0 0\n", "v 0 0 0\np 1\nl 1 1\n"}) {
        const auto path = writeText("empty.obj", text);
        EXPECT_NE(importError<ParseError>(path).find("no triangles"), std::string::npos)
            << "'" << text << "'";
    }
}

TEST(ModelImport, MissingFileOrFolderIsAnIoError) {
    const std::string e = importError<IoError>(data("no-such-model.obj"));
    EXPECT_NE(e.find("no-such-model.obj"), std::string::npos) << e;
    EXPECT_NE(e.find("No such file"), std::string::npos) << e;
    EXPECT_NE(importError<IoError>(data("")).find("directory"), std::string::npos);
    EXPECT_NE(importError<IoError>(data("missing.ply")).find("missing.ply"), std::string::npos);
}

TEST(ModelImport, UnsupportedFormatIsAParseErrorNamingTheFile) {
    const auto path = writeText("notes.xyzzy", "this is not a model\n");
    const std::string e = importError<ParseError>(path);
    EXPECT_NE(e.find("notes.xyzzy"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(AssimpImport, AsciiPlyPyramid) {
    const ImportedModel model = importModel(data("pyramid.ply"));
    EXPECT_FALSE(model.hasFileNormals);
    EXPECT_FALSE(model.hasFileMaterials);
    EXPECT_EQ(model.mesh.vertexCount(), 5u);
    EXPECT_EQ(model.mesh.triangleCount(), 6u); // a quad base and four sides
    EXPECT_TRUE(model.mesh.positionIds.empty());
    for (std::uint32_t v = 0; v < model.mesh.vertexCount(); ++v)
        expectMaterial(model.mesh, v, Material::defaults());
}

TEST(AssimpImport, StlKeepsItsFacetNormals) {
    const ImportedModel model = importModel(data("square.stl"));
    EXPECT_TRUE(model.hasFileNormals);
    EXPECT_FALSE(model.hasFileMaterials);
    EXPECT_EQ(model.mesh.vertexCount(), 4u);
    EXPECT_EQ(model.mesh.triangleCount(), 2u);
    for (const glm::vec3& n : model.mesh.normals)
        EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(AssimpImport, OffTetrahedron) {
    const ImportedModel model = importModel(data("tetra.off"));
    EXPECT_EQ(model.mesh.vertexCount(), 4u);
    EXPECT_EQ(model.mesh.triangleCount(), 4u);
    EXPECT_FALSE(model.hasFileMaterials);
}

TEST(AssimpImport, ImportsWhileAnotherThreadAllocates) {
    // `llum render` reads the model while another thread starts OpenGL, and the viewer reads
    // while Mesa's threads run. A plain fork() then copies a process whose other thread may
    // hold the allocator's lock: the ASan build's child deadlocked so (CI, cube.ply, 300 s).
    // Assimp runs in a freshly exec'd importer, which inherits no lock.
    std::atomic<bool> stop{false};
    std::thread churn([&stop] {
        // What starting OpenGL does: load and unload a large library (the loader's lock),
        // allocate (the allocator's), and throw (the unwinder's).
        std::vector<std::unique_ptr<char[]>> blocks(64);
        for (std::size_t i = 0; !stop.load(std::memory_order_relaxed); ++i) {
            blocks[i % blocks.size()] = std::make_unique<char[]>(16 + (i * 7919) % 300000);
            if (i % 256 == 0) {
                if (void* lib = dlopen("libLLVM-15.so.1", RTLD_NOW | RTLD_LOCAL))
                    dlclose(lib);
                try {
                    throw std::runtime_error("unwind");
                } catch (const std::exception&) {
                }
            }
        }
    });
    setenv("LLUM_IMPORT_TIMEOUT", "20", 1);
    int imported = 0;
    for (int i = 0; i < 40; ++i) {
        try {
            const ImportedModel model = importModel(data("pyramid.ply"));
            imported += model.mesh.triangleCount() == 6u ? 1 : 0;
        } catch (const std::exception& e) {
            ADD_FAILURE() << "import " << i << ": " << e.what();
            break;
        }
    }
    unsetenv("LLUM_IMPORT_TIMEOUT");
    stop = true;
    churn.join();
    EXPECT_EQ(imported, 40);
}

TEST(AssimpImport, AnImporterThatCannotStartIsAnErrorNamingIt) {
    setenv("LLUM_IMPORTER", "/nonexistent/llum-import", 1);
    const std::string e = importError<ParseError>(data("pyramid.ply"));
    unsetenv("LLUM_IMPORTER");
    EXPECT_NE(e.find("pyramid.ply: cannot import: cannot start the importer "
                     "/nonexistent/llum-import"),
              std::string::npos)
        << e;
}

TEST(AssimpImport, AnImporterThatIsNotLlumsIsAnError) {
    // /bin/true answers nothing: not a model, and not a crash either.
    setenv("LLUM_IMPORTER", "/bin/true", 1);
    const std::string e = importError<ParseError>(data("pyramid.ply"));
    unsetenv("LLUM_IMPORTER");
    EXPECT_NE(e.find("pyramid.ply: cannot import: the importer /bin/true stopped without an "
                     "answer (exit status 0)"),
              std::string::npos)
        << e;
}

// Models from Debian packages, when installed (assimp-testmodels, glmark2-data).

#define REQUIRE_PACKAGED(var, file, package)                                                       \
    const fs::path var = file;                                                                     \
    LLUM_REQUIRE_TEST_DATA(var, package)

TEST(PackagedModels, AssimpCubeUsemtlObj) {
    REQUIRE_PACKAGED(path, "/usr/share/assimp/models/OBJ/cube_usemtl.obj", "assimp-testmodels");
    const ImportedModel model = importModel(path);
    const Mesh& m = model.mesh;
    EXPECT_TRUE(model.hasFileNormals);
    EXPECT_TRUE(model.hasFileMaterials);
    // 12 triangles; distinct (v, vn, material) corners counted by hand: 28.
    EXPECT_EQ(m.triangleCount(), 12u);
    EXPECT_EQ(m.vertexCount(), 28u);
    // Faces 1-2 use `mtl3`, which the MTL lacks: the default; face 3 `mtl`, face 6 `mtl2`.
    expectMaterial(m, m.indices[0], Material::defaults());
    expectMaterial(m, m.indices[6], {{1, 1, 1}, {1, 1, 1}, {0.05f, 0.05f, 0.05f}, 200.0f});
    expectMaterial(m, m.indices[15], {{1, 1, 1}, {1, 1, 1}, {0.375f, 0.375f, 0.375f}, 16.0f});
    EXPECT_EQ(m.normals[m.indices[0]], glm::vec3(0, 0, -1));
}

TEST(PackagedModels, AssimpPlyOffStl) {
    REQUIRE_PACKAGED(ply, "/usr/share/assimp/models/PLY/cube.ply", "assimp-testmodels");
    const Mesh cube = importModel(ply).mesh;
    EXPECT_EQ(cube.triangleCount(), 12u);
    EXPECT_EQ(cube.vertexCount(), 8u);
    const Mesh off = importModel("/usr/share/assimp/models/OFF/Cube.off").mesh;
    EXPECT_EQ(off.triangleCount(), 12u);
    EXPECT_EQ(off.vertexCount(), 8u);
    const ImportedModel stl = importModel("/usr/share/assimp/models/STL/triangle.stl");
    EXPECT_EQ(stl.mesh.triangleCount(), 1u);
    EXPECT_EQ(stl.mesh.vertexCount(), 3u);
    EXPECT_TRUE(stl.hasFileNormals);
}

TEST(PackagedModels, AssimpGltfBox) {
    REQUIRE_PACKAGED(path, "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf",
                     "assimp-testmodels");
    const ImportedModel model = importModel(path);
    EXPECT_EQ(model.mesh.triangleCount(), 12u);
    EXPECT_EQ(model.mesh.vertexCount(), 24u); // 4 per face: the normals differ
    EXPECT_TRUE(model.hasFileNormals);
    EXPECT_TRUE(model.hasFileMaterials);
}

TEST(PackagedModels, GltfWithInfinitesIsRejected) {
    REQUIRE_PACKAGED(path,
                     "/usr/share/assimp/models/glTF2/BoxWithInfinites-glTF-Binary/"
                     "BoxWithInfinites.glb",
                     "assimp-testmodels");
    EXPECT_THROW(importModel(path), ParseError);
}

TEST(PackagedModels, Glmark2Bunny) {
    REQUIRE_PACKAGED(path, "/usr/share/glmark2/models/bunny.obj", "glmark2-data");
    const ImportedModel model = importModel(path);
    const Mesh& m = model.mesh;
    EXPECT_EQ(m.triangleCount(), 69666u); // grep -c '^f'
    EXPECT_EQ(m.vertexCount(), 34835u);   // grep -c '^v ': every position is used once
    EXPECT_FALSE(model.hasFileNormals);
    EXPECT_FALSE(model.hasFileMaterials);
    EXPECT_NO_THROW(m.validate("bunny"));
}
