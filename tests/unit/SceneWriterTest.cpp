// SceneWriter: what it writes reads back through parseScene to the same scene.
#include "llum/SceneWriter.h"
#include "llum/SceneLoader.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <filesystem>
#include <fstream>

using namespace llum;
namespace fs = std::filesystem;

namespace {

fs::path outDir() {
    const fs::path dir = fs::path(LLUM_TEST_OUT_DIR) / "scene-writer";
    fs::create_directories(dir);
    return dir;
}

void expectVec(const glm::vec3& a, const glm::vec3& b) {
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.z, b.z);
}

void expectSame(const Scene& a, const Scene& b) {
    expectVec(a.camera.eye, b.camera.eye);
    expectVec(a.camera.target, b.camera.target);
    expectVec(a.camera.up, b.camera.up);
    EXPECT_EQ(a.camera.projection, b.camera.projection);
    EXPECT_EQ(a.camera.fovy, b.camera.fovy);
    EXPECT_EQ(a.camera.height, b.camera.height);
    EXPECT_EQ(a.camera.near, b.camera.near);
    EXPECT_EQ(a.camera.far, b.camera.far);
    expectVec(a.ambient, b.ambient);
    EXPECT_EQ(a.shading, b.shading);
    EXPECT_EQ(a.specular, b.specular);
    EXPECT_EQ(a.twoSided, b.twoSided);
    EXPECT_EQ(a.cullBackFaces, b.cullBackFaces);
    EXPECT_EQ(a.provokingVertex, b.provokingVertex);
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (std::size_t i = 0; i < a.lights.size(); ++i) {
        EXPECT_EQ(a.lights[i].directional, b.lights[i].directional);
        if (a.lights[i].directional)
            expectVec(a.lights[i].direction, b.lights[i].direction);
        else
            expectVec(a.lights[i].position, b.lights[i].position);
        expectVec(a.lights[i].color, b.lights[i].color);
        EXPECT_EQ(a.lights[i].space, b.lights[i].space);
        expectVec(a.lights[i].attenuation, b.lights[i].attenuation);
    }
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
        const Object &x = a.objects[i], &y = b.objects[i];
        EXPECT_EQ(x.transform, y.transform);
        EXPECT_EQ(x.spec.primitive, y.spec.primitive);
        ASSERT_EQ(x.spec.mesh.empty(), y.spec.mesh.empty());
        if (!x.spec.mesh.empty())
            EXPECT_EQ(fs::absolute(x.spec.mesh).lexically_normal(),
                      fs::absolute(y.spec.mesh).lexically_normal());
        EXPECT_EQ(x.spec.subdivisions, y.spec.subdivisions);
        EXPECT_EQ(x.spec.normals, y.spec.normals);
        EXPECT_EQ(x.spec.weighting, y.spec.weighting);
        ASSERT_EQ(x.spec.material.has_value(), y.spec.material.has_value());
        if (x.spec.material) {
            expectVec(x.spec.material->diffuse, y.spec.material->diffuse);
            EXPECT_EQ(x.spec.material->shininess, y.spec.material->shininess);
        }
        EXPECT_EQ(x.mesh.vertexCount(), y.mesh.vertexCount());
        EXPECT_EQ(x.mesh.positions, y.mesh.positions);
        EXPECT_EQ(x.mesh.normals, y.mesh.normals);
    }
    EXPECT_EQ(a.image.width, b.image.width);
    EXPECT_EQ(a.image.height, b.image.height);
    expectVec(a.image.background, b.image.background);
    EXPECT_EQ(a.image.samples, b.image.samples);
}

} // namespace

TEST(SceneWriter, DefaultSceneRoundTrips) {
    const Scene s = defaultScene();
    const std::string text = sceneJson(s, outDir());
    expectSame(s, parseScene(text, outDir(), "written.json"));
}

TEST(SceneWriter, EverySettingRoundTrips) {
    const fs::path dir = outDir();
    {
        std::ofstream obj(dir / "tri.obj");
        obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    }
    Scene s = parseScene(R"({
      "camera": { "eye": [0.1, 0.2, 3.3], "projection": "orthographic", "height": 2.5 },
      "ambient": [0.3, 0.1, 0.7],
      "lights": [ { "direction": [1, 2, 3], "color": [0.5, 1, 2] },
                  { "position": [1, 1, 1], "space": "eye", "attenuation": [1, 0.5, 0.25] } ],
      "shading": "gouraud", "specular": "blinn", "two_sided": true, "provoking_vertex": "first",
      "cull_back_faces": true,
      "objects": [
        { "primitive": "quad", "subdivisions": 7, "normals": "face",
          "transform": [ { "translate": [1, 2, 3] }, { "rotate": [33, 1, 1, 0] }, { "scale": [2, 1, 0.5] } ],
          "material": { "diffuse": [0.9, 0.1, 0.3], "shininess": 7.5 } },
        { "primitive": "torus", "rings": 9, "sides": 5, "major_radius": 0.9 },
        { "mesh": "tri.obj", "weighting": "angle" }
      ],
      "image": { "width": 33, "height": 17, "background": [0.1, 0.2, 0.3], "samples": 4 }
    })",
                         dir, "in.json");
    // Numbers that are not short decimals as floats, too.
    s.lights[1].position = {1.0f / 3.0f, 1e-7f, -12345.678f};
    s.objects[1].spec.weighting = Weighting::Area;
    buildObject(s.objects[1]);
    writeScene(s, dir / "out.json");
    const Scene back = loadScene(dir / "out.json");
    expectSame(s, back);
    EXPECT_EQ(back.objects[1].spec.rings, 9);
    EXPECT_EQ(back.objects[1].spec.majorRadius, 0.9f);
    // The mesh inside the file's folder is written relative to it.
    std::ifstream in(dir / "out.json");
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find("\"mesh\": \"tri.obj\""), std::string::npos) << text;
}

TEST(SceneWriter, AMeshOutsideTheFolderIsWrittenAbsolute) {
    const fs::path dir = outDir();
    {
        std::ofstream obj(dir / "tri2.obj");
        obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    }
    const Scene s = sceneForModel(dir / "tri2.obj");
    fs::create_directories(dir / "sub");
    const std::string text = sceneJson(s, dir / "sub");
    EXPECT_NE(text.find(fs::absolute(dir / "tri2.obj").lexically_normal().generic_string()),
              std::string::npos)
        << text;
    expectSame(s, parseScene(text, dir / "sub", "sub.json"));
}
