// The viewer's "yours" side leaves out the back faces that cannot be seen, as GlRenderer's
// exact culling does (StudentProgram::render with a geometry version): only once the
// student's gl_Position, captured by transform feedback, is the camera's projection of every
// vertex in that view, and never for a fragment shader that discards or writes its depth.
// Every image here is the student's program's whole draw (a render without a geometry
// version draws every triangle), byte for byte: the course's student-style pairs (correct and
// with mistakes) on glmark2's bunny and closed primitives, from random views, sizes and
// mirroring TGs; a projection of the student's own (depth turned round, the view left out), or
// a discard, draws every triangle.
#include "TestData.h"
#include "check/CheckInternal.h"
#include "llum/check/StudentProgram.h"
#include "llum/core/Primitives.h"
#include "llum/core/SurfaceFacts.h"
#include "llum/gl/ExactCulling.h"
#include "llum/scene/SceneLoader.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <regex>
#include <string>
#include <vector>

using namespace llum;
using namespace llum::check;
namespace fs = std::filesystem;

namespace {

const char* const BUNNY = "/usr/share/glmark2/models/bunny.obj";

ShaderPair pairOf(const std::string& name) {
    const fs::path d = fs::path(LLUM_TEST_DATA_DIR) / "check" / name;
    return readShaderPair(d / "student.vert", d / "student.frag");
}

Object primitive(const std::string& name) {
    Object o;
    o.spec.primitive = findPrimitive(name);
    o.spec.normals = NormalsMode::Vertex;
    Material m;
    m.ambient = {0.3f, 0.2f, 0.1f};
    m.diffuse = {0.6f, 0.4f, 0.2f};
    m.specular = glm::vec3(0.5f);
    m.shininess = 20.0f;
    o.spec.material = m;
    buildObject(o);
    return o;
}

std::vector<Scene> framedScenes() {
    std::vector<Scene> out;
    for (const char* name : {"sphere", "torus", "cube", "teapot"}) // the teapot is open
        out.push_back(sceneForObject(primitive(name)));
    if (llum::test::haveTestData(BUNNY, "glmark2-data")) {
        Object o;
        o.spec.mesh = BUNNY;
        buildObject(o);
        out.push_back(sceneForObject(std::move(o)));
    }
    return out;
}

// A random view of a framed scene: the eye anywhere from 1.2 to 4 times the framing's
// distance, any size from 97x71 to 640x480, the light moved, and one view in four with a TG
// that stretches or mirrors.
Scene randomView(Scene s, std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), d(1.2f, 4.0f);
    glm::vec3 dir;
    do
        dir = {u(rng), u(rng), u(rng)};
    while (glm::length(dir) < 0.2f || glm::length(dir) > 1.0f);
    dir = glm::normalize(dir);
    const glm::vec3 target = s.camera.target;
    s.camera.eye = target + dir * glm::length(s.camera.eye - target) * d(rng) * 0.5f;
    if (std::abs(dir.y) > 0.9f)
        s.camera.up = {0, 0, 1};
    s.image.width = 97 + int(std::uniform_int_distribution<int>(0, 543)(rng));
    s.image.height = 71 + int(std::uniform_int_distribution<int>(0, 409)(rng));
    if (!s.lights.empty())
        s.lights[0].position = target + glm::vec3(u(rng), u(rng), u(rng)) * 5.0f;
    if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) {
        const glm::vec3 scale(u(rng) < 0.0f ? -1.0f : 1.0f, 0.5f + 0.5f * std::abs(u(rng)), 1.0f);
        for (Object& o : s.objects)
            o.transform = glm::translate(glm::mat4(1.0f), target) *
                          glm::scale(glm::mat4(1.0f), scale) *
                          glm::translate(glm::mat4(1.0f), -target) * o.transform;
    }
    return s;
}

std::size_t triangles(const Scene& s) {
    std::size_t n = 0;
    for (const Object& o : s.objects)
        n += o.mesh.indices.size() / 3;
    return n;
}

// Whether GlRenderer's exact culling would leave back faces of every object out in this view.
bool referenceCulls(const Scene& s) {
    for (const Object& o : s.objects) {
        bool mirrored = false;
        if (!gl::backFacesHidden(surfaceFacts(o.mesh), o.transform, s.camera.view(), s.camera,
                                 mirrored))
            return false;
    }
    return true;
}

struct Outcome {
    int views = 0, differing = 0, culled = 0, predicted = 0, unlike = 0;
};

// `views` random views of every framed scene, each drawn culled (geometry version 1) and
// whole (no version); a flag image back from llum check's child process: per view, red 255
// when the bytes are the same, green 255 when fewer triangles were drawn, blue 255 when the
// whole draw drew them all, alpha 255 when GlRenderer's culling would leave some out.
Outcome drawBothWays(const ShaderPair& pair, int views) {
    const std::vector<Scene> scenes = framedScenes();
    ChildJob job;
    job.count = int(scenes.size());
    job.setup = [] { return std::string(); };
    job.draw = [&](int i) {
        std::mt19937 rng(1234u + unsigned(i));
        StudentProgram program(pair, CheckOptions{});
        Image flags(views, 1);
        for (int v = 0; v < views; ++v) {
            const Scene s = randomView(scenes[std::size_t(i)], rng);
            const Image culled = program.render(s, 1 + std::uint64_t(v));
            const bool fewer = program.drawnTriangles() < triangles(s);
            const Image whole = program.render(s);
            const bool all = program.drawnTriangles() == triangles(s);
            flags.set(v, 0,
                      glm::u8vec4(culled.pixels == whole.pixels ? 255 : 0, fewer ? 255 : 0,
                                  all ? 255 : 0, referenceCulls(s) ? 255 : 0));
        }
        return flags;
    };
    const ChildOutcome o = runInChildren(job, 240.0);
    EXPECT_TRUE(o.setupError.empty()) << o.setupError;
    Outcome out;
    for (int i = 0; i < job.count; ++i) {
        const ChildImage& c = o.images[std::size_t(i)];
        EXPECT_EQ(c.status, ProbeStatus::Pass) << c.reason;
        if (c.status != ProbeStatus::Pass)
            continue;
        int culled = 0;
        for (int v = 0; v < views; ++v)
            culled += c.image.at(v, 0).g == 255;
        int predicted = 0;
        for (int v = 0; v < views; ++v)
            predicted += c.image.at(v, 0).a == 255;
        std::printf("  scene %d: %d of %d views culled (GlRenderer: %d)\n", i, culled, views,
                    predicted);
        for (int v = 0; v < views; ++v) {
            ++out.views;
            out.differing += c.image.at(v, 0).r != 255;
            out.culled += c.image.at(v, 0).g == 255;
            out.predicted += c.image.at(v, 0).a == 255;
            out.unlike += c.image.at(v, 0).g == 255 && c.image.at(v, 0).a != 255;
            EXPECT_EQ(c.image.at(v, 0).b, 255) << "view " << v << ": the whole draw left some out";
        }
    }
    return out;
}

ShaderPair edited(ShaderPair p, const std::string& vertexFrom, const std::string& vertexTo,
                  const std::string& fragmentFrom = "", const std::string& fragmentTo = "") {
    const auto replace = [](std::string& text, const std::string& from, const std::string& to) {
        const std::size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
    };
    if (!vertexFrom.empty())
        replace(p.vertexText, vertexFrom, vertexTo);
    if (!fragmentFrom.empty())
        replace(p.fragmentText, fragmentFrom, fragmentTo);
    return p;
}

} // namespace

TEST(StudentCulling, TheCoursesPairsDrawTheSameBytesWithFewerTriangles) {
    // A correct per-fragment and per-vertex pair, and pairs with mistakes that draw something
    // else than the reference (the light not in SCO; two mistakes at once): whatever the
    // colours, the pixels are the whole draw's.
    for (const char* name : {"phong", "gouraud", "light-not-in-eye-space", "two-mistakes"}) {
        SCOPED_TRACE(name);
        // LLUM_STUDENT_CULLING_VIEWS=N: N views of each scene (10 in CI).
        const char* env = std::getenv("LLUM_STUDENT_CULLING_VIEWS");
        const Outcome o = drawBothWays(pairOf(name), env ? std::max(1, std::atoi(env)) : 10);
        std::printf("%s: %d of %d views differ, %d culled (GlRenderer: %d)\n", name, o.differing,
                    o.views, o.culled, o.predicted);
        EXPECT_EQ(o.differing, 0);
        EXPECT_GE(o.views, 40) << "the bunny is missing (glmark2-data)?";
        // Culled only where GlRenderer culls (where it does, a mesh of few triangles, the cube,
        // may keep them all: each back face is near a front one).
        EXPECT_EQ(o.unlike, 0);
        EXPECT_GE(o.culled, o.views / 2);
    }
}

TEST(StudentCulling, AProjectionOfTheStudentsOwnDrawsEveryTriangle) {
    // Depth turned round: the far side wins the depth test, and leaving the back faces out
    // would show the front instead; the view left out of gl_Position: not the camera's
    // projection. Both draw every triangle (and the same bytes as the whole draw).
    const ShaderPair phong = pairOf("phong");
    const std::string position = "gl_Position = proj * VSCO;";
    for (const ShaderPair& p :
         {edited(phong, position, position + " gl_Position.z = -gl_Position.z;"),
          edited(phong, position, "gl_Position = proj * TG * vec4(vertex, 1.0);")}) {
        const Outcome o = drawBothWays(p, 4);
        EXPECT_EQ(o.differing, 0);
        EXPECT_EQ(o.culled, 0);
        EXPECT_GE(o.predicted, 8); // where the student's program drew the camera's projection
    }
}

TEST(StudentCulling, AFragmentShaderThatDiscardsOrWritesDepthDrawsEveryTriangle) {
    // Either can show a back face through a front one.
    const ShaderPair phong = pairOf("phong");
    const std::regex mainStart(R"(void\s+main\s*\(\s*\)\s*\{)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(phong.fragmentText, m, mainStart));
    const std::string start = m.str();
    for (const std::string& body : {std::string(" if (gl_FragCoord.x < 40.0) discard;"),
                                    std::string(" gl_FragDepth = 1.0 - gl_FragCoord.z;")}) {
        const Outcome o = drawBothWays(edited(phong, "", "", start, start + body), 4);
        EXPECT_EQ(o.differing, 0);
        EXPECT_EQ(o.culled, 0);
        EXPECT_GE(o.predicted, 8);
    }
}
