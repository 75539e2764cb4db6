// SceneWriter: what it writes reads back through parseScene to the same scene.
#include "llum/scene/SceneWriter.h"
#include "llum/scene/SceneLoader.h"

#include "llum/core/Error.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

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

namespace {

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Significant digits of the longest number in a JSON text (leading zeros, and trailing zeros
// after the point, not counted: 100.0 has 1, 0.45 has 2).
int longestNumber(const std::string& text) {
    int longest = 0;
    std::string digits;
    bool inMantissa = false;
    const auto end = [&] {
        const std::size_t a = digits.find_first_not_of('0'), b = digits.find_last_not_of('0');
        if (a != std::string::npos)
            longest = std::max(longest, int(b - a + 1));
        digits.clear();
        inMantissa = false;
    };
    for (char c : text + " ") {
        if (c >= '0' && c <= '9') {
            if (!inMantissa && digits.empty())
                inMantissa = true;
            if (inMantissa)
                digits += c;
        } else if (c == '.' && inMantissa) {
            continue;
        } else if ((c == 'e' || c == 'E') && inMantissa) {
            end(); // the exponent is not a digit of the number
        } else {
            end();
        }
    }
    return longest;
}

} // namespace

TEST(SceneWriter, FloatsAreWrittenAsTheShortestDecimalThatReadsBack) {
    const Scene s = parseScene(R"({
      "camera": { "eye": [0, 0, 2.4], "fovy": 50, "near": 0.1 },
      "ambient": [0.15, 0.15, 0.15],
      "lights": [ { "position": [0.3, 0.2, 0.5] } ],
      "objects": [ { "primitive": "quad",
                     "material": { "ambient": [0.3, 0.2, 0.1], "diffuse": [0.7, 0.45, 0.2],
                                   "shininess": 30 } } ]
    })",
                               outDir(), "in.json");
    const std::string text = sceneJson(s, outDir());
    EXPECT_NE(text.find("2.4\n"), std::string::npos) << text;
    EXPECT_NE(text.find("0.45,"), std::string::npos) << text;
    EXPECT_EQ(text.find("2.4000000953674316"), std::string::npos) << text;
    // A float needs at most 9 significant digits; these all need 3 or fewer.
    EXPECT_LE(longestNumber(text), 3) << text;
    expectSame(s, parseScene(text, outDir(), "written.json"));

    // Floats that are not short decimals read back bit for bit, in at most 9 digits.
    Scene odd = s;
    const float values[] = {1.0f / 3.0f, 1e-7f,       -12345.678f, 3e38f, 1.17549435e-38f,
                            0.1f + 0.2f, 16777217.0f, 2.4f * 3.0f, -0.0f, 7.0f / 9.0f};
    for (float v : values) {
        glm::vec3& p = odd.lights[0].position;
        p = glm::vec3(v, std::nextafter(v, 1.0f), std::nextafter(v, -1.0f));
        const std::string t = sceneJson(odd, outDir());
        EXPECT_LE(longestNumber(t), 9) << t;
        const Scene back = parseScene(t, outDir(), "odd.json");
        EXPECT_EQ(back.lights[0].position.x, p.x) << v;
        EXPECT_EQ(back.lights[0].position.y, p.y) << v;
        EXPECT_EQ(back.lights[0].position.z, p.z) << v;
    }
    // FLT_MAX's shortest decimal, 3.4028235e38, is above it as a double and the parser refuses
    // that: the writer gives the exact double instead, which reads back.
    odd.lights[0].position = glm::vec3(std::numeric_limits<float>::max());
    const Scene back = parseScene(sceneJson(odd, outDir()), outDir(), "max.json");
    EXPECT_EQ(back.lights[0].position.x, std::numeric_limits<float>::max());
}

TEST(SceneWriter, TransformListsAreWrittenAsLists) {
    const fs::path dir = outDir();
    const Scene s = parseScene(R"({ "objects": [ { "primitive": "cube", "transform": [
        { "translate": [0.1, 2, 3] }, { "rotate": [33, 1, 1, 0] }, { "scale": 0.6 },
        { "scale": [2, 1, 0.5] } ] } ] })",
                               dir, "in.json");
    writeScene(s, dir / "steps.json");
    const std::string text = readText(dir / "steps.json");
    // The steps as given, in order, and no 16-number matrix.
    const std::size_t t = text.find("\"translate\""), r = text.find("\"rotate\""),
                      s1 = text.find("\"scale\": 0.6"), s2 = text.find("\"scale\": [");
    ASSERT_NE(t, std::string::npos) << text;
    ASSERT_NE(r, std::string::npos) << text;
    ASSERT_NE(s1, std::string::npos) << text;
    ASSERT_NE(s2, std::string::npos) << text;
    EXPECT_LT(t, r);
    EXPECT_LT(r, s1);
    EXPECT_LT(s1, s2);
    EXPECT_EQ(text.find("matrix"), std::string::npos) << text;
    EXPECT_LE(longestNumber(text), 3) << text;
    const Scene back = loadScene(dir / "steps.json");
    expectSame(s, back);
    // TG computed independently: T * R * S * S2.
    const glm::mat4 tg =
        glm::translate(glm::mat4(1.0f), {0.1f, 2.0f, 3.0f}) *
        glm::rotate(glm::mat4(1.0f), glm::radians(33.0f), glm::normalize(glm::vec3(1, 1, 0))) *
        glm::scale(glm::mat4(1.0f), glm::vec3(0.6f)) *
        glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 1.0f, 0.5f));
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(back.objects[0].transform[c][k], tg[c][k], 1e-6f);
}

TEST(SceneWriter, ATransformWithoutStepsIsOneMatrixStep) {
    Scene s = parseScene(R"({ "objects": [ { "primitive": "quad" } ] })", outDir(), "in.json");
    EXPECT_EQ(sceneJson(s, outDir()).find("transform"), std::string::npos); // identity: none
    s.objects[0].transform = glm::translate(glm::mat4(1.0f), {0.5f, 0.0f, 0.0f});
    const std::string text = sceneJson(s, outDir());
    EXPECT_NE(text.find("\"transform\": [\n        {\n          \"matrix\": ["), std::string::npos)
        << text;
    expectSame(s, parseScene(text, outDir(), "m.json"));
    // Steps that no longer make TG are not written.
    s.objects[0].spec.steps = {TransformStep::translate({9.0f, 0.0f, 0.0f})};
    EXPECT_EQ(sceneJson(s, outDir()).find("\"translate\""), std::string::npos);
}

TEST(SceneWriter, AFramedModelIsWrittenAsScaleThenTranslate) {
    const fs::path dir = outDir();
    {
        std::ofstream obj(dir / "tri3.obj");
        obj << "v 0 0 0\nv 10 0 0\nv 0 10 0\nf 1 2 3\n";
    }
    const Scene s = sceneForModel(dir / "tri3.obj");
    const std::string text = sceneJson(s, dir);
    EXPECT_NE(text.find("\"scale\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"translate\""), std::string::npos) << text;
    EXPECT_EQ(text.find("matrix"), std::string::npos) << text;
    expectSame(s, parseScene(text, dir, "framed.json"));
}

TEST(SceneWriter, AModelAloneWithItsOwnNormalsIsWrittenWithNormalsFile) {
    // cube-facenormals.obj has vn lines (a sharp cube); written as "vertex" it would read back
    // smoothed.
    const fs::path dir = outDir();
    const Scene s = sceneForModel(fs::path(LLUM_TEST_DATA_DIR) / "cube-facenormals.obj");
    ASSERT_TRUE(s.objects.at(0).fileNormals);
    const std::string text = sceneJson(s, dir);
    EXPECT_NE(text.find("\"normals\": \"file\""), std::string::npos) << text;
    const Scene back = parseScene(text, dir, "file-normals.json");
    ASSERT_EQ(back.objects.size(), 1u);
    EXPECT_TRUE(back.objects[0].fileNormals);
    EXPECT_EQ(back.objects[0].mesh.positions, s.objects[0].mesh.positions);
    EXPECT_EQ(back.objects[0].mesh.normals, s.objects[0].mesh.normals);
}

TEST(SceneWriter, FlatNormalIsReadAndWrittenOnlyWhenNotTheDefault) {
    // The default is OpenGL's flat: the colour computed at the provoking vertex, with its normal.
    const Scene provoking = parseScene(R"({"shading": "flat"})", outDir(), "p.json");
    EXPECT_EQ(provoking.flatNormal, FlatNormal::Provoking);
    EXPECT_EQ(sceneJson(provoking, outDir()).find("flat_normal"), std::string::npos);
    const Scene face =
        parseScene(R"({"shading": "flat", "flat_normal": "face"})", outDir(), "face.json");
    EXPECT_EQ(face.flatNormal, FlatNormal::Face);
    const std::string text = sceneJson(face, outDir());
    EXPECT_NE(text.find("\"flat_normal\": \"face\""), std::string::npos) << text;
    EXPECT_EQ(parseScene(text, outDir(), "again.json").flatNormal, FlatNormal::Face);
    try {
        parseScene(R"({"flat_normal": "vertex"})", outDir(), "bad.json");
        ADD_FAILURE() << "no error";
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("flat_normal"), std::string::npos) << e.what();
    }
}
