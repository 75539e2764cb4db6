// Every scene of the matrix rendered by the GPU (llvmpipe) and by the CPU reference renderer,
// in the four shading modes with face and vertex normals; the two must agree within
// Tolerance.h's image limits. Then both against SPEC §2 at chosen pixels, and `explain`
// against both.
#include "TestData.h"
#include "Tolerance.h"
#include "gl/GlTestUtil.h"

#include "llum/core/ImageCompare.h"
#include "llum/io/Png.h"
#include "llum/scene/SceneLoader.h"
#include "llum/soft/Explain.h"
#include "llum/soft/SoftRenderer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

using namespace llum;
using namespace llum::test;

namespace {

constexpr int SIZE = 128;
const char* BUNNY = "/usr/share/glmark2/models/bunny.obj";

Material testMaterial() {
    Material m;
    m.ambient = {0.3f, 0.2f, 0.1f};
    m.diffuse = {0.6f, 0.4f, 0.2f};
    m.specular = glm::vec3(0.5f);
    m.shininess = 20.0f;
    return m;
}

Light pointLight(glm::vec3 p, glm::vec3 color = glm::vec3(1)) {
    Light l;
    l.position = p;
    l.color = color;
    return l;
}

Object object(Primitive primitive, int subdivisions, glm::mat4 tg = glm::mat4(1)) {
    Object o;
    o.spec.primitive = primitive;
    o.spec.subdivisions = subdivisions;
    o.spec.material = testMaterial();
    o.transform = tg;
    return o;
}

Scene baseScene(std::vector<Object> objects, std::vector<Light> lights) {
    Scene s;
    s.camera.eye = {0.4f, 0.5f, 2.6f};
    s.image.width = s.image.height = SIZE;
    s.ambient = glm::vec3(0.2f);
    s.lights = std::move(lights);
    s.objects = std::move(objects);
    return s;
}

struct Case {
    const char* name;
    std::function<Scene()> make;
};

const std::vector<Case>& cases() {
    static const std::vector<Case> all = {
        {"QuadCloseLight1",
         [] {
             return baseScene({object(Primitive::Quad, 1)}, {pointLight({0.2f, -0.1f, 0.6f})});
         }},
        {"QuadCloseLight4",
         [] {
             return baseScene({object(Primitive::Quad, 4)}, {pointLight({0.2f, -0.1f, 0.6f})});
         }},
        {"QuadCloseLight16",
         [] {
             return baseScene({object(Primitive::Quad, 16)}, {pointLight({0.2f, -0.1f, 0.6f})});
         }},
        {"Sphere",
         [] {
             return baseScene({object(Primitive::Sphere, 1)}, {pointLight({1, 2, 3})});
         }},
        {"Icosphere",
         [] {
             return baseScene({object(Primitive::Icosphere, 2)}, {pointLight({-1, 1, 2})});
         }},
        {"NonUniformScale",
         [] {
             const glm::mat4 tg = glm::rotate(glm::scale(glm::mat4(1), {1.6f, 0.5f, 1.0f}),
                                              glm::radians(35.0f), glm::vec3(1, 1, 0));
             return baseScene({object(Primitive::Torus, 1, tg)}, {pointLight({1, 1.5f, 2})});
         }},
        {"TwoLights",
         [] {
             return baseScene({object(Primitive::Teapot, 1)},
                              {pointLight({2, 1, 2}, {1, 0.8f, 0.6f}),
                               pointLight({-2, 0.5f, 1}, {0.3f, 0.5f, 1})});
         }},
        {"EightLights",
         [] {
             std::vector<Light> ls;
             for (int i = 0; i < 8; ++i) {
                 const float a = glm::radians(45.0f * float(i));
                 ls.push_back(
                     pointLight({2 * std::cos(a), 2 * std::sin(a), 1.5f}, glm::vec3(0.25f)));
             }
             return baseScene({object(Primitive::Sphere, 1)}, ls);
         }},
        {"EyeSpaceLight",
         [] {
             Scene s = baseScene(
                 {object(Primitive::Cube, 1, glm::rotate(glm::mat4(1), 0.6f, glm::vec3(1, 2, 0)))},
                 {pointLight({0.3f, 0.3f, 0})});
             s.lights[0].space = Space::Eye;
             return s;
         }},
        {"Orthographic",
         [] {
             Scene s = baseScene({object(Primitive::Teapot, 1)}, {pointLight({1, 2, 2})});
             s.camera.projection = Projection::Orthographic;
             s.camera.height = 2.4f;
             return s;
         }},
        {"NearPlaneCutsTheFloor",
         [] {
             // A large floor under a low camera: the triangles under the eye cross the near
             // plane and are clipped.
             const glm::mat4 tg = glm::scale(
                 glm::rotate(glm::mat4(1), glm::radians(-90.0f), glm::vec3(1, 0, 0)), glm::vec3(6));
             Scene s = baseScene({object(Primitive::Quad, 3, tg)}, {pointLight({0, 0.4f, 0.5f})});
             s.camera.eye = {0, 0.3f, 1.0f};
             s.camera.target = {0, 0, -1};
             s.camera.near = 0.2f;
             return s;
         }},
        {"ExtensionsTwoSidedBlinnFirstVertexDirectional",
         [] {
             Scene s = baseScene(
                 {object(Primitive::Quad, 2,
                         glm::rotate(glm::mat4(1), glm::radians(120.0f), glm::vec3(0, 1, 0)))},
                 {pointLight({0.5f, 0.5f, 1.0f}), pointLight({0, 0, 0})});
             s.lights[0].attenuation = {1, 0.3f, 0.2f};
             s.lights[1].directional = true;
             s.lights[1].direction = {-1, 0.2f, -0.5f};
             s.twoSided = true;
             s.specular = SpecularModel::Blinn;
             s.provokingVertex = ProvokingVertex::First;
             return s;
         }},
        {"CulledBackFacesOfAnOpenTorusAndAQuadSeenFromBehind",
         [] {
             // The extension: a quad turned away (culled whole) in front of a torus seen
             // from above (its far inner side culled).
             Scene s = baseScene(
                 {object(Primitive::Quad, 2,
                         glm::translate(glm::mat4(1), glm::vec3(-0.5f, 0.3f, 0.6f)) *
                             glm::rotate(glm::mat4(1), glm::radians(160.0f), glm::vec3(0, 1, 0)) *
                             glm::scale(glm::mat4(1), glm::vec3(0.4f))),
                  object(Primitive::Torus, 0,
                         glm::rotate(glm::mat4(1), glm::radians(60.0f), glm::vec3(1, 0, 0)))},
                 {pointLight({0.5f, 0.8f, 1.5f})});
             s.cullBackFaces = true;
             return s;
         }},
        {"TeapotFromPatchesWelded",
         [] {
             // 800 `v` lines, 529 positions: the seams are welded (SPEC §3). Z up in the file.
             Object o;
             o.spec.mesh = std::filesystem::path(LLUM_TEST_DATA_DIR) / "teapot-patches.obj";
             o.transform = glm::rotate(glm::scale(glm::mat4(1), glm::vec3(0.4f)),
                                       glm::radians(-90.0f), glm::vec3(1, 0, 0));
             o.transform = glm::translate(glm::mat4(1), {0, -0.5f, 0}) * o.transform;
             return baseScene({o}, {pointLight({1.5f, 2, 2})});
         }},
        {"VertexColours",
         [] {
             // kd per vertex from the file (PLY red green blue, OBJ v x y z r g b).
             Object ply;
             ply.spec.mesh = std::filesystem::path(LLUM_TEST_DATA_DIR) / "colored.ply";
             ply.transform = glm::translate(glm::mat4(1), {-0.55f, 0, 0}) *
                             glm::rotate(glm::scale(glm::mat4(1), glm::vec3(0.5f)),
                                         glm::radians(30.0f), glm::vec3(0, 1, 0));
             Object obj;
             obj.spec.mesh = std::filesystem::path(LLUM_TEST_DATA_DIR) / "colored.obj";
             obj.transform = glm::translate(glm::mat4(1), {0.55f, 0, 0}) *
                             glm::rotate(glm::scale(glm::mat4(1), glm::vec3(0.5f)),
                                         glm::radians(-30.0f), glm::vec3(1, 0, 0));
             return baseScene({ply, obj}, {pointLight({0.3f, 0.4f, 1.2f})});
         }},
        {"Bunny",
         [] {
             Object o;
             o.spec.mesh = BUNNY;
             buildObject(o);
             Scene s = sceneForObject(std::move(o));
             s.image.width = s.image.height = 160;
             return s;
         }},
    };
    return all;
}

struct Param {
    std::size_t scene;
    Shading shading;
    NormalsMode normals;
};

using MatrixParam = std::tuple<std::size_t, Shading, NormalsMode>;

Param toParam(const MatrixParam& t) {
    return {std::get<0>(t), std::get<1>(t), std::get<2>(t)};
}

std::string paramName(const testing::TestParamInfo<MatrixParam>& info) {
    const Param p = toParam(info.param);
    return std::string(cases()[p.scene].name) + "_" + toString(p.shading) +
           (p.normals == NormalsMode::Face ? "_face" : "_vertex");
}

Scene build(const Param& p) {
    Scene s = cases()[p.scene].make();
    s.shading = p.shading;
    for (Object& o : s.objects) {
        o.spec.normals = p.normals;
        buildObject(o);
    }
    return s;
}

void keepForFailure(const std::string& name, const Image& gpu, const Image& cpu,
                    const Image& diff) {
    const char* out = std::getenv("LLUM_TEST_OUT");
    const auto dir = std::filesystem::path(out ? out : LLUM_TEST_OUT_DIR) / "crosscheck-failures";
    std::filesystem::create_directories(dir);
    writePng(gpu, dir / (name + "-gpu.png"));
    writePng(cpu, dir / (name + "-cpu.png"));
    writePng(diff, dir / (name + "-diff.png"));
    std::printf("images kept in %s\n", dir.string().c_str());
}

class CrossCheck : public testing::TestWithParam<MatrixParam> {};

} // namespace

TEST_P(CrossCheck, GpuAndCpuAgree) {
    const Param p = toParam(GetParam());
    if (cases()[p.scene].name == std::string("Bunny"))
        LLUM_REQUIRE_TEST_DATA(BUNNY, "glmark2-data");
    const Scene s = build(p);
    const Image gpu = render(s);
    const Image cpu = SoftRenderer().render(s);
    const ImageComparison c = compareImages(gpu, cpu, IMAGE_MAX_DIFF);
    std::printf("max diff %d/255, %zu pixels over %d/255, mean %.4f\n", c.maxDiff, c.pixelsOver,
                IMAGE_MAX_DIFF, c.meanDiff);
    EXPECT_LE(c.fractionOver, IMAGE_MAX_FRACTION) << c.pixelsOver << " pixels over";
    EXPECT_LE(c.maxDiff, IMAGE_HARD_MAX_DIFF);
    // Not an empty picture: the comparison means something.
    std::size_t lit = 0;
    for (std::size_t i = 0; i < cpu.pixels.size(); i += 4)
        lit += cpu.pixels[i] || cpu.pixels[i + 1] || cpu.pixels[i + 2];
    EXPECT_GT(lit, std::size_t(cpu.width * cpu.height / 20));
    if (testing::Test::HasFailure())
        keepForFailure(paramName({GetParam(), 0}), gpu, cpu, c.heatMap);
}

INSTANTIATE_TEST_SUITE_P(Matrix, CrossCheck,
                         testing::Combine(testing::Range<std::size_t>(0, cases().size()),
                                          testing::Values(Shading::None, Shading::Flat,
                                                          Shading::Gouraud, Shading::Phong),
                                          testing::Values(NormalsMode::Vertex, NormalsMode::Face)),
                         paramName);

namespace {

// SPEC §2 where pixel (x, y) sees the quad, per fragment (phong).
glm::vec3 phongAtPixel(const Scene& s, int x, int y, bool& inside) {
    QuadHit hit;
    inside = hitQuad(s, s.objects[0], x, y, hit) && std::abs(hit.local.x) < 0.97f &&
             std::abs(hit.local.y) < 0.97f;
    const glm::mat4 view = glm::lookAt(s.camera.eye, s.camera.target, s.camera.up);
    const glm::vec3 P = glm::vec3(view * glm::vec4(hit.world, 1));
    const glm::vec3 N = glm::normalize(glm::mat3(view) * quadWorldNormal(s.objects[0]));
    return specFormula(P, N, *s.objects[0].spec.material, s.ambient, lightsInEye(s));
}

} // namespace

TEST(CrossCheck, BothRenderersFollowTheFormulaAtChosenPixels) {
    Scene s = quadScene(101, 1, {0.2f, -0.1f, 0.6f});
    s.objects[0].transform = glm::rotate(glm::mat4(1), glm::radians(30.0f), glm::vec3(1, 0.4f, 0));
    const Image gpu = render(s), cpu = SoftRenderer().render(s);
    int checked = 0;
    for (int y = 4; y < 101; y += 8)
        for (int x = 4; x < 101; x += 8) {
            bool inside = false;
            const glm::ivec3 expected = to8bit(phongAtPixel(s, x, y, inside));
            if (!inside)
                continue;
            for (const Image* img : {&gpu, &cpu}) {
                const glm::ivec3 got = pixel(*img, x, y);
                for (int c = 0; c < 3; ++c)
                    EXPECT_LE(std::abs(got[c] - expected[c]), PIXEL_FORMULA_TOLERANCE)
                        << (img == &gpu ? "gpu" : "cpu") << " pixel " << x << "," << y;
            }
            ++checked;
        }
    EXPECT_GT(checked, 60);
}

TEST(CrossCheck, ExplainGivesThePixelBothRenderersWrote) {
    for (std::size_t i : {std::size_t(0), std::size_t(5), std::size_t(11)}) {
        for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
            const Scene s = build({i, sh, NormalsMode::Vertex});
            const Image gpu = render(s), cpu = SoftRenderer().render(s);
            for (auto [x, y] : {std::pair{64, 64}, std::pair{40, 70}, std::pair{90, 50}}) {
                const PixelExplanation e = explainPixel(s, x, y);
                SCOPED_TRACE(testing::Message() << cases()[i].name << " " << toString(sh)
                                                << " pixel " << x << "," << y);
                EXPECT_EQ(e.rgba8, cpu.at(x, y));
                const glm::u8vec4 g = gpu.at(x, y);
                // The GPU's float arithmetic differs from the C++'s in the last bits: the same
                // per-channel limit as the image comparison.
                for (int c = 0; c < 3; ++c)
                    EXPECT_LE(std::abs(int(g[c]) - int(e.rgba8[c])), IMAGE_MAX_DIFF) << c;
            }
        }
    }
}
