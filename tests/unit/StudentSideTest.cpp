// The lab's "yours" side without a window or a context (llum_check's StudentSide): what the
// panel says of a check in the student's language, the pair's files dropped one by one, what a
// script may not ask before a pair is open, and llum check's probes as scenes.
#include "llum/check/StudentSide.h"

#include "llum/scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

using namespace llum;
using namespace llum::check;

namespace {

CheckFacts twoFindings() {
    CheckFacts f;
    f.verdict = "fail";
    f.seconds = 4.26;
    // One mistake the catalogue words in every language, one it has no sentence for.
    f.findings = {
        {"light-not-in-eye-space", "the light is given in SCA (diagnosis details)", 0.874},
        {"no-such-mistake", "the English text of an unknown finding", 0.5}};
    return f;
}

std::string thrown(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(nothing thrown)";
}

} // namespace

TEST(StudentSide, ACheckIsSaidInTheStudentsLanguageWithTheCatalogueSentence) {
    const CheckLines ca = checkLines(twoFindings(), Language::Catalan);
    EXPECT_EQ(ca.result, "llum check: incorrecte (4.3 s)");
    ASSERT_EQ(ca.lines.size(), 2u);
    EXPECT_EQ(ca.lines[0], "light-not-in-eye-space (87%): la posició del focus no es passa a SCO");
    EXPECT_EQ(ca.lines[1], "no-such-mistake (50%): the English text of an unknown finding");
    // In English the diagnosis's own text, with its details, not the catalogue's sentence.
    const CheckLines en = checkLines(twoFindings(), Language::English);
    EXPECT_EQ(en.result, "llum check: fail (4.3 s)");
    ASSERT_EQ(en.lines.size(), 2u);
    EXPECT_EQ(en.lines[0], "light-not-in-eye-space (87%): the light is given in SCA (diagnosis "
                           "details)");
}

TEST(StudentSide, AnOlderCheckItsErrorTheFixedLightAndTheStageAreSaidInOrder) {
    CheckFacts f;
    f.verdict = "weird-verdict"; // no catalogue entry: said as llum check gave it
    f.seconds = 0.04;
    f.older = true;
    f.error = "llum check: error: something";
    f.stage = "per-vertex";
    Light fixed;
    fixed.directional = true;
    fixed.direction = {1.0f, 2.5f, -3.0f};
    fixed.space = Space::World;
    f.fixedLight = &fixed;
    const CheckLines en = checkLines(f, Language::English);
    EXPECT_EQ(en.result, "llum check: weird-verdict (0.0 s), of an older version");
    ASSERT_EQ(en.lines.size(), 3u);
    EXPECT_EQ(en.lines[0], "llum check: error: something");
    EXPECT_EQ(en.lines[1], "your shader fixes the light: the reference is lit by the direction "
                           "llum check read back, (1.00, 2.50, -3.00) in SCA");
    EXPECT_EQ(en.lines[2], "your program lights per vertex: the reference beside it is gouraud");
    fixed.directional = false;
    fixed.position = {0.0f, -1.0f, 0.25f};
    fixed.space = Space::Eye;
    f.stage = "per-fragment";
    f.error.clear();
    const CheckLines ca = checkLines(f, Language::Catalan);
    ASSERT_EQ(ca.lines.size(), 2u);
    EXPECT_EQ(ca.lines[0], "el teu shader fixa el focus: la referència s'il·lumina amb la posició "
                           "que llum check n'ha llegit, (0.00, -1.00, 0.25) en SCO");
    EXPECT_EQ(ca.result, "llum check: weird-verdict (0.0 s), d'una versió anterior");
}

TEST(StudentSide, ThePairOpensOnceBothFilesAreDroppedAndSplitsTheView) {
    StudentSide side({}, "/nonexistent/llum", {});
    lab::Session state;
    state.setScene(defaultScene(), "");
    EXPECT_FALSE(side.drop("scene.json", state)); // not a shader: the window opens it
    EXPECT_TRUE(side.drop("/tmp/mine.frag", state));
    EXPECT_FALSE(side.active()); // one of the pair only
    EXPECT_FALSE(state.split.enabled);
    EXPECT_TRUE(side.drop("/tmp/mine.vert", state));
    EXPECT_TRUE(side.active());
    EXPECT_EQ(side.vertexPath, "/tmp/mine.vert");
    EXPECT_EQ(side.fragmentPath, "/tmp/mine.frag");
    // yours | phong with the heat map.
    EXPECT_TRUE(state.split.enabled);
    EXPECT_TRUE(state.split.heatMap);
    EXPECT_TRUE(state.split.isYours(0));
    EXPECT_FALSE(state.split.isYours(1));
    EXPECT_EQ(state.split.right, Shading::Phong);
}

TEST(StudentSide, AScriptCannotReloadCheckOrWatchWithoutAPair) {
    StudentSide side({}, "/nonexistent/llum", {});
    lab::Session state;
    state.setScene(defaultScene(), "");
    lab::Action a;
    a.kind = lab::Action::Reload;
    EXPECT_EQ(thrown([&] { side.apply(a, state); }),
              "reload: no shaders open (shaders VERT FRAG first)");
    a.kind = lab::Action::WaitReload;
    EXPECT_EQ(thrown([&] { side.apply(a, state); }),
              "wait-reload: no shaders open (shaders VERT FRAG first)");
    a.kind = lab::Action::Check;
    EXPECT_EQ(thrown([&] { side.apply(a, state); }),
              "check: no shaders open (shaders VERT FRAG first)");
    state.watch = "L";
    a.kind = lab::Action::Watch;
    EXPECT_EQ(thrown([&] { side.apply(a, state); }),
              "watch: no shaders open (shaders VERT FRAG first)");
    EXPECT_FALSE(side.waiting(state)); // nothing was started
}

TEST(StudentSide, AProbeReplacesTheSceneAndAnUnknownOneNamesTheProbes) {
    lab::Session state;
    state.setScene(defaultScene(), "");
    const auto probes = probeScenes(96);
    ASSERT_GE(probes.size(), 2u);
    const std::string id = probes[1].first;
    StudentSide::showProbe(id, state);
    EXPECT_EQ(state.status, "llum check's probe " + id);
    EXPECT_EQ(state.scene.objects.size(), probes[1].second.objects.size());
    EXPECT_EQ(state.scene.camera.eye, probes[1].second.camera.eye);
    EXPECT_EQ(state.home.eye, probes[1].second.camera.eye);
    const std::string e = thrown([&] { StudentSide::showProbe("no-probe", state); });
    EXPECT_EQ(e.rfind("probe no-probe: no such probe (llum check's are " + probes[0].first + ", " +
                          probes[1].first,
                      0),
              0u)
        << e;
}
