#include "llum/core/Error.h"
#include "llum/scene/SceneLoader.h"
#include "scene/JsonLocator.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

using namespace llum;
namespace fs = std::filesystem;

namespace {

fs::path testDir() {
    const fs::path dir = fs::path(LLUM_TEST_OUT_DIR) / "scene-parser";
    fs::create_directories(dir);
    return dir;
}

// Whole or not at all: ctest runs each test in a process of its own, two at once, and several
// write the same tri.obj (one read another's half-written file: SceneParserErrors, once).
void writeFile(const fs::path& path, const std::string& text) {
    const fs::path part = path.string() + "." + std::to_string(getpid()) + ".part";
    {
        std::ofstream out(part, std::ios::binary);
        out << text;
    }
    fs::rename(part, path);
}

// A triangle, with or without normals, for scenes that load a mesh.
fs::path triangleObj(bool withNormals) {
    const fs::path path = testDir() / (withNormals ? "tri_n.obj" : "tri.obj");
    writeFile(path, withNormals ? "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n"
                                : "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    return path;
}

Scene parse(const std::string& text) {
    return parseScene(text, testDir(), "scene.json");
}

// The message of the ParseError the text gives, or a note that it gave none.
std::string errorOf(const std::string& text) {
    try {
        parse(text);
    } catch (const ParseError& e) {
        return e.what();
    } catch (const std::exception& e) {
        return std::string("(not a ParseError) ") + e.what();
    }
    return "(no error)";
}

// The error starts with "scene.json:LINE:COL: PATH:" and mentions `words`.
void expectError(const std::string& text, const std::string& where, const std::string& words) {
    const std::string message = errorOf(text);
    EXPECT_EQ(message.rfind("scene.json:" + where, 0), 0u) << message;
    EXPECT_NE(message.find(words), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) {
    return glm::vec3(m * glm::vec4(p, 1));
}

const std::string QUAD = R"({"primitive": "quad"})";

} // namespace

// --- valid scenes -------------------------------------------------------------------------

TEST(SceneParser, FullSceneParsesToItsValues) {
    const fs::path mesh = triangleObj(true);
    (void)mesh;
    const Scene s = parse(R"({
  "version": 1,
  "camera": {
    "eye": [1, 2, 3], "target": [0, 0.5, 0], "up": [0, 0, 1],
    "projection": "orthographic", "fovy": 45, "height": 3.5, "near": 0.25, "far": 40
  },
  "ambient": [0.1, 0.2, 0.3],
  "lights": [
    { "position": [0, 0, 1], "color": [1, 0.5, 0.25], "space": "world" },
    { "direction": [0, 1, 0], "space": "eye", "attenuation": [1, 0.5, 0.125] }
  ],
  "shading": "gouraud",
  "specular": "blinn",
  "two_sided": true,
  "cull_back_faces": true,
  "provoking_vertex": "first",
  "objects": [
    {
      "name": "floor",
      "primitive": "quad", "subdivisions": 3,
      "transform": [ { "translate": [0, 0, 0] }, { "rotate": [90, 1, 0, 0] }, { "scale": [1, 1, 1] } ],
      "normals": "vertex", "weighting": "area",
      "material": { "ambient": [0.1, 0.1, 0.1], "diffuse": [0.8, 0.2, 0.2],
                    "specular": [1, 1, 1], "shininess": 64 }
    },
    { "mesh": "tri_n.obj", "normals": "file" },
    { "primitive": "sphere", "slices": 8, "stacks": 4, "normals": "face" },
    { "primitive": "torus", "rings": 12, "sides": 6, "major_radius": 1, "minor_radius": 0.25 },
    { "primitive": "teapot", "tessellation": 4 },
    { "primitive": "icosphere", "subdivisions": 1 },
    { "primitive": "cube" }
  ],
  "image": { "width": 320, "height": 200, "background": [0, 0.5, 1], "samples": 4 }
})");
    const Camera& c = s.camera;
    expectNear(c.eye, {1, 2, 3});
    expectNear(c.target, {0, 0.5f, 0});
    expectNear(c.up, {0, 0, 1});
    EXPECT_EQ(c.projection, Projection::Orthographic);
    EXPECT_FLOAT_EQ(c.fovy, 45.0f);
    EXPECT_FLOAT_EQ(c.height, 3.5f);
    EXPECT_FLOAT_EQ(c.near, 0.25f);
    EXPECT_FLOAT_EQ(c.far, 40.0f);
    expectNear(s.ambient, {0.1f, 0.2f, 0.3f});
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_FALSE(s.lights[0].directional);
    expectNear(s.lights[0].position, {0, 0, 1});
    expectNear(s.lights[0].color, {1, 0.5f, 0.25f});
    EXPECT_EQ(s.lights[0].space, Space::World);
    expectNear(s.lights[0].attenuation, {1, 0, 0});
    EXPECT_TRUE(s.lights[1].directional);
    expectNear(s.lights[1].direction, {0, 1, 0});
    expectNear(s.lights[1].color, {1, 1, 1});
    EXPECT_EQ(s.lights[1].space, Space::Eye);
    expectNear(s.lights[1].attenuation, {1, 0.5f, 0.125f});
    EXPECT_EQ(s.shading, Shading::Gouraud);
    EXPECT_EQ(s.specular, SpecularModel::Blinn);
    EXPECT_TRUE(s.twoSided);
    EXPECT_TRUE(s.cullBackFaces);
    EXPECT_EQ(s.provokingVertex, ProvokingVertex::First);
    ASSERT_EQ(s.objects.size(), 7u);

    const Object& floor = s.objects[0];
    EXPECT_EQ(floor.spec.primitive, Primitive::Quad);
    EXPECT_EQ(floor.spec.subdivisions, 3);
    EXPECT_EQ(floor.spec.normals, NormalsMode::Vertex);
    EXPECT_EQ(floor.spec.weighting, Weighting::Area);
    ASSERT_TRUE(floor.spec.material.has_value());
    expectNear(floor.spec.material->diffuse, {0.8f, 0.2f, 0.2f});
    EXPECT_FLOAT_EQ(floor.spec.material->shininess, 64.0f);
    EXPECT_EQ(floor.mesh.vertexCount(), 16u); // (3 + 1)^2, smoothed normals keep the vertices
    EXPECT_EQ(floor.mesh.triangleCount(), 18u);
    ASSERT_EQ(floor.mesh.normals.size(), floor.mesh.vertexCount());
    ASSERT_EQ(floor.mesh.diffuse.size(), floor.mesh.vertexCount());
    for (const glm::vec3& kd : floor.mesh.diffuse)
        expectNear(kd, {0.8f, 0.2f, 0.2f});
    for (const float n : floor.mesh.shininess)
        EXPECT_FLOAT_EQ(n, 64.0f);
    expectNear(apply(floor.transform, {0, 1, 0}), {0, 0, 1}); // rotate 90° about X

    const Object& tri = s.objects[1];
    EXPECT_FALSE(tri.spec.primitive.has_value());
    EXPECT_EQ(tri.spec.mesh, (testDir() / "tri_n.obj").lexically_normal());
    EXPECT_EQ(tri.spec.normals, NormalsMode::File);
    EXPECT_FALSE(tri.spec.material.has_value());
    EXPECT_EQ(tri.mesh.triangleCount(), 1u);
    EXPECT_EQ(tri.mesh.normals.size(), tri.mesh.vertexCount());

    const Object& sphere = s.objects[2];
    EXPECT_EQ(sphere.spec.slices, 8);
    EXPECT_EQ(sphere.spec.stacks, 4);
    EXPECT_EQ(sphere.spec.normals, NormalsMode::Face);
    // Face normals: every triangle has its own three vertices.
    EXPECT_EQ(sphere.mesh.vertexCount(), 3 * sphere.mesh.triangleCount());

    const ObjectSpec& torus = s.objects[3].spec;
    EXPECT_EQ(torus.rings, 12);
    EXPECT_EQ(torus.sides, 6);
    EXPECT_FLOAT_EQ(torus.majorRadius, 1.0f);
    EXPECT_FLOAT_EQ(torus.minorRadius, 0.25f);
    EXPECT_EQ(s.objects[4].spec.tessellation, 4);
    EXPECT_EQ(s.objects[5].spec.subdivisions, 1);
    EXPECT_EQ(s.objects[6].spec.primitive, Primitive::Cube);

    EXPECT_EQ(s.image.width, 320);
    EXPECT_EQ(s.image.height, 200);
    expectNear(s.image.background, {0, 0.5f, 1});
    EXPECT_EQ(s.image.samples, 4);
}

TEST(SceneParser, DefaultsApply) {
    const Scene s = parse(R"({"objects": [{"primitive": "quad"}, {"primitive": "icosphere"}]})");
    const Camera c;
    expectNear(s.camera.eye, c.eye);
    expectNear(s.camera.target, c.target);
    expectNear(s.camera.up, {0, 1, 0});
    EXPECT_EQ(s.camera.projection, Projection::Perspective);
    EXPECT_FLOAT_EQ(s.camera.fovy, 60.0f);
    EXPECT_FLOAT_EQ(s.camera.near, 0.1f);
    EXPECT_FLOAT_EQ(s.camera.far, 100.0f);
    expectNear(s.ambient, {0.2f, 0.2f, 0.2f});
    // Without a "lights" key: one white headlight at the eye.
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].space, Space::Eye);
    expectNear(s.lights[0].position, {0, 0, 0});
    expectNear(s.lights[0].color, {1, 1, 1});
    EXPECT_EQ(s.shading, Shading::Phong);
    EXPECT_EQ(s.specular, SpecularModel::Phong);
    EXPECT_FALSE(s.twoSided);
    EXPECT_FALSE(s.cullBackFaces); // SPEC §2: both sides are drawn
    EXPECT_EQ(s.provokingVertex, ProvokingVertex::Last);
    EXPECT_EQ(s.image.width, 512);
    EXPECT_EQ(s.image.height, 512);
    expectNear(s.image.background, {0, 0, 0});
    EXPECT_EQ(s.image.samples, 1);

    ASSERT_EQ(s.objects.size(), 2u);
    const Object& quad = s.objects[0];
    EXPECT_EQ(quad.spec.subdivisions, 1);
    EXPECT_EQ(quad.spec.normals, NormalsMode::Vertex);
    EXPECT_EQ(quad.spec.weighting, Weighting::Uniform);
    EXPECT_FALSE(quad.spec.material.has_value());
    EXPECT_EQ(quad.transform, glm::mat4(1.0f));
    EXPECT_EQ(quad.mesh.vertexCount(), 4u);
    const Material m = Material::defaults();
    ASSERT_EQ(quad.mesh.diffuse.size(), 4u);
    expectNear(quad.mesh.ambient[0], m.ambient);
    expectNear(quad.mesh.diffuse[0], m.diffuse);
    expectNear(quad.mesh.specular[0], m.specular);
    EXPECT_FLOAT_EQ(quad.mesh.shininess[0], m.shininess);
    EXPECT_EQ(s.objects[1].spec.subdivisions, 2); // the icosphere's own default
}

TEST(SceneParser, EmptyLightListMeansNoLights) {
    EXPECT_TRUE(parse(R"({"lights": []})").lights.empty());
}

TEST(SceneParser, LightWithoutPositionOrDirectionIsAPointLightAtZ1) {
    const Scene s = parse(R"({"lights": [{"color": [0.5, 0.5, 0.5]}]})");
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_FALSE(s.lights[0].directional);
    expectNear(s.lights[0].position, {0, 0, 1});
    EXPECT_EQ(s.lights[0].space, Space::World);
}

TEST(SceneParser, PartialMaterialKeepsTheOtherDefaults) {
    const Scene s = parse(R"({"objects": [{"primitive": "quad", "material": {"shininess": 0}}]})");
    ASSERT_TRUE(s.objects[0].spec.material.has_value());
    const Material& m = *s.objects[0].spec.material;
    EXPECT_FLOAT_EQ(m.shininess, 0.0f);
    expectNear(m.diffuse, Material::defaults().diffuse);
}

TEST(SceneParser, IntegralFloatsAreIntegersAndUniformScaleIsANumber) {
    const Scene s = parse(R"({"image": {"width": 64.0, "height": 1e2},
        "objects": [{"primitive": "quad", "transform": [{"scale": 2}]}]})");
    EXPECT_EQ(s.image.width, 64);
    EXPECT_EQ(s.image.height, 100);
    expectNear(apply(s.objects[0].transform, {1, 1, 1}), {2, 2, 2});
}

TEST(SceneParser, ByteOrderMarkIsSkipped) {
    EXPECT_EQ(parse("\xEF\xBB\xBF{\"shading\": \"flat\"}").shading, Shading::Flat);
}

// --- transforms -----------------------------------------------------------------------------

TEST(SceneParser, TransformStepsComposeByPostMultiplication) {
    // translate then rotate, as written: TG = T * R, so a vertex is rotated first.
    const Scene s = parse(R"({"objects": [{"primitive": "quad", "transform": [
        {"translate": [10, 0, 0]}, {"rotate": [90, 0, 0, 1]}]}]})");
    const glm::vec3 p(1, 0, 0);
    // By hand: rotating (1,0,0) by 90° about Z gives (0,1,0); then translating, (10,1,0).
    expectNear(apply(s.objects[0].transform, p), {10, 1, 0});
    // Not the other order, which would give (0, 11, 0).
    const glm::mat4 other = glm::translate(
        glm::rotate(glm::mat4(1), glm::radians(90.0f), glm::vec3(0, 0, 1)), glm::vec3(10, 0, 0));
    expectNear(apply(other, p), {0, 11, 0});
}

TEST(SceneParser, TransformMatchesTheLecturesGlmCode) {
    const Scene s = parse(R"({"objects": [{"primitive": "quad", "transform": [
        {"translate": [1, 2, 3]}, {"rotate": [30, 1, 1, 0]}, {"scale": [2, 3, 4]}]}]})");
    glm::mat4 tg(1.0f);
    tg = glm::translate(tg, glm::vec3(1, 2, 3));
    tg = glm::rotate(tg, glm::radians(30.0f), glm::normalize(glm::vec3(1, 1, 0)));
    tg = glm::scale(tg, glm::vec3(2, 3, 4));
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(s.objects[0].transform[c][r], tg[c][r], 1e-5f);
}

TEST(SceneParser, MatrixIsColumnMajor) {
    const std::string m = "[1,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1]"; // a translation by (5,6,7)
    const Scene a =
        parse(R"({"objects": [{"primitive": "quad", "transform": {"matrix": )" + m + "}}]}");
    expectNear(apply(a.objects[0].transform, {1, 1, 1}), {6, 7, 8});
    // As a step among others: scale first (it is last), then the matrix.
    const Scene b = parse(R"({"objects": [{"primitive": "quad", "transform": [{"matrix": )" + m +
                          R"(}, {"scale": [2, 2, 2]}]}]})");
    expectNear(apply(b.objects[0].transform, {1, 1, 1}), {7, 8, 9});
}

// --- errors: JSON ---------------------------------------------------------------------------

TEST(SceneParserErrors, MalformedJsonGivesLineAndColumn) {
    expectError("{\n  \"shading\": \"phong\",\n  \"ambient\": [0.2, 0.2,, 0.2]\n}",
                "3:24: ", "malformed JSON");
    expectError("{\n  \"shading\": \"phong\"\n  \"ambient\": [0.2, 0.2, 0.2]\n}",
                "3:3: ", "malformed JSON");
    expectError("{\n  \"shading\": \"phong\",\n", "3:1: ", "malformed JSON");
    expectError("", "1:1: ", "malformed JSON");
    expectError("{\"shading\": \"flat\"} x", "1:21: ", "malformed JSON");
    expectError("{\n  \"shading\": \"fl", "2:17: ", "malformed JSON");
    expectError("{\n  \"shading\": tru }", "2:14: ", "malformed JSON");
    // Columns count characters, not bytes.
    expectError("{\"name\u00e9\u00e9\": x}", "1:12: ", "malformed JSON");
}

TEST(SceneParserErrors, HugeNumberNamesItsKey) {
    expectError("{\n  \"camera\": {\n    \"fovy\": 1e400\n  }\n}", "3:13: camera.fovy: ", "1e400");
    // Finite as a double, but not as the float it is stored in.
    expectError("{\n  \"camera\": {\n    \"far\": 1e39\n  }\n}",
                "3:12: camera.far: ", "not a finite number");
}

TEST(SceneParserErrors, DuplicateKey) {
    expectError("{\n  \"shading\": \"flat\",\n  \"shading\": \"phong\"\n}",
                "3:3: shading: ", "duplicate key (first given at 2:3)");
}

TEST(SceneParserErrors, TopLevelMustBeAnObject) {
    expectError("[1, 2]", "1:1: ", "expected an object at the top level, got an array");
}

// --- errors: keys and types -------------------------------------------------------------------

TEST(SceneParserErrors, ExactMessageOfTheContract) {
    const std::string text = R"({
  "objects": [
    { "primitive": "quad" },
    {
      "primitive": "cube",
      "material": {
        "diffuse": [1, 1, 1],
        "shininess": -3
      }
    }
  ]
})";
    EXPECT_EQ(errorOf(text),
              "scene.json:8:22: objects[1].material.shininess: must be >= 0, got -3");
}

TEST(SceneParserErrors, UnknownKeysAreNamedWithASuggestion) {
    expectError("{\n  \"camera\": {\n    \"fovy\": 60,\n    \"eyes\": [0, 0, 3]\n  }\n}",
                "4:5: camera.eyes: ", "unknown key \"eyes\"; did you mean \"eye\"?");
    expectError("{\n  \"objects\": [\n    {\"primitive\": \"quad\", \"materail\": {}}\n  ]\n}",
                "3:27: objects[0].materail: ", "did you mean \"material\"?");
    expectError(R"({"colour": 1})", "1:2: colour: ", "unknown key \"colour\"");
    expectError(R"({"zzz": 1})", "1:2: zzz: ", "valid here: version, camera");
    expectError(R"({"image": {"width": 8, "background": [0,0,0], "sample": 4}})",
                "1:47: image.sample: ", "did you mean \"samples\"?");
    expectError(R"({"lights": [{"position": [0,0,1], "colour": [1,1,1]}]})",
                "1:35: lights[0].colour: ", "did you mean \"color\"?");
}

TEST(SceneParserErrors, WrongTypes) {
    expectError("{\n  \"camera\": {\n    \"fovy\": \"60\"\n  }\n}",
                "3:13: camera.fovy: ", "expected a number, got a string");
    expectError(R"({"camera": []})", "1:12: camera: ", "expected an object, got an array");
    expectError(R"({"camera": {"eye": [0, 0]}})",
                "1:20: camera.eye: ", "expected 3 numbers, got 2");
    expectError(R"({"camera": {"eye": [0, null, 3]}})",
                "1:24: camera.eye[1]: ", "expected a number, got null");
    expectError(R"({"camera": {"eye": 3}})",
                "1:20: camera.eye: ", "expected an array of 3 numbers, got a number");
    expectError(R"({"two_sided": 1})", "1:15: two_sided: ", "expected true or false");
    expectError(R"({"cull_back_faces": "yes"})",
                "1:21: cull_back_faces: ", "expected true or false");
    expectError(R"({"lights": {}})", "1:12: lights: ", "expected an array, got an object");
    expectError(R"({"objects": [3]})", "1:14: objects[0]: ", "expected an object, got a number");
    expectError(R"({"shading": 2})", "1:13: shading: ", "expected a string, got a number");
    expectError(R"({"image": {"width": 10.5}})",
                "1:21: image.width: ", "expected an integer, got 10.5");
    expectError(R"({"objects": [{"mesh": 7}]})",
                "1:23: objects[0].mesh: ", "expected a string, got a number");
    expectError(R"({"objects": [{"primitive": "quad", "name": 1}]})",
                "1:44: objects[0].name: ", "expected a string");
}

TEST(SceneParserErrors, UnknownEnumValues) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {R"({"shading": "smooth"})", "1:13: shading: "},
        {R"({"camera": {"projection": "fisheye"}})", "1:27: camera.projection: "},
        {R"({"lights": [{"space": "object"}]})", "1:23: lights[0].space: "},
        {R"({"specular": "cook"})", "1:14: specular: "},
        {R"({"provoking_vertex": "middle"})", "1:22: provoking_vertex: "},
        {R"({"objects": [{"primitive": "cone"}]})", "1:28: objects[0].primitive: "},
        {R"({"objects": [{"primitive": "quad", "normals": "corner"}]})",
         "1:47: objects[0].normals: "},
        {R"({"objects": [{"primitive": "quad", "weighting": "mass"}]})",
         "1:49: objects[0].weighting: "},
    };
    for (const auto& [text, where] : cases)
        expectError(text, where, "unknown value");
    expectError(R"({"shading": "smooth"})",
                "1:13: ", "unknown value \"smooth\" (valid: none, flat, gouraud, phong)");
}

TEST(SceneParserErrors, VersionMustBeOne) {
    expectError(R"({"version": 2})", "1:13: version: ", "must be 1, got 2");
}

// --- errors: ranges -------------------------------------------------------------------------

TEST(SceneParserErrors, CameraRanges) {
    expectError(R"({"camera": {"fovy": 0}})", "1:21: camera.fovy: ", "(0, 180)");
    expectError(R"({"camera": {"fovy": 180}})", "1:21: camera.fovy: ", "got 180");
    expectError(R"({"camera": {"near": 0}})", "1:21: camera.near: ", "must be > 0");
    expectError(R"({"camera": {"near": -1, "far": 10}})", "1:21: camera.near: ", "must be > 0");
    expectError(R"({"camera": {"near": 1, "far": 1}})", "1:31: camera.far: ", "far must be > near");
    expectError(R"({"camera": {"near": 200}})", "1:21: camera.near: ", "far must be > near");
    expectError(R"({"camera": {"height": 0}})", "1:23: camera.height: ", "must be > 0");
    expectError(R"({"camera": {"up": [0, 0, 0]}})", "1:19: camera.up: ", "zero vector");
    expectError(R"({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})",
                "1:41: camera.target: ", "eye and target are the same point");
    expectError(R"({"camera": {"eye": [0, 0, 0]}})", "1:20: camera.eye: ", "same point");
    expectError(R"({"camera": {"eye": [0, 5, 0], "up": [0, 2, 0]}})",
                "1:37: camera.up: ", "parallel");
}

TEST(SceneParserErrors, ColorsMustNotBeNegative) {
    expectError(R"({"ambient": [0.2, -0.1, 0.2]})", "1:19: ambient[1]: ", "must be >= 0, got -0.1");
    expectError(R"({"lights": [{"color": [-1, 1, 1]}]})", "1:24: lights[0].color[0]: ", ">= 0");
    expectError(R"({"objects": [{"primitive": "quad", "material": {"specular": [1, 1, -2]}}]})",
                "1:68: objects[0].material.specular[2]: ", "must be >= 0, got -2");
    expectError(R"({"image": {"background": [0, 2, 0]}})",
                "1:30: image.background[1]: ", "must be <= 1");
}

TEST(SceneParserErrors, ImageRanges) {
    expectError(R"({"image": {"width": 0}})", "1:21: image.width: ", "must be in 1..16384, got 0");
    expectError(R"({"image": {"height": 16385}})", "1:22: image.height: ", "1..16384");
    expectError(R"({"image": {"samples": 0}})", "1:23: image.samples: ", "1..16");
    expectError(R"({"image": {"samples": 17}})", "1:23: image.samples: ", "1..16");
    expectError(R"({"image": {"width": 99999999999999999999}})", "1:21: image.width: ", "1..16384");
}

TEST(SceneParserErrors, Lights) {
    std::string nine = "{\"lights\": [\n";
    for (int i = 0; i < 9; ++i)
        nine += std::string("  {}") + (i < 8 ? ",\n" : "\n");
    nine += "]}";
    expectError(nine, "10:3: lights[8]: ", "too many lights: at most 8, got 9");
    std::string eight = "{\"lights\": [{}";
    for (int i = 1; i < 8; ++i)
        eight += ", {}";
    EXPECT_EQ(parse(eight + "]}").lights.size(), 8u);

    expectError("{\"lights\": [\n  {\"position\": [0, 0, 1],\n   \"direction\": [0, 1, 0]}\n]}",
                "3:4: lights[0].direction: ", "not both");
    expectError(R"({"lights": [{"direction": [0, 0, 0]}]})",
                "1:27: lights[0].direction: ", "zero vector");
    expectError(R"({"lights": [{"attenuation": [1, -0.5, 0]}]})",
                "1:33: lights[0].attenuation[1]: ", ">= 0");
    expectError(R"({"lights": [{"attenuation": [0, 0, 0]}]})",
                "1:29: lights[0].attenuation: ", "must not all be 0");
    expectError(R"({"lights": [{"attenuation": [1, 0]}]})",
                "1:29: lights[0].attenuation: ", "expected 3 numbers");
}

TEST(SceneParserErrors, ObjectNeedsExactlyOneSource) {
    expectError("{\"objects\": [\n  {\"normals\": \"face\"}\n]}",
                "2:3: objects[0]: ", "needs a \"primitive\" or a \"mesh\"");
    expectError("{\"objects\": [\n  {\"primitive\": \"cube\",\n   \"mesh\": \"tri.obj\"}\n]}",
                "3:4: objects[0].mesh: ", "not both");
}

TEST(SceneParserErrors, PrimitiveParameters) {
    expectError(R"({"objects": [{"primitive": "quad", "subdivisions": 0}]})",
                "1:52: objects[0].subdivisions: ", "must be in 1..1024, got 0");
    expectError(R"({"objects": [{"primitive": "icosphere", "subdivisions": 9}]})",
                "1:57: objects[0].subdivisions: ", "must be in 0..8");
    EXPECT_EQ(parse(R"({"objects": [{"primitive": "icosphere", "subdivisions": 0}]})")
                  .objects[0]
                  .spec.subdivisions,
              0);
    expectError(R"({"objects": [{"primitive": "sphere", "slices": 2}]})",
                "1:48: objects[0].slices: ", "3..2048");
    expectError(R"({"objects": [{"primitive": "sphere", "stacks": 1}]})",
                "1:48: objects[0].stacks: ", "2..2048");
    expectError(R"({"objects": [{"primitive": "torus", "rings": 2}]})",
                "1:46: objects[0].rings: ", "3..2048");
    expectError(R"({"objects": [{"primitive": "torus", "sides": 9999}]})",
                "1:46: objects[0].sides: ", "3..2048");
    expectError(R"({"objects": [{"primitive": "torus", "minor_radius": 0}]})",
                "1:53: objects[0].minor_radius: ", "must be > 0");
    expectError(R"({"objects": [{"primitive": "torus", "major_radius": -1}]})",
                "1:53: objects[0].major_radius: ", "must be > 0");
    expectError(R"({"objects": [{"primitive": "teapot", "tessellation": 0}]})",
                "1:54: objects[0].tessellation: ", "1..128");
    // A parameter of another primitive is an error, not silently ignored.
    triangleObj(false);
    expectError(R"({"objects": [{"primitive": "quad", "slices": 8}]})",
                "1:36: objects[0].slices: ", "does not apply to a quad (it takes: subdivisions)");
    expectError(R"({"objects": [{"primitive": "cube", "subdivisions": 2}]})",
                "1:36: objects[0].subdivisions: ", "does not apply to a cube (it takes none)");
    expectError(R"({"objects": [{"mesh": "tri.obj", "tessellation": 2}]})",
                "1:34: objects[0].tessellation: ", "does not apply to a mesh");
    expectError(R"({"objects": [{"primitive": "quad", "normals": "file"}]})",
                "1:47: objects[0].normals: ", "a primitive has no file normals");
}

TEST(SceneParserErrors, Transforms) {
    expectError("{\"objects\": [{\"primitive\": \"quad\", \"transform\": [\n"
                "  {\"translate\": [1, 0, 0], \"scale\": [2, 2, 2]}\n]}]}",
                "2:28: objects[0].transform[0].scale: ", "exactly one of");
    expectError("{\"objects\": [{\"primitive\": \"quad\", \"transform\": [\n"
                "  {\"translate\": [1, 0, 0]},\n  {}\n]}]}",
                "3:3: objects[0].transform[1]: ", "a step needs one of");
    expectError("{\"objects\": [{\"primitive\": \"quad\", \"transform\": [\n"
                "  {\"shear\": [1, 0, 0]}\n]}]}",
                "2:4: objects[0].transform[0].shear: ", "unknown key \"shear\"");
    expectError("{\"objects\": [{\"primitive\": \"quad\", \"transform\": [\n"
                "  {\"rotate\": [90, 0, 0, 0]}\n]}]}",
                "2:14: objects[0].transform[0].rotate: ", "axis");
    expectError("{\"objects\": [{\"primitive\": \"quad\", \"transform\": [\n"
                "  {\"rotate\": [90, 1, 0]}\n]}]}",
                "2:14: objects[0].transform[0].rotate: ", "expected 4 numbers, got 3");
    expectError("{\"objects\": [{\"primitive\": \"quad\", \"transform\": [\n"
                "  {\"scale\": [1, 0, 1]}\n]}]}",
                "2:13: objects[0].transform[0].scale: ", "scale factor of 0");
    expectError(R"({"objects": [{"primitive": "quad", "transform": {"matrix": [1, 2, 3]}}]})",
                "1:60: objects[0].transform.matrix: ", "expected 16 numbers, got 3");
    expectError(R"({"objects": [{"primitive": "quad", "transform": [{"matrix": "I"}]}]})",
                "1:61: objects[0].transform[0].matrix: ", "expected an array of 16 numbers");
    expectError(
        R"({"objects": [{"primitive": "quad", "transform": {"matrix": [0,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}}]})",
        "1:60: objects[0].transform.matrix: ", "singular");
    expectError(
        R"({"objects": [{"primitive": "quad", "transform": {"matrix": [1,0,0,1, 0,1,0,0, 0,0,1,0, 0,0,0,1]}}]})",
        "1:60: objects[0].transform.matrix: ", "affine");
    expectError(R"({"objects": [{"primitive": "quad", "transform": {"scale": [1, 1, 1]}}]})",
                "1:49: objects[0].transform: ",
                "must be a list of steps, e.g. [{\"translate\": [0, 1, 0]}");
    expectError(R"({"objects": [{"primitive": "quad", "transform": "identity"}]})",
                "1:49: objects[0].transform: ", "expected a list of steps");
    expectError(R"({"objects": [{"primitive": "quad", "transform": [[1, 0, 0]]}]})",
                "1:50: objects[0].transform[0]: ", "expected an object with one of");
}

// --- meshes ---------------------------------------------------------------------------------

TEST(SceneParser, MeshPathIsRelativeToTheSceneFile) {
    const fs::path sub = testDir() / "sub";
    fs::create_directories(sub / "models");
    writeFile(sub / "models" / "t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    writeFile(sub / "s.json", R"({"objects": [{"mesh": "models/t.obj"}]})");
    const Scene s = loadScene(sub / "s.json");
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(fs::weakly_canonical(s.objects[0].spec.mesh),
              fs::weakly_canonical(sub / "models" / "t.obj"));
    EXPECT_EQ(s.objects[0].mesh.triangleCount(), 1u);
    EXPECT_EQ(s.objects[0].mesh.normals.size(), 3u);
}

TEST(SceneParserErrors, MissingMeshNamesTheKeyAndTheFile) {
    const std::string message = errorOf(
        "{\"objects\": [\n  {\"primitive\": \"quad\"},\n  {\"mesh\": \"nowhere/bunny.obj\"}\n]}");
    EXPECT_EQ(message.rfind("scene.json:3:12: objects[1].mesh: file not found: ", 0), 0u)
        << message;
    EXPECT_NE(message.find("nowhere/bunny.obj"), std::string::npos) << message;
}

TEST(SceneParserErrors, FileNormalsWhenTheFileHasNone) {
    triangleObj(false);
    expectError("{\"objects\": [\n  {\"mesh\": \"tri.obj\", \"normals\": \"file\"}\n]}",
                "2:12: objects[0].mesh: ", "no normals");
    triangleObj(true);
    EXPECT_NO_THROW(parse(R"({"objects": [{"mesh": "tri_n.obj", "normals": "file"}]})"));
}

TEST(SceneParserErrors, MaterialOverridesTheFile) {
    triangleObj(false);
    const Scene s = parse(
        R"({"objects": [{"mesh": "tri.obj", "material": {"diffuse": [0, 1, 0], "shininess": 5}}]})");
    for (const glm::vec3& kd : s.objects[0].mesh.diffuse)
        expectNear(kd, {0, 1, 0});
    for (const float n : s.objects[0].mesh.shininess)
        EXPECT_FLOAT_EQ(n, 5.0f);
}

// --- files ----------------------------------------------------------------------------------

TEST(SceneLoader, ErrorsNameTheFileAsGiven) {
    const fs::path path = testDir() / "bad.json";
    writeFile(path, "{\n  \"image\": {\"samples\": 99}\n}\n");
    try {
        loadScene(path);
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path.string() + ":2:24: image.samples: ", 0), 0u)
            << e.what();
    }
}

TEST(SceneLoader, MissingFileIsAnIoError) {
    EXPECT_THROW(loadScene(testDir() / "does-not-exist.json"), IoError);
}

TEST(Scene, IsSceneFile) {
    EXPECT_TRUE(isSceneFile("a/b/scene.json"));
    EXPECT_TRUE(isSceneFile("SCENE.JSON"));
    EXPECT_TRUE(isSceneFile("x.Json"));
    EXPECT_FALSE(isSceneFile("bunny.obj"));
    EXPECT_FALSE(isSceneFile("json"));
    EXPECT_FALSE(isSceneFile("scene.json.obj"));
}

TEST(Scene, ShadingNames) {
    for (Shading s : {Shading::None, Shading::Flat, Shading::Gouraud, Shading::Phong})
        EXPECT_EQ(parseShading(toString(s)), s);
    EXPECT_STREQ(toString(Shading::Gouraud), "gouraud");
    try {
        parseShading("smooth");
        FAIL() << "no error";
    } catch (const UsageError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("smooth"), std::string::npos) << m;
        EXPECT_NE(m.find("none, flat, gouraud, phong"), std::string::npos) << m;
    }
}

TEST(Scene, DefaultSceneIsALitTeapotOnAFloor) {
    const Scene s = defaultScene();
    EXPECT_EQ(s.shading, Shading::Phong);
    expectNear(s.ambient, {0.2f, 0.2f, 0.2f});
    ASSERT_EQ(s.lights.size(), 1u);
    expectNear(s.lights[0].color, {1, 1, 1});
    ASSERT_EQ(s.objects.size(), 2u);
    const Object& floor = s.objects[0];
    const Object& pot = s.objects[1];
    EXPECT_EQ(floor.spec.primitive, Primitive::Quad);
    EXPECT_EQ(floor.spec.subdivisions, 1);
    EXPECT_EQ(pot.spec.primitive, Primitive::Teapot);
    for (const Object* o : {&floor, &pot}) {
        ASSERT_TRUE(o->spec.material.has_value());
        EXPECT_GT(o->spec.material->shininess, 0.0f);
        EXPECT_GT(o->spec.material->specular.x, 0.0f);
        EXPECT_FALSE(o->mesh.positions.empty());
        EXPECT_EQ(o->mesh.normals.size(), o->mesh.vertexCount());
    }
    // The floor faces up, lies under the teapot, and the light is close above the floor.
    const glm::vec3 up = glm::normalize(glm::mat3(floor.transform) * glm::vec3(0, 0, 1));
    expectNear(up, {0, 1, 0});
    const float floorY = apply(floor.transform, {0, 0, 0}).y;
    for (const glm::vec3& p : pot.mesh.positions)
        EXPECT_GE(apply(pot.transform, p).y, floorY - 1e-4f);
    EXPECT_GT(s.lights[0].position.y, floorY);
    EXPECT_LT(s.lights[0].position.y - floorY, 3.0f);
    // The camera looks at the teapot from above the floor.
    EXPECT_GT(s.camera.eye.y, floorY);
    EXPECT_GT(
        glm::dot(glm::normalize(s.camera.target - s.camera.eye), glm::normalize(-s.camera.eye)),
        0.95f);
}

// --- the locator ----------------------------------------------------------------------------

TEST(JsonLocator, MapsKeyPathsToWhereValuesAndKeysStart) {
    const std::string text = "{\n"
                             "  \"a\": {\"b\": [10, {\"c\": true}]},\n"
                             "  \"d\\u0065\": \"x\\\"y\"\n"
                             "}";
    const JsonLocator loc(text);
    EXPECT_FALSE(loc.syntaxError().has_value());
    EXPECT_FALSE(loc.duplicate().has_value());
    const auto at = [](const TextPosition& p) {
        return std::to_string(p.line) + ":" + std::to_string(p.column);
    };
    EXPECT_EQ(at(loc.value("")), "1:1");
    EXPECT_EQ(at(loc.key("a")), "2:3");
    EXPECT_EQ(at(loc.value("a")), "2:8");
    EXPECT_EQ(at(loc.value("a.b")), "2:14");
    EXPECT_EQ(at(loc.value("a.b[0]")), "2:15");
    EXPECT_EQ(at(loc.value("a.b[1].c")), "2:25");
    EXPECT_EQ(at(loc.key("a.b[1].c")), "2:20");
    EXPECT_EQ(at(loc.key("a.b[1]")), "2:19"); // an element has no key: its value
    EXPECT_EQ(at(loc.value("de")), "3:14");   // the key decoded as nlohmann decodes it
    EXPECT_EQ(loc.raw("a.b[0]"), "10");
    EXPECT_EQ(loc.raw("de"), "\"x\\\"y\"");
    // A path not in the text falls back to its nearest enclosing value.
    EXPECT_EQ(at(loc.value("a.b[1].missing")), "2:19");
    EXPECT_EQ(at(loc.value("zzz")), "1:1");
    EXPECT_EQ(loc.pathAt(loc.value("a.b[1].c").offset), "a.b[1].c");
    EXPECT_EQ(JsonLocator::parent("a.b[1].c"), "a.b[1]");
    EXPECT_EQ(JsonLocator::parent("a.b[1]"), "a.b");
    EXPECT_EQ(JsonLocator::parent("a"), "");
}

TEST(JsonLocator, StopsAtTheFirstSyntaxError) {
    const JsonLocator loc("{\"a\": 1,\n \"b\": [2, }");
    ASSERT_TRUE(loc.syntaxError().has_value());
    EXPECT_EQ(loc.position(*loc.syntaxError()).line, 2);
    EXPECT_EQ(loc.position(*loc.syntaxError()).column, 11);
    EXPECT_TRUE(loc.contains("b[0]"));
}

TEST(SceneParserErrors, EscapedKeysAreTheKeysTheyName) {
    expectError("{\"cam\\u0065ra\": {\"fovy\": -1}}", "1:26: camera.fovy: ", "(0, 180)");
}
