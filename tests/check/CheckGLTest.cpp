// llum check on student-style shader pairs written for the tests (tests/data/check/<case>):
// the correct ones pass, each mistake is named. Every GL call runs in llum check's child
// processes; this process makes no context.
#include "CheckTestUtil.h"
#include "Tolerance.h"
#include "check/CheckInternal.h"
#include "llum/check/Check.h"
#include "llum/core/Error.h"
#include "llum/core/ImageCompare.h"
#include "llum/gl/GlRenderer.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using namespace llum::check;
using namespace llum::check::test;

namespace {

// A mistake is named, with the place the lighting is computed, and confidently.
void expectDiagnosis(const std::string& name, const std::string& where, const std::string& id) {
    SCOPED_TRACE(name);
    const CheckReport r = checkCase(name);
    ASSERT_TRUE(r.compiled) << r.compileError;
    EXPECT_FALSE(r.passed) << formatText(r);
    const std::vector<std::string> got = ids(r);
    ASSERT_GE(got.size(), 2u) << formatText(r);
    EXPECT_EQ(got[0], where) << formatText(r);
    EXPECT_EQ(got[1], id) << formatText(r);
    EXPECT_GT(r.diagnoses[1].confidence, 0.2) << formatText(r);
}

} // namespace

TEST(Check, CorrectGouraudPasses) {
    // Proj/View capitalised, colFocus, posFocus a vec4: found by synonyms and type.
    const CheckReport r = checkCase("gouraud");
    ASSERT_TRUE(r.compiled) << r.compileError;
    EXPECT_TRUE(r.passed) << formatText(r);
    ASSERT_EQ(ids(r), std::vector<std::string>{"per-vertex"}) << formatText(r);
    EXPECT_GT(r.diagnoses[0].confidence, 0.5);
    EXPECT_EQ(r.interface.find("proj")->variable.name, "Proj");
    EXPECT_EQ(r.interface.find("If")->variable.name, "colFocus");
    EXPECT_EQ(probe(r, "two-lights").status, ProbeStatus::Skipped);
    EXPECT_NE(probe(r, "two-lights").reason.find("one"), std::string::npos);
    EXPECT_TRUE(fs::exists(probe(r, "plain").diffImage));
}

TEST(Check, CorrectPhongPasses) {
    const CheckReport r = checkCase("phong");
    EXPECT_TRUE(r.passed) << formatText(r);
    ASSERT_EQ(ids(r), std::vector<std::string>{"per-fragment"}) << formatText(r);
    EXPECT_GT(r.diagnoses[0].confidence, 0.5);
    EXPECT_NE(formatText(r).find("as the lecture's FS version"), std::string::npos);
}

TEST(Check, CorrectPhongWithALightArrayPassesTheTwoLightProbe) {
    const CheckReport r = checkCase("phong-lights");
    EXPECT_TRUE(r.passed) << formatText(r);
    EXPECT_EQ(probe(r, "two-lights").status, ProbeStatus::Pass) << formatText(r);
    EXPECT_EQ(r.interface.lightSlots(), 4);
    ASSERT_NE(r.interface.find("numLights"), nullptr);
}

TEST(Check, LightNotInEyeSpace) {
    expectDiagnosis("light-not-in-eye-space", "per-fragment", "light-not-in-eye-space");
    expectDiagnosis("gouraud-light-not-in-eye-space", "per-vertex", "light-not-in-eye-space");
}

TEST(Check, NormalMatrix) {
    expectDiagnosis("normal-matrix", "per-vertex", "normal-matrix");
}

TEST(Check, NormalNotRenormalized) {
    expectDiagnosis("normal-not-renormalized", "per-fragment", "normal-not-renormalized");
}

TEST(Check, SpecularWithoutGate) {
    expectDiagnosis("specular-without-gate", "per-fragment", "specular-without-gate");
}

TEST(Check, AmbientPerLight) {
    expectDiagnosis("ambient-per-light", "per-fragment", "ambient-per-light");
}

TEST(Check, WrongFormula) {
    expectDiagnosis("wrong-formula", "per-fragment", "wrong-formula");
}

TEST(Check, AmbientConstInTheShaderIsReadBack) {
    const CheckReport r = checkCase("const-ambient");
    EXPECT_EQ(r.interface.find("Ia"), nullptr);
    EXPECT_TRUE(r.passed) << formatText(r);
    ASSERT_FALSE(r.notes.empty());
    // Read from the program as it is written, not from a render.
    EXPECT_NE(r.notes[0].find("read from the program: Ia (frag:13) = (0.2, 0.2, 0.2)"),
              std::string::npos)
        << r.notes[0];
}

TEST(Check, LightFixedInTheShaderIsReadBack) {
    // A const posFocus in SCA, multiplied by view: read from the program; the probes that
    // need their own light are moved to it, and all run and pass.
    const CheckReport world = checkCase("const-light");
    EXPECT_EQ(world.interface.find("posFocus"), nullptr);
    EXPECT_TRUE(world.passed) << formatText(world);
    ASSERT_FALSE(world.notes.empty());
    EXPECT_NE(world.notes[0].find("in SCA"), std::string::npos) << world.notes[0];
    EXPECT_EQ(probe(world, "close-light").status, ProbeStatus::Pass) << formatText(world);
    EXPECT_EQ(probe(world, "light-behind").status, ProbeStatus::Pass) << formatText(world);
    EXPECT_EQ(probe(world, "plain").status, ProbeStatus::Pass);
    // A light at the camera, in SCO, per vertex.
    const CheckReport eye = checkCase("camera-light");
    EXPECT_TRUE(eye.passed) << formatText(eye);
    ASSERT_FALSE(eye.notes.empty());
    EXPECT_NE(eye.notes[0].find("in SCO"), std::string::npos) << eye.notes[0];
    EXPECT_EQ(eye.diagnoses[0].id, "per-vertex");
}

TEST(Check, NamesMapOverridesAndMissingNamesAreReported) {
    // elMeuFocus is no synonym, but view * vec4(elMeuFocus, 1) is subtracted from the vertex's
    // position: posFocus by its use (mapByUse), so the probes run and the correct shader
    // passes without --names too. (A leftover whose name only looks like a light position is
    // given the scene's light position: CheckInterfaceTest.)
    const CheckReport missing = checkCase("names");
    ASSERT_NE(missing.interface.find("posFocus"), nullptr) << formatText(missing);
    EXPECT_EQ(missing.interface.find("posFocus")->variable.name, "elMeuFocus");
    EXPECT_TRUE(missing.interface.find("posFocus")->fromUse);
    EXPECT_NE(formatText(missing).find("posFocus     <- elMeuFocus (vec3, by its use)"),
              std::string::npos)
        << formatText(missing);
    EXPECT_TRUE(missing.interface.values.empty()) << formatText(missing);
    EXPECT_FALSE(missing.fixedLight.fitted) << formatText(missing);
    for (const ProbeResult& p : missing.probes)
        if (p.probe != "two-lights")
            EXPECT_EQ(p.status, ProbeStatus::Pass) << p.probe << ": " << p.reason;
    EXPECT_TRUE(missing.passed) << formatText(missing);
    EXPECT_STREQ(verdict(missing), "pass");

    CheckOptions o;
    o.names = readNamesFile(caseDir("names") / "names.json");
    const CheckReport r = checkCase("names", o);
    EXPECT_TRUE(r.passed) << formatText(r);
    EXPECT_TRUE(r.interface.find("posFocus")->fromNames);
}

TEST(Check, EyeSpaceLightOption) {
    // Told the light comes in SCO, the lecture's shader (which multiplies it by view again)
    // is one mistake away from the reference.
    CheckOptions o;
    o.lightSpace = LightSpace::Eye;
    const CheckReport r = checkCase("phong", o);
    EXPECT_FALSE(r.passed);
    EXPECT_NE(diagnosis(r, "light-not-in-eye-space"), nullptr) << formatText(r);
    const CheckReport ok = checkCase("light-not-in-eye-space", o);
    EXPECT_TRUE(ok.passed) << formatText(ok);
}

TEST(Check, CompileErrorNamesTheFileAndLine) {
    const CheckReport r = checkCase("compile-error");
    EXPECT_FALSE(r.compiled);
    EXPECT_FALSE(r.passed);
    EXPECT_NE(r.compileError.find("student.frag:13"), std::string::npos) << r.compileError;
    ASSERT_EQ(ids(r), std::vector<std::string>{"compile-error"});
}

TEST(Check, LinkErrorNamesTheDeclarationsOfTheVariable) {
    // The driver's link log gives no line; the report shows where both stages declare it.
    const CheckReport r = checkCase("link-error");
    EXPECT_FALSE(r.compiled);
    EXPECT_FALSE(r.passed);
    EXPECT_NE(r.compileError.find("does not link"), std::string::npos) << r.compileError;
    EXPECT_NE(r.compileError.find("student.vert:19: out vec3 fcolor;"), std::string::npos)
        << r.compileError;
    EXPECT_NE(r.compileError.find("student.frag:4: in vec4 fcolor;"), std::string::npos)
        << r.compileError;
    ASSERT_EQ(ids(r), std::vector<std::string>{"compile-error"});
}

TEST(Check, InfiniteLoopTimesOutWithoutHanging) {
    const auto start = std::chrono::steady_clock::now();
    CheckOptions o;
    o.timeoutSeconds = 1.0;
    const CheckReport r = checkCase("infinite-loop", o);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 60.0);
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(probe(r, "plain").status, ProbeStatus::Timeout) << formatText(r);
    EXPECT_NE(probe(r, "plain").reason.find("timed out"), std::string::npos);
    EXPECT_NE(diagnosis(r, "timeout"), nullptr) << formatText(r);
}

TEST(Check, UnreadableFileThrows) {
    EXPECT_THROW(
        checkShaders(caseDir("nope") / "student.vert", caseDir("phong") / "student.frag", {}),
        llum::IoError);
}

TEST(CheckChildren, CrashAndHangCostOnlyTheirImage) {
    // The isolation itself: image 1 crashes its child, image 2 hangs in it; the others come
    // back from fresh children.
    llum::check::ChildJob job;
    job.count = 4;
    job.setup = [] { return std::string(); };
    job.draw = [](int i) {
        if (i == 1)
            kill(getpid(), SIGKILL); // as the driver dying would (no core file)
        if (i == 2)
            for (;;)
                pause();
        return llum::Image(4, 4);
    };
    const auto start = std::chrono::steady_clock::now();
    const llum::check::ChildOutcome o = llum::check::runInChildren(job, 0.5);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              20.0);
    ASSERT_EQ(o.images.size(), 4u);
    EXPECT_TRUE(o.setupError.empty()) << o.setupError;
    EXPECT_EQ(o.images[0].status, ProbeStatus::Pass);
    EXPECT_EQ(o.images[0].image.width, 4);
    EXPECT_EQ(o.images[1].status, ProbeStatus::Crashed);
    EXPECT_NE(o.images[1].reason.find("signal 9"), std::string::npos) << o.images[1].reason;
    EXPECT_EQ(o.images[2].status, ProbeStatus::Timeout);
    EXPECT_EQ(o.images[3].status, ProbeStatus::Pass);
    EXPECT_EQ(o.images[3].image.width, 4);
}

TEST(CheckChildren, AfterMaxTimeoutsTheRestIsNotDrawn) {
    // Image 1 hangs; with maxTimeouts 1 images 2 and 3 are not drawn: no child is started for
    // them (each child that draws notes the image it starts in a file), and a crash before
    // does not count as a timeout.
    const std::string log = std::string(LLUM_TEST_OUT_DIR) + "/children-started.txt";
    std::remove(log.c_str());
    llum::check::ChildJob job;
    job.count = 4;
    job.maxTimeouts = 1;
    job.setup = [] { return std::string(); };
    job.draw = [&log](int i) {
        std::ofstream(log, std::ios::app) << i << "\n";
        if (i == 0)
            kill(getpid(), SIGKILL);
        for (;;)
            pause();
        return llum::Image(4, 4);
    };
    const llum::check::ChildOutcome o = llum::check::runInChildren(job, 0.5);
    ASSERT_EQ(o.images.size(), 4u);
    EXPECT_EQ(o.images[0].status, ProbeStatus::Crashed);
    EXPECT_EQ(o.images[1].status, ProbeStatus::Timeout);
    EXPECT_NE(o.images[1].reason.find("timed out"), std::string::npos) << o.images[1].reason;
    for (int i : {2, 3}) {
        EXPECT_EQ(o.images[std::size_t(i)].status, ProbeStatus::Timeout);
        EXPECT_EQ(o.images[std::size_t(i)].reason,
                  "not drawn: an earlier render of this program timed out");
        EXPECT_EQ(o.images[std::size_t(i)].image.width, 0);
    }
    std::ifstream in(log);
    std::stringstream started;
    started << in.rdbuf();
    EXPECT_EQ(started.str(), "0\n1\n");
}

TEST(CheckChildren, SetupErrorStopsTheJob) {
    llum::check::ChildJob job;
    job.count = 2;
    job.setup = [] { return std::string("student.frag:3: error: nope"); };
    job.draw = [](int) { return llum::Image(4, 4); };
    const llum::check::ChildOutcome o = llum::check::runInChildren(job, 5.0);
    EXPECT_EQ(o.setupError, "student.frag:3: error: nope");
    // No image was rendered, and none says it was (a "pass" of no pixels was compared with a
    // reference once: "the images differ in size: 0x0 and 96x96").
    for (const llum::check::ChildImage& c : o.images) {
        EXPECT_EQ(c.image.width, 0);
        EXPECT_EQ(c.status, llum::check::ProbeStatus::Crashed);
        EXPECT_EQ(c.reason, "student.frag:3: error: nope");
    }
}

TEST(CheckVariants, UnmutatedVariantsDrawWhatGlRendererDraws) {
    // shaders/check/ without a MUT_* define is SPEC §2: per vertex as gouraud, per fragment as
    // phong, on every probe, through the same binding as a student's program.
    const std::vector<llum::check::Probe> probes = llum::check::makeProbes(64);
    const std::vector<Variant> variants = makeVariants(4);
    std::vector<const Variant*> references;
    for (const Variant& v : variants)
        if (v.mutation.empty())
            references.push_back(&v);
    ASSERT_EQ(references.size(), 2u);
    std::unique_ptr<llum::GlRenderer> gl;
    llum::check::ChildJob job;
    job.count = int(probes.size()) * 4;
    job.setup = [&] {
        gl = std::make_unique<llum::GlRenderer>(llum::UseCurrentContext{});
        return std::string();
    };
    job.draw = [&](int i) {
        llum::Scene scene = probes[std::size_t(i / 4)].scene;
        const bool perVertex = (i % 4) / 2 == 1;
        if (i % 2 == 0) {
            scene.shading = perVertex ? llum::Shading::Gouraud : llum::Shading::Phong;
            return gl->render(scene);
        }
        llum::check::StudentRenderer r(
            variantSource(*references[perVertex ? 1 : 0], LightSpace::World));
        const Interface roles = mapInterface(r.attributes(), r.uniforms(), {});
        return r.render(scene, roles, LightSpace::World);
    };
    const llum::check::ChildOutcome o = llum::check::runInChildren(job, 60.0);
    ASSERT_TRUE(o.setupError.empty()) << o.setupError;
    ASSERT_FALSE(references[0]->perVertex);
    for (int i = 0; i < job.count; i += 2) {
        SCOPED_TRACE(probes[std::size_t(i / 4)].id + (i % 4 ? " per vertex" : " per fragment"));
        ASSERT_EQ(o.images[std::size_t(i)].status, ProbeStatus::Pass);
        ASSERT_EQ(o.images[std::size_t(i + 1)].status, ProbeStatus::Pass);
        const llum::ImageComparison c =
            llum::compareImages(o.images[std::size_t(i + 1)].image, o.images[std::size_t(i)].image,
                                llum::test::IMAGE_MAX_DIFF);
        EXPECT_TRUE(c.passes(llum::test::IMAGE_MAX_FRACTION, llum::test::IMAGE_HARD_MAX_DIFF))
            << "max " << c.maxDiff << ", over " << c.fractionOver;
    }
}

TEST(CheckVariants, EveryPairOfMistakesThePeelingSearchMakesCompilesAndDraws) {
    // The peeling search (runProbes) adds one mistake at a time to the nearest variants: any
    // pair it can make must compile and draw, or a student's check would end with "the
    // reference does not render". Pairs are what each exclusive set of check_lighting.glsl
    // decides (a third mistake meets the same #if chains pair by pair).
    const std::vector<llum::check::Probe> probes = llum::check::makeProbes(16);
    std::vector<Variant> pairs;
    std::set<std::string> seen; // the stage and the two defines, in order
    for (const Variant& v : makeVariants(2))
        if (v.ids.size() == 1)
            for (Variant& e : extendVariant(v, 2)) {
                std::istringstream in(e.define);
                std::string a, b;
                in >> a >> b;
                if (seen.insert((e.perVertex ? "v " : "f ") + std::min(a, b) + " " + std::max(a, b))
                        .second)
                    pairs.push_back(std::move(e));
            }
    ASSERT_GT(pairs.size(), 100u);
    llum::check::ChildJob job;
    job.count = int(pairs.size());
    job.setup = [] { return std::string(); };
    job.draw = [&](int i) {
        llum::check::StudentRenderer r(variantSource(pairs[std::size_t(i)], LightSpace::World));
        const Interface roles = mapInterface(r.attributes(), r.uniforms(), {});
        return r.render(probes[0].scene, roles, LightSpace::World);
    };
    const llum::check::ChildOutcome o = llum::check::runInChildren(job, 120.0);
    ASSERT_TRUE(o.setupError.empty()) << o.setupError;
    for (int i = 0; i < job.count; ++i)
        EXPECT_EQ(o.images[std::size_t(i)].status, ProbeStatus::Pass)
            << pairs[std::size_t(i)].name << ": " << o.images[std::size_t(i)].reason;
}

TEST(CheckStudentRenderer, KeepsItsBuffersWhileTheCallersGeometryVersionHolds) {
    // The viewer draws the student's program every frame with a number that changes when the
    // meshes do: the same number draws the buffers it has (even if the caller broke its
    // promise, which shows it here), a new one or 0 uploads again.
    const std::vector<llum::check::Probe> probes = llum::check::makeProbes(32);
    const std::vector<llum::check::Variant> variants = llum::check::makeVariants(1);
    llum::check::ChildJob job;
    job.count = 1;
    job.setup = [] { return std::string(); };
    job.draw = [&](int) {
        llum::check::StudentRenderer r(variantSource(variants[0], LightSpace::World));
        const Interface roles = mapInterface(r.attributes(), r.uniforms(), {});
        llum::Scene scene = probes[0].scene;
        const llum::Image first = r.render(scene, roles, LightSpace::World, 7);
        for (glm::vec3& kd : scene.objects[0].mesh.diffuse)
            kd = glm::vec3(0.0f, 1.0f, 0.0f);
        const llum::Image kept = r.render(scene, roles, LightSpace::World, 7);
        const llum::Image next = r.render(scene, roles, LightSpace::World, 8);
        const llum::Image fresh = r.render(scene, roles, LightSpace::World, 0);
        llum::Image flags(1, 1);
        flags.set(0, 0,
                  glm::u8vec4(kept.pixels == first.pixels ? 255 : 0,
                              next.pixels != first.pixels ? 255 : 0,
                              fresh.pixels == next.pixels ? 255 : 0, 255));
        return flags;
    };
    const llum::check::ChildOutcome o = llum::check::runInChildren(job, 60.0);
    ASSERT_TRUE(o.setupError.empty()) << o.setupError;
    ASSERT_EQ(o.images[0].status, ProbeStatus::Pass) << o.images[0].reason;
    EXPECT_EQ(o.images[0].image.at(0, 0), glm::u8vec4(255, 255, 255, 255));
}
