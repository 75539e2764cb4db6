// The trace (llum/check/Trace.h): the student's values at a pixel from instrumented copies of the
// student's own program on the driver. Exact: the traced colour is the drawn pixel, bit for
// bit in float and byte for byte in the image, for every pair and pixel here; and the values
// at the centre of a known quad are the ones computed here by hand.
#include "check/CheckTestUtil.h"
#include "llum/gl/Context.h"

#include "llum/check/Trace.h"
#include "llum/core/Error.h"
#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"
#include "llum/io/Png.h"
#include "llum/glsl/GlslEs.h"
#include "llum/soft/Explain.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

using namespace llum;
using namespace llum::check;
namespace fs = std::filesystem;

namespace {

ShaderPair pairIn(const fs::path& dir) {
    return readShaderPair(dir / "student.vert", dir / "student.frag");
}
fs::path data(const std::string& rel) {
    return fs::path(LLUM_TEST_DATA_DIR) / rel;
}

// The last value of `name` traced at `line` (nullptr if none).
const TracedValue* valueAt(const StageTrace& s, const std::string& name, int line = 0) {
    const TracedValue* found = nullptr;
    for (const TracedValue& v : s.values)
        if (v.name == name && (line == 0 || v.line == line))
            found = &v;
    return found;
}

void expectNear(const TracedValue* v, std::vector<float> want, const char* what) {
    ASSERT_NE(v, nullptr) << what;
    ASSERT_EQ(v->components.size(), want.size()) << what;
    for (std::size_t i = 0; i < want.size(); ++i)
        EXPECT_NEAR(v->components[i], want[i], 2e-6) << what << "[" << i << "]";
}

// The unit quad z = 0 facing the camera at (0, 0, 3); one light at (1, 2, 2) in SCA, white;
// ambient 0.2; ka 0.2, kd (0.8, 0.35, 0.2), ks 0.7, n 20. At the centre pixel of a 65 x 65
// image P = (0, 0, 0) in SCA, (0, 0, -3) in SCO; N = (0, 0, 1); L = (1, 2, 2) / 3; N.L = 2/3;
// R = reflect(-L, N) = (-1, -2, 2) / 3; v = (0, 0, 1); R.v = 2/3.
Scene quadScene() {
    Scene s;
    s.image.width = s.image.height = 65;
    s.camera.eye = {0, 0, 3};
    s.ambient = glm::vec3(0.2f);
    Light l;
    l.position = {1, 2, 2};
    l.color = glm::vec3(1.0f);
    s.lights = {l};
    Object o;
    o.mesh = makeQuad(1);
    computeVertexNormals(o.mesh, Weighting::Uniform);
    o.mesh.setMaterial(Material{glm::vec3(0.2f), {0.8f, 0.35f, 0.2f}, glm::vec3(0.7f), 20.0f});
    s.objects.push_back(o);
    return s;
}

const float third = 1.0f / 3.0f;
glm::vec3 quadColour() {
    const float nl = 2.0f / 3.0f, spec = 0.7f * std::pow(2.0f / 3.0f, 20.0f);
    return glm::vec3(0.04f) + glm::vec3(0.8f, 0.35f, 0.2f) * nl + glm::vec3(spec);
}

} // namespace

TEST(TraceGL, TheValuesAtTheQuadsCentreAreTheHandComputedOnes) {
    gl::HeadlessContext context;
    const Scene scene = quadScene();
    const glm::vec3 want = quadColour();
    {
        const ShaderPair pair = pairIn(data("check/phong"));
        Tracer tracer(pair, CheckOptions{});
        const PixelTrace t = tracer.trace(scene, 32, 32);
        ASSERT_TRUE(t.covered);
        EXPECT_TRUE(t.matches) << t.mismatch;
        expectNear(valueAt(t.fragment, "L", 47), {third, 2 * third, 2 * third}, "phong L");
        expectNear(valueAt(t.fragment, "focusSCO", 46), {1, 2, -1, 1}, "phong focusSCO");
        expectNear(valueAt(t.fragment, "R", 35), {-third, -2 * third, 2 * third}, "phong R");
        expectNear(valueAt(t.fragment, "V", 36), {0, 0, 1}, "phong V");
        expectNear(valueAt(t.fragment, "shine", 39), {std::pow(2.0f / 3.0f, 20.0f)}, "shine");
        expectNear(valueAt(t.fragment, "FragColor", 48), {want.r, want.g, want.b, 1}, "colour");
        EXPECT_EQ(valueAt(t.fragment, "L", 47)->matches, "L (SCO)");
        EXPECT_EQ(valueAt(t.fragment, "R", 35)->matches, "R (SCO)");
        EXPECT_EQ(t.departure, -1);
        // The vertex stage at the three corners: each VSCO is its corner in SCO.
        for (int k = 0; k < 3; ++k) {
            const TracedValue* v = valueAt(t.vertex[std::size_t(k)], "VSCO", 26);
            ASSERT_NE(v, nullptr);
            EXPECT_FLOAT_EQ(std::abs(v->components[0]), 1.0f);
            EXPECT_FLOAT_EQ(v->components[2], -3.0f);
            EXPECT_EQ(v->matches, "P (SCO) (xyz)");
        }
    }
    {
        const ShaderPair pair = pairIn(data("trace/phong-interruptor"));
        Tracer tracer(pair, CheckOptions{});
        const PixelTrace t = tracer.trace(scene, 32, 32);
        if (std::getenv("LLUM_TRACE_PRINT"))
            std::printf("%s\n", traceText(t, pair).c_str());
        ASSERT_TRUE(t.covered);
        EXPECT_TRUE(t.matches) << t.mismatch;
        // modeLlum is no role: llum reads that the light's position is used under
        // modeLlum == 0 and sets it so (the scene light's branch): posF = (1, 2, -1) in SCO,
        // L = (1, 2, 2) / 3 and the out parameter d = 3.
        expectNear(valueAt(t.fragment, "posF", 44), {1, 2, -1}, "posF in SCO");
        expectNear(valueAt(t.fragment, "L", 22), {third, 2 * third, 2 * third}, "L");
        expectNear(valueAt(t.fragment, "d", 49), {3}, "dist");
        expectNear(valueAt(t.fragment, "NL", 27), {2 * third}, "N.L");
        ASSERT_FALSE(t.fragment.notes.empty());
        EXPECT_EQ(t.fragment.notes[0].rfind("modeLlum = 0: the value under which the light "
                                            "posFocus is read (frag:44",
                                            0),
                  0u)
            << t.fragment.notes[0];
        // --set modeLlum=1: the camera light's branch (posF = 0), L = (0, 0, 3) / 3, d = 3;
        // the scene light's line never ran.
        CheckOptions camera;
        camera.set["modeLlum"] = {1};
        Tracer cameraLight(pair, camera);
        const PixelTrace u = cameraLight.trace(scene, 32, 32);
        EXPECT_TRUE(u.matches) << u.mismatch;
        expectNear(valueAt(u.fragment, "posF", 46), {0, 0, 0}, "posF");
        expectNear(valueAt(u.fragment, "L", 22), {0, 0, 1}, "L / dist");
        expectNear(valueAt(u.fragment, "d", 49), {3}, "out dist");
        expectNear(valueAt(u.fragment, "NL", 27), {1}, "N.L");
        bool sceneBranchReached = false;
        for (const TracedValue& v : u.fragment.values)
            sceneBranchReached = sceneBranchReached || (v.line == 44 && v.name == "posF");
        EXPECT_FALSE(sceneBranchReached);
        expectNear(valueAt(t.fragment, "FragColor"), {want.r, want.g, want.b, 1}, "colour");
    }
    {
        const ShaderPair pair = pairIn(data("trace/gouraud-dos-focus"));
        Tracer tracer(pair, CheckOptions{});
        const PixelTrace t = tracer.trace(scene, 32, 32);
        if (std::getenv("LLUM_TRACE_PRINT"))
            std::printf("%s\n", traceText(t, pair).c_str());
        ASSERT_TRUE(t.covered);
        EXPECT_TRUE(t.matches) << t.mismatch;
        // At a corner (±1, ±1, 0): Lcam = normalize(-(±1, ±1, -3)) and the scene light's
        // L = normalize((1, 2, -1) - (±1, ±1, -3)).
        for (int k = 0; k < 3; ++k) {
            const StageTrace& s = t.vertex[std::size_t(k)];
            const TracedValue* vert = valueAt(s, "vertSCO", 51);
            ASSERT_NE(vert, nullptr);
            const glm::vec3 p(vert->components[0], vert->components[1], vert->components[2]);
            const glm::vec3 lcam = glm::normalize(-p);
            const glm::vec3 l = glm::normalize(glm::vec3(1, 2, -1) - p);
            expectNear(valueAt(s, "Lcam", 57), {lcam.x, lcam.y, lcam.z}, "Lcam");
            expectNear(valueAt(s, "L", 56), {l.x, l.y, l.z}, "L");
            // Difus() is called twice per corner: two executions of its return.
            int difus = 0;
            for (const TracedValue& v : s.values)
                difus += v.name == "return Difus()";
            EXPECT_EQ(difus, 2);
        }
    }
}

TEST(TraceGL, EveryPairMatchesTheDrawnPixelBitForBitAtSeveralPixels) {
    gl::HeadlessContext context;
    Scene scene = probeScenes(64).front().second;
    std::vector<fs::path> pairs;
    for (const char* dir : {"check", "trace"})
        for (const auto& e : fs::directory_iterator(data(dir)))
            if (fs::exists(e.path() / "student.frag"))
                pairs.push_back(e.path());
    std::sort(pairs.begin(), pairs.end());
    int traced = 0, covered = 0;
    for (const fs::path& dir : pairs) {
        const std::string name = dir.filename().string();
        if (name == "infinite-loop") // loops at every pixel: in-process it would never end
            continue;
        ShaderPair pair;
        try {
            pair = pairIn(dir);
        } catch (const Error&) {
            continue; // not a readable pair (the wrong way round on purpose)
        }
        std::unique_ptr<Tracer> tracer;
        try {
            tracer = std::make_unique<Tracer>(pair, CheckOptions{});
        } catch (const GlError&) {
            continue; // a compile or link error: nothing to trace
        }
        for (const auto& [x, y] : std::vector<std::pair<int, int>>{
                 {32, 32}, {20, 24}, {44, 40}, {28, 50}, {50, 14}, {2, 2}}) {
            const PixelTrace t = tracer->trace(scene, x, y);
            ++traced;
            covered += t.covered;
            EXPECT_TRUE(t.matches) << name << " at " << x << "," << y << ":" << t.mismatch;
        }
    }
    EXPECT_GE(traced, 6 * 40);
    EXPECT_GE(covered, 4 * 40); // (2, 2) and (50, 14) are the background
    EXPECT_LE(covered, traced - 2 * 40);
}

TEST(TraceGL, ATraceStatesWhatItDidNotTrace) {
    gl::HeadlessContext context;
    const ShaderPair pair = pairIn(data("check/phong"));
    Tracer tracer(pair, CheckOptions{});
    const PixelTrace t = tracer.trace(quadScene(), 0, 0); // a corner: the background
    EXPECT_FALSE(t.covered);
    EXPECT_TRUE(t.matches);
    const std::string text = traceText(t, pair);
    EXPECT_NE(text.find("no fragment of the program there"), std::string::npos) << text;
    EXPECT_THROW(tracer.trace(quadScene(), 65, 0), UsageError);
}

TEST(TraceGL, ExplainWithShadersPrintsTheTraceBesideTheReference) {
    const std::string scene = data("scenes/quad-close-light.json").string();
    const std::string pair = data("trace/phong-interruptor/student.vert").string() + " " +
                             data("trace/phong-interruptor/student.frag").string();
    auto run = [](const std::string& command, int& status) {
        std::string out;
        FILE* p = popen(command.c_str(), "r");
        char buf[4096];
        while (p && fgets(buf, sizeof buf, p))
            out += buf;
        status = p ? pclose(p) : -1;
        return out;
    };
    int status = 0;
    const std::string text = run(std::string(LLUM_BINARY) + " explain " + scene +
                                     " --pixel 100,100 --set modeLlum=0 --shaders " + pair,
                                 status);
    EXPECT_EQ(status, 0);
    EXPECT_NE(text.find("   49 |     calculaL(posF, L, d);\n      |   d = "), std::string::npos)
        << text;
    EXPECT_NE(text.find("= L (SCO)"), std::string::npos);
    EXPECT_NE(text.find("matches the drawn pixel: bit for bit in float"), std::string::npos);
    EXPECT_NE(text.find("the reference (llum's own pipeline):"), std::string::npos);
    const std::string json = run(std::string(LLUM_BINARY) + " explain " + scene +
                                     " --pixel 100,100 --json --shaders " + pair,
                                 status);
    EXPECT_EQ(status, 0);
    EXPECT_NE(json.find("\"matches_drawn_pixel\": true"), std::string::npos) << json;
    EXPECT_NE(json.find("\"reference\": {"), std::string::npos);
    // A pair that does not compile: one error line, exit 1.
    const std::string bad =
        run(std::string(LLUM_BINARY) + " explain " + scene + " --pixel 1,1 --shaders " +
                data("check/compile-error/student.vert").string() + " " +
                data("check/compile-error/student.frag").string() + " 2>&1",
            status);
    EXPECT_EQ(WEXITSTATUS(status), 1) << bad;
    EXPECT_EQ(bad.rfind("llum: error:", 0), 0u) << bad;
}

TEST(TraceGL, AWatchedVariableIsTheTracedValueAtEveryPixel) {
    gl::HeadlessContext context;
    const ShaderPair pair = pairIn(data("check/phong"));
    Tracer tracer(pair, CheckOptions{});
    const Scene scene = quadScene();
    const WatchImage l = tracer.watch(scene, "L");
    const WatchImage shine = tracer.watch(scene, "shine", 39);
    EXPECT_TRUE(l.vector);
    EXPECT_FALSE(shine.vector);
    EXPECT_GT(l.covered, std::size_t(65 * 65 / 4));
    EXPECT_EQ(l.covered, shine.covered);
    for (const auto& [x, y] : std::vector<std::pair<int, int>>{{32, 32}, {20, 40}, {45, 25}}) {
        const PixelTrace t = tracer.trace(scene, x, y);
        ASSERT_TRUE(t.covered);
        const TracedValue* L = valueAt(t.fragment, "L", 47);
        const TracedValue* s = valueAt(t.fragment, "shine", 39);
        ASSERT_NE(L, nullptr);
        ASSERT_NE(s, nullptr);
        const glm::vec4 wl = l.values[std::size_t(y) * 65 + std::size_t(x)];
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(wl[c], L->components[std::size_t(c)]) << x << "," << y; // the same bits
        EXPECT_EQ(shine.values[std::size_t(y) * 65 + std::size_t(x)].x, s->components[0]);
        EXPECT_LE(s->components[0], shine.high);
        EXPECT_GE(s->components[0], shine.low);
    }
    // The background is no value; the false colour there is the grey.
    EXPECT_TRUE(std::isnan(l.values[0].x));
    EXPECT_EQ(l.image.at(1, 64), glm::u8vec4(38, 38, 38, 255));
    // (L + 1) / 2 at the centre: L = (1, 2, 2) / 3 -> (170, 212, 212).
    const glm::u8vec4 c = l.image.at(32, 32);
    EXPECT_NEAR(c.r, 170, 1);
    EXPECT_NEAR(c.g, 212, 1);
    EXPECT_NEAR(c.b, 212, 1);
    // Beside it, the reference's quantity of the same name: L (SCO), by llum's pipeline (on a
    // grid of 2 x 2 cells here: the centre's cell is sampled at (33, 33)).
    EXPECT_EQ(l.referenceName, "L (SCO)");
    ASSERT_EQ(l.reference.width, 65);
    const glm::u8vec4 r = l.reference.at(32, 32);
    EXPECT_NEAR(r.r, 170, 4);
    EXPECT_NEAR(r.g, 212, 4);
    EXPECT_NEAR(r.b, 212, 4);
    EXPECT_EQ(l.sideBySide().width, 65 * 2 + 4);
    // At the centre the specular factor is (2/3)^20 = 3e-4: too near 0 to be named, so no
    // reference is drawn beside it.
    EXPECT_TRUE(shine.referenceName.empty());
    EXPECT_EQ(shine.reference.width, 0);
    EXPECT_THROW(tracer.watch(scene, "Lx"), UsageError);
    EXPECT_THROW(tracer.watch(scene, "L", 12), UsageError); // not assigned at line 12
}

TEST(TraceGL, RenderWithShadersOnAModelAloneIsItsReference) {
    // A model alone is lit from the eye (a light given in SCO): the pair must get it where the
    // camera is, in the space it expects, and then draws the reference's image.
    const std::string model = data("pyramid.ply").string();
    const fs::path out = fs::path(LLUM_TEST_OUT_DIR) / "trace-model-alone";
    fs::create_directories(out);
    const std::string pair =
        data("check/phong/student.vert").string() + " " + data("check/phong/student.frag").string();
    const std::string bin = LLUM_BINARY;
    ASSERT_EQ(std::system((bin + " render " + model + " --width 96 --height 96 --shaders " + pair +
                           " -o " + (out / "yours.png").string())
                              .c_str()),
              0);
    ASSERT_EQ(std::system((bin + " render " + model + " --width 96 --height 96 -o " +
                           (out / "reference.png").string())
                              .c_str()),
              0);
    const Image yours = readPng(out / "yours.png"), reference = readPng(out / "reference.png");
    ASSERT_EQ(yours.pixels.size(), reference.pixels.size());
    int worst = 0, lit = 0;
    for (std::size_t i = 0; i < yours.pixels.size(); ++i) {
        worst = std::max(worst, std::abs(int(yours.pixels[i]) - int(reference.pixels[i])));
        lit += i % 4 != 3 && reference.pixels[i] > 40;
    }
    EXPECT_LE(worst, 2);
    EXPECT_GT(lit, 500); // the pyramid is lit, not black
}

TEST(TraceGL, AShaderThatTakesTooLongIsStoppedWithOneErrorAndNoOutput) {
    // A loop that does not end (llvmpipe stops one after some 65,000 turns per fragment: the
    // trace's passes then take minutes): --budget stops explain and render, with one error
    // line, exit 1, nothing on stdout and no image written.
    const std::string bin = LLUM_BINARY;
    const std::string pair =
        data("trace-bucle/student.vert").string() + " " + data("trace-bucle/student.frag").string();
    const fs::path out = fs::path(LLUM_TEST_OUT_DIR) / "trace-budget";
    fs::remove_all(out);
    fs::create_directories(out);
    const std::string stdoutFile = (out / "stdout.txt").string();
    const std::string stderrFile = (out / "stderr.txt").string();
    auto read = [](const std::string& path) {
        std::string s;
        if (FILE* f = std::fopen(path.c_str(), "rb")) {
            char buf[4096];
            std::size_t n;
            while ((n = std::fread(buf, 1, sizeof buf, f)) > 0)
                s.append(buf, n);
            std::fclose(f);
        }
        return s;
    };
    int status = std::system((bin +
                              " explain default --width 128 --height 128 --pixel 64,70 "
                              "--budget 1 --shaders " +
                              pair + " > " + stdoutFile + " 2> " + stderrFile)
                                 .c_str());
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_EQ(read(stdoutFile), "");
    EXPECT_EQ(read(stderrFile), "llum: error: the trace of your shaders at pixel 64,70 took longer "
                                "than 1 s (--budget; an endless loop in the shader?); stopped\n");

    const fs::path png = out / "yours.png";
    status = std::system((bin + " render default --width 128 --height 128 --budget 1 --shaders " +
                          pair + " -o " + png.string() + " 2> " + stderrFile)
                             .c_str());
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_EQ(read(stderrFile), "llum: error: drawing your shaders took longer than 1 s "
                                "(--budget; an endless loop in the shader?); stopped\n");
    EXPECT_FALSE(fs::exists(png));
    std::size_t left = 0;
    for ([[maybe_unused]] const fs::directory_entry& e : fs::directory_iterator(out))
        ++left;
    EXPECT_EQ(left, 2u); // stdout.txt and stderr.txt: no temporary file either

    // --names is read as llum check reads it: a missing file is the error.
    status =
        std::system((bin + " explain default --pixel 1,1 --names " + (out / "none.json").string() +
                     " --shaders " + data("check/phong/student.vert").string() + " " +
                     data("check/phong/student.frag").string() + " 2> " + stderrFile)
                        .c_str());
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_NE(read(stderrFile).find("none.json"), std::string::npos) << read(stderrFile);
}

TEST(TraceGL, TheTracedTriangleIsTheOneTheCpuPipelineFindsUnderThePixel) {
    // The triangle comes from gl_VertexID / 3 of a draw whose triangles have corners of their
    // own (WebGL2 has no gl_PrimitiveID): on a sphere of many triangles it is the triangle
    // llum's own pipeline finds under the pixel, and its corners are that triangle's.
    gl::HeadlessContext context;
    const Scene scene = probeScenes(64).front().second;
    Tracer tracer(pairIn(data("check/phong")), CheckOptions{});
    int compared = 0;
    for (const auto& [x, y] : std::vector<std::pair<int, int>>{
             {32, 32}, {20, 24}, {44, 40}, {28, 50}, {40, 20}, {24, 40}, {36, 28}, {30, 44}}) {
        const PixelExplanation e = explainPixel(scene, x, y);
        const PixelTrace t = tracer.trace(scene, x, y);
        ASSERT_EQ(t.covered, e.hit) << x << "," << y;
        if (!e.hit)
            continue;
        ++compared;
        EXPECT_EQ(t.object, e.object) << x << "," << y;
        EXPECT_EQ(t.triangle, e.triangle) << x << "," << y;
        EXPECT_EQ(t.vertices, e.vertices) << x << "," << y;
        EXPECT_TRUE(t.matches) << t.mismatch;
    }
    EXPECT_GE(compared, 6);
    EXPECT_GT(scene.objects.front().mesh.indices.size() / 3, 100u); // many triangles to tell
}

TEST(TraceGL, EveryPairAsGlslEsDrawsAsTheOriginal) {
    // The page compiles a student's pair with WebGL2, as GLSL ES 3.00 (llum/glsl/GlslEs.h).
    // llvmpipe takes GLSL ES 3.00 in a desktop context too: each pair's translation draws
    // the same bytes as the pair itself (a literal written as a float is the same value; the
    // precision is highp on both).
    gl::HeadlessContext context;
    Scene scene = probeScenes(64).front().second;
    int compared = 0, converted = 0;
    for (const char* dir : {"check", "check-program", "trace"})
        for (const auto& e : fs::directory_iterator(data(dir))) {
            const std::string name = e.path().filename().string();
            // suma-sense-inicialitzar sums into a variable never given a value: its image is
            // whatever the driver leaves there, not the same from one compile to the next.
            if (!fs::exists(e.path() / "student.frag") || name == "infinite-loop" ||
                name == "suma-sense-inicialitzar")
                continue;
            ShaderPair pair;
            try {
                pair = pairIn(e.path());
            } catch (const Error&) {
                continue;
            }
            Image original;
            try {
                original = renderStudent(pair, CheckOptions{}, scene);
            } catch (const GlError&) {
                continue; // a compile or link error of its own
            }
            const glsl::EsTranslation v = glsl::toGlslEs(pair.vertexText, glsl::EsStage::Vertex);
            const glsl::EsTranslation f = glsl::toGlslEs(pair.fragmentText, glsl::EsStage::Fragment);
            ASSERT_TRUE(v.ok && f.ok) << name << ": " << v.why << f.why;
            converted += v.literalsConverted + f.literalsConverted;
            ShaderPair es = pair;
            es.vertexText = v.text;
            es.fragmentText = f.text;
            Image translated;
            try {
                translated = renderStudent(es, CheckOptions{}, scene);
            } catch (const GlError& g) {
                ADD_FAILURE() << name << ": the translation does not compile: "
                              << glsl::mapCompileLog(g.what(), f, "student.frag");
                continue;
            }
            EXPECT_EQ(translated.pixels, original.pixels) << name;
            ++compared;
        }
    EXPECT_GE(compared, 45);
    EXPECT_GT(converted, 100); // the course's style: vec3(0), dot(N, L) > 0, pow(x, 2)
}
