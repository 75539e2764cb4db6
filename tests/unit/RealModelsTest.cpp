// Model files as users bring them (issue 11): duplicated positions, file normals, inside-out
// winding, vertex colours. Expected values are worked out by hand in the comments.
#include "TestData.h"
#include "llum/core/Error.h"
#include "llum/core/Image.h"
#include "llum/core/Normals.h"
#include "llum/core/Orientation.h"
#include "llum/io/MeshExport.h"
#include "llum/io/ModelImport.h"
#include "llum/io/Png.h"
#include "llum/scene/SceneLoader.h"
#include "llum/soft/SoftRenderer.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;
using namespace llum;

namespace {

fs::path data(const std::string& name) {
    return fs::path(LLUM_TEST_DATA_DIR) / name;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-6f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

// ---- weld by position (SPEC §3) ------------------------------------------------------------

TEST(RealModels, RidgeListedTwiceIsSmoothedAcrossMaterials) {
    // seam.obj: quad A (z = 0, facing +z) and quad B (y = 1, facing +y), each with its own v
    // lines and material. Fans: A = (1,2,3) (1,3,4), B = (5,6,7) (5,7,8). At (1,1,0): A's v3
    // is in both of A's triangles, B's v6 in one: normalize(2 z + y) = (0,1,2)/sqrt 5. At
    // (0,1,0): A's v4 in one, B's v5 in both: (0,2,1)/sqrt 5.
    ImportedModel model = importModel(data("seam.obj"));
    Mesh& m = model.mesh;
    computeVertexNormals(m, Weighting::Uniform);
    const float s5 = std::sqrt(5.0f);
    int ridge110 = 0, ridge010 = 0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        if (m.positions[v] == glm::vec3(1, 1, 0)) {
            expectNear(m.normals[v], glm::vec3(0, 1, 2) / s5);
            ++ridge110;
        } else if (m.positions[v] == glm::vec3(0, 1, 0)) {
            expectNear(m.normals[v], glm::vec3(0, 2, 1) / s5);
            ++ridge010;
        }
    }
    EXPECT_EQ(ridge110, 2); // one vertex per material: both smoothed alike
    EXPECT_EQ(ridge010, 2);
    std::uint32_t count = 0;
    weldIds(m, count);
    EXPECT_EQ(count, 6u);
}

TEST(RealModels, TeapotFromPatchesHasNoSeams) {
    // teapot-patches.obj (make_teapot_patches.py): 800 v lines, 529 distinct positions.
    ImportedModel model = importModel(data("teapot-patches.obj"));
    Mesh& m = model.mesh;
    std::uint32_t count = 0;
    weldIds(m, count);
    EXPECT_EQ(count, 529u);
    computeVertexNormals(m, Weighting::Uniform);
    // Every copy of a position has the same normal, bit for bit.
    std::map<std::tuple<float, float, float>, glm::vec3> seen;
    int shared = 0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const glm::vec3 p = m.positions[v];
        auto [it, inserted] = seen.try_emplace({p.x, p.y, p.z}, m.normals[v]);
        if (!inserted) {
            ++shared;
            EXPECT_EQ(it->second, m.normals[v]) << "vertex " << v;
        }
    }
    EXPECT_EQ(shared, 800 - 529);
    // The normal at each position, computed here by brute force: the normalised sum of the
    // unit normals of every triangle that has a corner at that position (found by comparing
    // positions, not through llum's weld).
    std::map<std::tuple<float, float, float>, glm::dvec3> sums;
    for (std::size_t f = 0; f < m.triangleCount(); ++f) {
        const glm::dvec3 a(m.positions[m.indices[3 * f]]), b(m.positions[m.indices[3 * f + 1]]),
            c(m.positions[m.indices[3 * f + 2]]);
        const glm::dvec3 n = glm::cross(b - a, c - a);
        if (glm::length(n) < 1e-12)
            continue;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = m.positions[m.indices[3 * f + k]];
            sums[{p.x, p.y, p.z}] += glm::normalize(n);
        }
    }
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const glm::vec3 p = m.positions[v];
        const auto it = sums.find({p.x, p.y, p.z});
        if (it == sums.end() || glm::length(it->second) < 1e-6)
            continue;
        expectNear(m.normals[v], glm::vec3(glm::normalize(it->second)), 1e-5f);
    }
}

} // namespace

namespace {

// ---- a model's own normals (SPEC §4) -------------------------------------------------------

TEST(RealModels, ModelAloneUsesItsFileNormals) {
    const Scene scene = sceneForModel(data("cube-facenormals.obj"));
    ASSERT_EQ(scene.objects.size(), 1u);
    const Object& o = scene.objects[0];
    EXPECT_TRUE(o.fileNormals);
    // The file's six vn lines: each vertex normal is one axis, pointing out of its face.
    ASSERT_EQ(o.mesh.vertexCount(), 24u);
    for (std::size_t v = 0; v < o.mesh.vertexCount(); ++v) {
        const glm::vec3 n = o.mesh.normals[v];
        EXPECT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f) << "vertex " << v;
        EXPECT_EQ(glm::dot(n, o.mesh.positions[v]), 1.0f) << "vertex " << v; // out of its face
    }
    EXPECT_TRUE(scene.notes.empty());
}

TEST(RealModels, NormalsOptionOverridesTheFile) {
    LoadOptions options;
    options.normals = NormalsMode::Vertex;
    const Scene scene = sceneForModel(data("cube-facenormals.obj"), options);
    const Object& o = scene.objects[0];
    EXPECT_FALSE(o.fileNormals);
    // Smoothed over the corner's faces (two triangles of one face, one of each other, or one
    // and two): whatever the split, a cube's corner normal points away from the centre.
    for (std::size_t v = 0; v < o.mesh.vertexCount(); ++v)
        EXPECT_GT(glm::dot(o.mesh.normals[v], glm::normalize(o.mesh.positions[v])), 0.5f);
    // The file's vn split each corner into three vertices; smoothing welds them again: one
    // normal per position, 8 in all.
    std::uint32_t count = 0;
    const auto ids = weldIds(o.mesh, count);
    EXPECT_EQ(count, 8u);
    std::map<std::uint32_t, glm::vec3> byId;
    for (std::size_t v = 0; v < o.mesh.vertexCount(); ++v) {
        const auto [it, inserted] = byId.try_emplace(ids[v], o.mesh.normals[v]);
        EXPECT_EQ(it->second, o.mesh.normals[v]) << "vertex " << v;
    }

    options.normals = NormalsMode::Face;
    const Scene faces = sceneForModel(data("cube-facenormals.obj"), options);
    EXPECT_EQ(faces.objects[0].mesh.vertexCount(), 36u);
}

TEST(RealModels, FileNormalsOfAModelWithoutAreAnError) {
    LoadOptions options;
    options.normals = NormalsMode::File;
    EXPECT_THROW(sceneForModel(data("tetra.off"), options), ParseError);
}

// ---- inside out (SPEC §4) ------------------------------------------------------------------

double signedVolume(const Mesh& m) {
    // The divergence theorem, in double, independently of llum: sum a . (b x c) / 6.
    double six = 0.0;
    for (std::size_t f = 0; f < m.triangleCount(); ++f) {
        const glm::dvec3 a(m.positions[m.indices[3 * f]]), b(m.positions[m.indices[3 * f + 1]]),
            c(m.positions[m.indices[3 * f + 2]]);
        six += glm::dot(a, glm::cross(b, c));
    }
    return six / 6.0;
}

TEST(RealModels, ClosedMeshIsJudgedBySignedVolume) {
    const ImportedModel right = importModel(data("tetra.off"));
    const ImportedModel wrong = importModel(data("tetra-inside-out.off"));
    EXPECT_NEAR(signedVolume(right.mesh), 1.0 / 6.0, 1e-12);
    const Orientation a = judgeOrientation(right.mesh, glm::mat4(1.0f), glm::mat4(1.0f));
    const Orientation b = judgeOrientation(wrong.mesh, glm::mat4(1.0f), glm::mat4(1.0f));
    EXPECT_TRUE(a.closed);
    EXPECT_TRUE(b.closed);
    EXPECT_NEAR(a.volume, 1.0 / 6.0, 1e-9);
    EXPECT_NEAR(b.volume, -1.0 / 6.0, 1e-9);
    EXPECT_FALSE(a.insideOut);
    EXPECT_TRUE(b.insideOut);
    // A mirroring TG turns the same mesh inside out.
    const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));
    EXPECT_TRUE(judgeOrientation(right.mesh, mirror, glm::mat4(1.0f)).insideOut);
}

TEST(RealModels, InsideOutModelAloneIsTurnedAndNoted) {
    const Scene scene = sceneForModel(data("tetra-inside-out.off"));
    ASSERT_EQ(scene.notes.size(), 1u);
    EXPECT_NE(scene.notes[0].find("inside out"), std::string::npos) << scene.notes[0];
    EXPECT_NE(scene.notes[0].find("drawn the right way out"), std::string::npos);
    EXPECT_GT(signedVolume(scene.objects[0].mesh), 0.0);
    // Smoothed normals then point out: away from the centroid (1/4, 1/4, 1/4).
    const Mesh& m = scene.objects[0].mesh;
    for (std::size_t v = 0; v < m.vertexCount(); ++v)
        EXPECT_GT(glm::dot(m.normals[v], m.positions[v] - glm::vec3(0.25f)), 0.0f);
    // The right way out: no note.
    EXPECT_TRUE(sceneForModel(data("tetra.off")).notes.empty());
}

TEST(RealModels, AModelTurnedTheRightWayOutStaysSoWhenRebuilt) {
    // The viewer rebuilds an object when one of its parameters changes (its weighting here).
    const Scene scene = sceneForModel(data("tetra-inside-out.off"));
    Object rebuilt = scene.objects.at(0);
    rebuilt.spec.weighting = Weighting::Area;
    buildObject(rebuilt);
    EXPECT_GT(signedVolume(rebuilt.mesh), 0.0);
    for (std::size_t v = 0; v < rebuilt.mesh.vertexCount(); ++v)
        EXPECT_GT(glm::dot(rebuilt.mesh.normals[v], rebuilt.mesh.positions[v] - glm::vec3(0.25f)),
                  0.0f);
}

fs::path scratch() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(LLUM_TEST_OUT_DIR) / "RealModelsTest" / info->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

TEST(RealModels, InsideOutMeshInASceneIsNotedWithTheHint) {
    const fs::path dir = scratch();
    fs::copy_file(data("tetra-inside-out.off"), dir / "t.off");
    const std::string text = R"({"objects": [{"primitive": "quad"}, {"mesh": "t.off"}]})";
    const Scene scene = parseScene(text, dir, "s.json");
    ASSERT_EQ(scene.notes.size(), 1u);
    EXPECT_NE(scene.notes[0].find("s.json: objects[1]"), std::string::npos) << scene.notes[0];
    EXPECT_NE(scene.notes[0].find("two_sided"), std::string::npos);
    EXPECT_LT(signedVolume(scene.objects[1].mesh), 0.0); // drawn as it says
    LoadOptions twoSided;
    twoSided.twoSided = true;
    const Scene lit = parseScene(text, dir, "s.json", twoSided);
    EXPECT_TRUE(lit.twoSided);
    EXPECT_TRUE(lit.notes.empty());
}

// An open dome (the half of a sphere with z >= 0) seen from +z: wound inward, the camera sees
// its back faces.
fs::path writeDome(const fs::path& dir, bool inward) {
    std::ofstream out(dir / "dome.obj");
    const int slices = 16, stacks = 8;
    out << "v 0 0 1\n";
    for (int i = 1; i <= stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            const double t = 0.5 * 3.14159265358979 * i / stacks,
                         p = 2 * 3.14159265358979 * j / slices;
            out << "v " << std::sin(t) * std::cos(p) << " " << std::sin(t) * std::sin(p) << " "
                << std::cos(t) << "\n";
        }
    auto at = [&](int i, int j) { return i == 0 ? 1 : 2 + (i - 1) * slices + (j % slices); };
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            // Outward (counter-clockwise seen from outside): (i,j) (i+1,j) (i+1,j+1).
            std::vector<int> face = {at(i, j), at(i + 1, j), at(i + 1, j + 1)};
            if (i > 0)
                face.push_back(at(i, j + 1));
            if (inward)
                std::reverse(face.begin(), face.end());
            out << "f";
            for (int k : face)
                out << " " << k;
            out << "\n";
        }
    return dir / "dome.obj";
}

TEST(RealModels, OpenMeshIsJudgedByWhatTheCameraSees) {
    const fs::path dir = scratch();
    const Scene out = sceneForModel(writeDome(dir, false));
    EXPECT_TRUE(out.notes.empty()) << out.notes[0];
    fs::create_directories(dir / "in");
    const Scene in = sceneForModel(writeDome(dir / "in", true));
    ASSERT_EQ(in.notes.size(), 1u);
    EXPECT_NE(in.notes[0].find("an open mesh"), std::string::npos) << in.notes[0];
    // Turned: the pole's normal now points at the camera (+z in the model).
    const Mesh& m = in.objects[0].mesh;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        if (m.positions[v] == glm::vec3(0, 0, 1)) {
            EXPECT_GT(m.normals[v].z, 0.99f);
        }
    }
}

TEST(RealModels, DebianModelsInsideOut) {
    // Wuson.off (assimp-testmodels) is wound clockwise: judged by hand-rolled signed volume.
    const fs::path wuson = "/usr/share/assimp/models/OFF/Wuson.off";
    LLUM_REQUIRE_TEST_DATA(wuson, "assimp-testmodels");
    const Scene scene = sceneForModel(wuson);
    ASSERT_EQ(scene.notes.size(), 1u) << "no inside-out note";
    EXPECT_NE(scene.notes[0].find("inside out"), std::string::npos) << scene.notes[0];
    const ImportedModel raw = importModel(wuson);
    if (judgeOrientation(raw.mesh, glm::mat4(1.0f), glm::mat4(1.0f)).closed) {
        EXPECT_LT(signedVolume(raw.mesh), 0.0);
        EXPECT_GT(signedVolume(scene.objects[0].mesh), 0.0); // turned
    }
}

} // namespace

namespace {

// ---- vertex colours (SPEC §3) --------------------------------------------------------------

// The default material's ka : kd ratio, 0.2 : 0.8.
constexpr float KA_RATIO = 0.25f;

void expectColors(const ImportedModel& m,
                  const std::vector<std::pair<glm::vec3, glm::vec3>>& want) {
    EXPECT_TRUE(m.hasVertexColors);
    // Each corner's position, then the colour it carries.
    for (const auto& [position, kd] : want) {
        bool found = false;
        for (std::size_t v = 0; v < m.mesh.vertexCount(); ++v) {
            if (m.mesh.positions[v] != position)
                continue;
            found = true;
            EXPECT_EQ(m.mesh.diffuse[v], kd) << "vertex " << v;
            expectNear(m.mesh.ambient[v], KA_RATIO * kd);
            EXPECT_EQ(m.mesh.specular[v], Material::defaults().specular);
        }
        EXPECT_TRUE(found);
    }
}

TEST(RealModels, PlyVertexColoursAreTheDiffuseColour) {
    expectColors(importModel(data("colored.ply")), {{{-1, -1, 0}, {1, 0, 0}},
                                                    {{1, -1, 0}, {0, 1, 0}},
                                                    {{1, 1, 0}, {0, 0, 1}},
                                                    {{-1, 1, 0}, {1, 1, 1}}});
}

TEST(RealModels, ObjVertexColoursAreTheDiffuseColour) {
    expectColors(importModel(data("colored.obj")), {{{-1, -1, 0}, {1, 0, 0}},
                                                    {{1, -1, 0}, {0, 1, 0}},
                                                    {{1, 1, 0}, {0, 0, 1}},
                                                    {{-1, 1, 0}, {0.5f, 0.25f, 1}}});
}

TEST(RealModels, SceneMaterialOverridesVertexColours) {
    const std::string text =
        R"({"objects": [{"mesh": "colored.obj", "material": {"diffuse": [0, 0.5, 0]}}]})";
    const Scene s = parseScene(text, LLUM_TEST_DATA_DIR, "s.json");
    for (const glm::vec3& kd : s.objects[0].mesh.diffuse)
        EXPECT_EQ(kd, glm::vec3(0, 0.5f, 0));
}

TEST(RealModels, DebianFloatColourPly) {
    // float-color.ply (assimp-testmodels): red green blue alpha as floats, read as they are.
    const fs::path ply = "/usr/share/assimp/models/PLY/float-color.ply";
    LLUM_REQUIRE_TEST_DATA(ply, "assimp-testmodels");
    const ImportedModel m = importModel(ply);
    EXPECT_TRUE(m.hasVertexColors);
    std::ifstream in(ply);
    std::string line;
    while (std::getline(in, line) && line != "end_header") {
    }
    // The first vertex line: x y z r g b a.
    float x, y, z, r, g, b;
    in >> x >> y >> z >> r >> g >> b;
    bool found = false;
    for (std::size_t v = 0; v < m.mesh.vertexCount(); ++v)
        if (m.mesh.positions[v] == glm::vec3(x, y, z)) {
            EXPECT_EQ(m.mesh.diffuse[v], glm::vec3(r, g, b));
            found = true;
        }
    EXPECT_TRUE(found);
}

TEST(RealModels, UnusedPropertiesAreNotedOnce) {
    const fs::path dir = scratch();
    {
        std::ofstream(dir / "t.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                        "f 1/1 2/2 3/3\nf 1/1 3/3 2/2\n";
    }
    const ImportedModel m = importModel(dir / "t.obj");
    ASSERT_EQ(m.notes.size(), 1u);
    EXPECT_NE(m.notes[0].find("texture coordinates"), std::string::npos) << m.notes[0];
    // The same model twice in a scene: one note.
    const Scene s =
        parseScene(R"({"objects": [{"mesh": "t.obj"}, {"mesh": "t.obj"}]})", dir, "s.json");
    EXPECT_EQ(std::count_if(s.notes.begin(), s.notes.end(),
                            [](const std::string& n) {
                                return n.find("texture coordinates") != std::string::npos;
                            }),
              1);
}

TEST(RealModels, ObjColourOfAnOddCountIsAnError) {
    const fs::path dir = scratch();
    std::ofstream(dir / "five.obj") << "v 0 0 0 1 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir / "negative.obj") << "v 0 0 0 1 -1 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    for (const char* name : {"five.obj", "negative.obj"}) {
        try {
            importModel(dir / name);
            ADD_FAILURE() << name << " was read";
        } catch (const ParseError& e) {
            EXPECT_NE(std::string(e.what()).find(std::string(name) + ":1:"), std::string::npos)
                << e.what();
        }
    }
}

// ---- camera.fit (SPEC §3) ------------------------------------------------------------------

TEST(RealModels, CameraFitFramesEveryObject) {
    // A unit quad ([-1,1]^2) moved to (10, 0, 0) and scaled by 2: its bounding sphere is
    // centred at (10,0,0), radius 2 sqrt 2. The camera keeps its direction (+z) and fovy 60:
    // distance 1.1 r / sin 30 = 2.2 r.
    const std::string text = R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fit": true},
        "objects": [{"primitive": "quad", "transform": [{"translate": [10, 0, 0]},
                                                       {"scale": [2, 2, 2]}]}]})";
    const Scene s = parseScene(text, ".", "s.json");
    const float r = 2.0f * std::sqrt(2.0f);
    expectNear(s.camera.target, {10, 0, 0}, 1e-5f);
    expectNear(s.camera.eye, {10, 0, 2.2f * r}, 1e-4f);
    EXPECT_LT(s.camera.near, 2.2f * r - r);
    EXPECT_GT(s.camera.far, 2.2f * r + r);
    // Without fit: as written.
    const Scene still = parseScene(
        R"({"camera": {"eye": [0, 0, 5]}, "objects": [{"primitive": "quad"}]})", ".", "s.json");
    EXPECT_EQ(still.camera.eye, glm::vec3(0, 0, 5));
}

} // namespace

namespace {

// ---- outputs: the extension names the format (SPEC §4) -------------------------------------

TEST(RealModels, OutputExtensionsNameTheFormat) {
    EXPECT_EQ(meshFormatOf("a/b.OBJ"), MeshFormat::Obj);
    EXPECT_EQ(meshFormatOf("b.ply"), MeshFormat::Ply);
    EXPECT_THROW(meshFormatOf("b.stl"), UsageError);
    EXPECT_THROW(meshFormatOf("b"), UsageError);
    EXPECT_EQ(imageFormatOf("x.png"), ImageFormat::Png);
    EXPECT_EQ(imageFormatOf("x.JPG"), ImageFormat::Jpeg);
    EXPECT_EQ(imageFormatOf("x.jpeg"), ImageFormat::Jpeg);
    EXPECT_THROW(imageFormatOf("x.bmp"), UsageError);
    const fs::path dir = scratch();
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2};
    EXPECT_THROW(writeMesh(m, dir / "x.stl"), UsageError);
    EXPECT_THROW(writeImage(Image(2, 2), dir / "x.bmp"), UsageError);
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(RealModels, JpegIsWrittenAsJpeg) {
    const fs::path dir = scratch();
    Image image(8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            image.set(x, y, {200, 100, 50, 255});
    writeImage(image, dir / "x.jpg");
    std::ifstream in(dir / "x.jpg", std::ios::binary);
    unsigned char magic[3] = {};
    in.read(reinterpret_cast<char*>(magic), 3);
    EXPECT_EQ(magic[0], 0xFF); // SOI, then a marker
    EXPECT_EQ(magic[1], 0xD8);
    EXPECT_EQ(magic[2], 0xFF);
    const Image back = readPng(dir / "x.jpg"); // stb reads JPEG too
    const glm::u8vec4 c = back.at(3, 3);
    EXPECT_NEAR(c.r, 200, 3);
    EXPECT_NEAR(c.g, 100, 3);
    EXPECT_NEAR(c.b, 50, 3);
}

TEST(RealModels, PlyWrittenReadsBackExactly) {
    const fs::path dir = scratch();
    ImportedModel model = importModel(data("teapot-patches.obj"));
    computeVertexNormals(model.mesh, Weighting::Uniform);
    writeMesh(model.mesh, dir / "t.ply");
    const ImportedModel back = importModel(dir / "t.ply");
    ASSERT_TRUE(back.hasFileNormals);
    // Assimp joins identical vertices: compare (position, normal) pairs as sets.
    std::set<std::tuple<float, float, float, float, float, float>> a, b;
    for (std::size_t v = 0; v < model.mesh.vertexCount(); ++v) {
        const glm::vec3 p = model.mesh.positions[v], n = model.mesh.normals[v];
        a.insert({p.x, p.y, p.z, n.x, n.y, n.z});
    }
    for (std::size_t v = 0; v < back.mesh.vertexCount(); ++v) {
        const glm::vec3 p = back.mesh.positions[v], n = back.mesh.normals[v];
        b.insert({p.x, p.y, p.z, n.x, n.y, n.z});
    }
    EXPECT_EQ(a, b);
    EXPECT_EQ(back.mesh.triangleCount(), model.mesh.triangleCount());
}

TEST(RealModels, PlyOfTooManyVerticesIsRefused) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2};
    EXPECT_NO_THROW(plyBytes(m, "m", 3));
    EXPECT_THROW(plyBytes(m, "m", 2), Error);
}

namespace {

// The PLY body's first byte (PlyRoundTripFuzz, CI of 2026-12-15): Assimp skips a 0x0a that
// follows end_header and then aborts on the shifted body.
float withFirstByte(float f, unsigned char low) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    u = (u & ~0xffu) | low; // the low byte comes first on this little-endian host
    std::memcpy(&f, &u, 4);
    return f;
}

std::string plyBody(const std::string& bytes) {
    const std::string end = "end_header\n";
    return bytes.substr(bytes.find(end) + end.size());
}

void expectSameCorners(const Mesh& written, const Mesh& back) {
    ASSERT_EQ(back.indices.size(), written.indices.size());
    for (std::size_t i = 0; i < written.indices.size(); ++i) {
        const glm::vec3 a = written.positions[written.indices[i]];
        const glm::vec3 b = back.positions[back.indices[i]];
        EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "corner " << i;
    }
}

Mesh tetrahedron(float x0, float x1, float x2, float x3) {
    Mesh m;
    m.positions = {{x0, 0, 0}, {x1, 1, 0}, {x2, 0, 1}, {x3, 1, 1}};
    m.indices = {0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2};
    return m;
}

} // namespace

TEST(RealModels, PlyBodyNeverStartsWithANewline) {
    const fs::path dir = scratch();
    const Mesh m = tetrahedron(withFirstByte(0.5f, '\n'), 1, 2, 3);
    const std::string bytes = plyBytes(m);
    EXPECT_NE(plyBody(bytes).at(0), '\n');
    EXPECT_NE(bytes.find("property float x\nproperty float y\nproperty float z\n"),
              std::string::npos)
        << "another vertex goes first; x stays first";
    writeMesh(m, dir / "n.ply");
    expectSameCorners(m, importModel(dir / "n.ply").mesh);
}

// Assimp's JoinIdenticalVertices merged vertices closer than 1e-5 (moving one onto the
// other) and -0 onto +0: PlyRoundTripFuzz found a PLY llum wrote that came back changed.
TEST(RealModels, PlyVerticesAMillionthApartAndSignedZerosReadBackBitForBit) {
    const fs::path dir = scratch();
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e-7f, 0, 0}, {-0.0f, 1, 0}, {1, 1, 0}};
    m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {-0.0f, 1e-7f, 1}, {0, 0, 1}};
    m.indices = {0, 1, 2, 3, 5, 4};
    writeMesh(m, dir / "near.ply");
    const ImportedModel back = importModel(dir / "near.ply");
    expectSameCorners(m, back.mesh);
    ASSERT_TRUE(back.hasFileNormals);
    for (std::size_t i = 0; i < m.indices.size(); ++i) {
        const glm::vec3 a = m.normals[m.indices[i]];
        const glm::vec3 b = back.mesh.normals[back.mesh.indices[i]];
        EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "normal of corner " << i;
    }
    EXPECT_EQ(back.mesh.vertexCount(), 6u) << "no two of the six vertices are the same";
}

// An STL gives each corner its own vertex; equal ones (bit for bit) are still one vertex.
TEST(RealModels, AnUnindexedStlIsJoinedIntoSharedVertices) {
    const fs::path dir = scratch();
    std::ofstream(dir / "two.stl") << "solid two\n"
                                      "facet normal 0 0 1\nouter loop\n"
                                      "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                                      "endloop\nendfacet\n"
                                      "facet normal 0 0 1\nouter loop\n"
                                      "vertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\n"
                                      "endloop\nendfacet\n"
                                      "endsolid two\n";
    const ImportedModel back = importModel(dir / "two.stl");
    EXPECT_EQ(back.mesh.triangleCount(), 2u);
    EXPECT_EQ(back.mesh.vertexCount(), 4u) << "six corners, four distinct vertices";
}

TEST(RealModels, PlyWhoseEveryXStartsWithANewlineListsYFirst) {
    const fs::path dir = scratch();
    const Mesh m = tetrahedron(withFirstByte(0.5f, '\n'), withFirstByte(1, '\n'),
                               withFirstByte(2, '\n'), withFirstByte(3, '\n'));
    const std::string bytes = plyBytes(m);
    EXPECT_NE(plyBody(bytes).at(0), '\n');
    EXPECT_NE(bytes.find("property float y\nproperty float z\nproperty float x\n"),
              std::string::npos)
        << bytes.substr(0, 200);
    writeMesh(m, dir / "y.ply");
    expectSameCorners(m, importModel(dir / "y.ply").mesh);
}

TEST(RealModels, PlyThatAssimpWouldMisreadIsRefusedAndNothingWritten) {
    const fs::path dir = scratch();
    const float a = withFirstByte(0.5f, '\n'), b = withFirstByte(1, '\n');
    Mesh m;
    m.positions = {{a, a, a}, {b, a, a}, {a, b, a}};
    m.indices = {0, 1, 2};
    try {
        writeMesh(m, dir / "bad.ply");
        FAIL() << "a PLY Assimp misreads must be refused";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("bad.ply: the first byte of every coordinate"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("write it as .obj"), std::string::npos);
    }
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(RealModels, TheFuzzersPlyRoundTripReadsBack) {
    const fs::path dir = scratch();
    Mesh m = importModel(fs::path(LLUM_TEST_DATA_DIR) / "fuzz" / "ply-first-byte-newline.obj").mesh;
    computeVertexNormals(m, Weighting::Uniform);
    ASSERT_EQ(m.triangleCount(), 2u);
    EXPECT_EQ(plyBytes(m).find("end_header\n\n"), std::string::npos);
    writeMesh(m, dir / "f.ply");
    const ImportedModel back = importModel(dir / "f.ply");
    EXPECT_TRUE(back.hasFileNormals);
    expectSameCorners(m, back.mesh);
}

TEST(RealModels, ObjKeepsItsMaterials) {
    const fs::path dir = scratch();
    ImportedModel model = importModel(data("seam.obj"));
    ASSERT_TRUE(model.hasFileMaterials);
    computeVertexNormals(model.mesh, Weighting::Uniform);
    writeMesh(model.mesh, dir / "out.obj", ObjNormals::PerWeldedVertex, true);
    ASSERT_TRUE(fs::exists(dir / "out.mtl"));
    const ImportedModel back = importModel(dir / "out.obj");
    EXPECT_TRUE(back.hasFileMaterials);
    // seam.mtl by hand: red Kd 0.8 0 0, Ns 32 on the quad at z = 0; blue Kd 0 0 0.8, Ns 16 on
    // the quad at y = 1.
    for (std::size_t v = 0; v < back.mesh.vertexCount(); ++v) {
        const glm::vec3 p = back.mesh.positions[v];
        if (p.z == 0.0f && p.y < 1.0f) {
            EXPECT_EQ(back.mesh.diffuse[v], glm::vec3(0.8f, 0, 0));
            EXPECT_EQ(back.mesh.shininess[v], 32.0f);
        } else if (p.z < 0.0f) {
            EXPECT_EQ(back.mesh.diffuse[v], glm::vec3(0, 0, 0.8f));
            EXPECT_EQ(back.mesh.ambient[v], glm::vec3(0, 0, 0.1f));
            EXPECT_EQ(back.mesh.shininess[v], 16.0f);
        }
    }
}

} // namespace

namespace {

// ---- bad colours in a PLY ------------------------------------------------------------------

std::string plyWith(const std::string& properties, const std::string& rows) {
    return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\n" +
           properties + "element face 1\nproperty list uchar int vertex_indices\nend_header\n" +
           rows + "3 0 1 2\n";
}

TEST(RealModels, PlyColourOfAnOddTypeOrCountIsAnError) {
    const fs::path dir = scratch();
    const struct {
        const char* name;
        std::string text;
        const char* says;
    } cases[] = {
        {"two.ply",
         plyWith("property uchar red\nproperty uchar green\n", "0 0 0 1 2\n1 0 0 1 2\n0 1 0 1 2\n"),
         "needs red, green and blue"},
        {"list.ply",
         plyWith("property list uchar uchar red\nproperty uchar green\nproperty uchar blue\n",
                 "0 0 0 1 9 1 1\n1 0 0 1 9 1 1\n0 1 0 1 9 1 1\n"),
         "red is a list"},
        {"type.ply",
         plyWith("property uchar red\nproperty string green\nproperty uchar blue\n",
                 "0 0 0 1 1 1\n1 0 0 1 1 1\n0 1 0 1 1 1\n"),
         "of type \"string\""},
    };
    for (const auto& c : cases) {
        std::ofstream(dir / c.name) << c.text;
        try {
            importModel(dir / c.name);
            ADD_FAILURE() << c.name << " was read";
        } catch (const ParseError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(c.name), std::string::npos) << what;
            EXPECT_NE(what.find(c.says), std::string::npos) << what;
        }
    }
}

TEST(RealModels, PlyWhoseColourListIsShortIsAnError) {
    // The header declares red green blue; the last vertex row stops after red.
    const fs::path dir = scratch();
    std::ofstream(dir / "short.ply")
        << plyWith("property uchar red\nproperty uchar green\nproperty uchar blue\n",
                   "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 255\n");
    EXPECT_THROW(importModel(dir / "short.ply"), ParseError);
}

} // namespace

namespace {

TEST(RealModels, FileNormalsThatFollowAnInsideOutWindingAreTurnedToo) {
    // glmark2's cat.3ds is wound inside out, and Assimp's 3DS reader makes its normals from
    // the faces: they point in as well, and the model alone rendered black.
    const fs::path cat = "/usr/share/glmark2/models/cat.3ds";
    LLUM_REQUIRE_TEST_DATA(cat, "glmark2-data");
    const ImportedModel raw = importModel(cat);
    ASSERT_TRUE(raw.hasFileNormals);
    EXPECT_TRUE(normalsFollowWinding(raw.mesh));
    // Seen as llum drew it before `--up auto` (the format's Z up: from below, where the
    // open mesh shows mostly its inside); auto stands the cat up (ViewChoiceTest).
    LoadOptions fromBelow;
    fromBelow.up = UpAxis::Z;
    const Scene scene = sceneForModel(cat, fromBelow);
    ASSERT_TRUE(scene.objects[0].fileNormals);
    ASSERT_EQ(scene.notes.size(), 1u);
    EXPECT_NE(scene.notes[0].find("inside out"), std::string::npos) << scene.notes[0];
    // What the user saw: drawn by the CPU renderer on a blue background, the model's pixels
    // were almost black with the file's winding and normals, and are lit once turned.
    auto meanLit = [](Scene sc) {
        sc.image.width = sc.image.height = 64;
        sc.image.background = {0, 0, 1};
        const Image image = SoftRenderer().render(sc);
        double sum = 0.0;
        int covered = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const glm::u8vec4 c = image.at(x, y);
                if (c == glm::u8vec4(0, 0, 255, 255))
                    continue;
                ++covered;
                sum += std::max(c.r, c.g);
            }
        EXPECT_GT(covered, 200);
        return sum / std::max(covered, 1);
    };
    Scene asInFile = scene;
    flipWinding(asInFile.objects[0].mesh); // back as the file has it
    EXPECT_LT(meanLit(asInFile), 60.0);
    EXPECT_GT(meanLit(scene), 100.0);
}

TEST(RealModels, FileNormalsThatPointOutAreLeftAlone) {
    // The inside-out tetrahedron with outward vn lines: the normals say where out is.
    const fs::path dir = scratch();
    std::ofstream(dir / "t.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                    "vn 0 0 -1\nvn 0 -1 0\nvn -1 0 0\nvn 1 1 1\n"
                                    "f 1//1 2//1 3//1\nf 1//2 4//2 2//2\nf 1//3 3//3 4//3\n"
                                    "f 2//4 4//4 3//4\n";
    const Scene scene = sceneForModel(dir / "t.obj");
    EXPECT_TRUE(scene.objects[0].fileNormals);
    EXPECT_TRUE(scene.notes.empty());
    EXPECT_EQ(scene.objects[0].mesh.normals[0], glm::vec3(0, 0, -1));
}

} // namespace

namespace {

TEST(RealModels, GltfColour0IsTheDiffuseColour) {
    // colored.gltf: one triangle, COLOR_0 red, green, blue at (0,0,0), (1,0,0), (0,1,0).
    expectColors(importModel(data("colored.gltf")),
                 {{{0, 0, 0}, {1, 0, 0}}, {{1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}, {0, 0, 1}}});
}

} // namespace
