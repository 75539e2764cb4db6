// The words the viewer's window draws over its views, made without a window (lab::WindowText):
// the corner's line, what `panel-text` adds after the panel's words, the benchmark's line, the
// frame rate and key P's next file name.
#include "llum/lab/WindowText.h"

#include "llum/core/Primitives.h"
#include "llum/scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace llum;

namespace {

lab::Session sessionOf(Scene scene) {
    lab::Session s;
    s.setScene(std::move(scene), "");
    return s;
}

} // namespace

TEST(LabWindowText, TheCornerSaysTrianglesAndShadingAndTheRateOnceMeasured) {
    lab::Session s = sessionOf(defaultScene());
    s.scene.shading = Shading::Gouraud;
    const std::string n = std::to_string(s.triangles());
    ASSERT_GT(s.triangles(), 0u);
    EXPECT_EQ(lab::cornerText(s, 0.0f), n + " triangles  gouraud");
    EXPECT_EQ(lab::cornerText(s, 59.96f), "60.0 fps  " + n + " triangles  gouraud");
    s.language = Language::Spanish;
    EXPECT_EQ(lab::cornerText(s, 12.34f), "12.3 fps  " + n + " triángulos  gouraud");
    s.scene.shading = Shading::None;
    s.language = Language::English;
    EXPECT_EQ(lab::cornerText(s, 0.0f), n + " triangles  none");
}

TEST(LabWindowText, ThePanelTextEndsWithEachSplitViewsLabelThenTheCorner) {
    lab::Session s = sessionOf(defaultScene());
    s.scene.shading = Shading::Phong;
    const std::string corner = lab::cornerText(s, 0.0f);
    EXPECT_EQ(lab::panelTextTail(s, 0.0f), "\n" + corner + "\n"); // one view: no labels
    s.split.enabled = true;
    s.split.left = Shading::Gouraud;
    s.split.right = Shading::Phong;
    s.split.heatMap = true;
    ASSERT_EQ(s.split.views(), 3);
    EXPECT_EQ(lab::panelTextTail(s, 0.0f), "\n" + s.viewLabel(0) + "\n" + s.viewLabel(1) + "\n" +
                                               s.viewLabel(2) + "\n" + corner + "\n");
    EXPECT_NE(s.viewLabel(0), s.viewLabel(1));
}

TEST(LabWindowText, TheBenchmarkLineDividesTheTimeByTheFrames) {
    lab::Session s = sessionOf(defaultScene());
    s.scene.shading = Shading::Flat;
    const std::string n = std::to_string(s.triangles());
    // 40 frames in 0.5 s: 80 fps, 12.5 ms a frame; 0.1 s of it yours: 2.5 ms a frame.
    EXPECT_EQ(lab::benchmarkLine(s, 40, 320, 200, 0.5, 0.0),
              "llum view: 40 frames of 320x200 (flat, " + n +
                  " triangles) in 0.500 s: 80.0 fps (12.50 ms per frame)\n");
    EXPECT_EQ(lab::benchmarkLine(s, 40, 320, 200, 0.5, 0.1),
              "llum view: 40 frames of 320x200 (flat, " + n +
                  " triangles) in 0.500 s: 80.0 fps (12.50 ms per frame, yours 2.50 ms of it)\n");
}

TEST(LabWindowText, TheFrameRateIsCountedOverEachHalfSecond) {
    lab::FrameRate rate(10.0);
    for (int i = 1; i <= 9; ++i)
        rate.count(10.0 + 0.05 * i); // 9 frames, the last at 10.45 s: not half a second yet
    EXPECT_EQ(rate.fps, 0.0f);
    rate.count(10.6); // the 10th frame, 0.6 s after the start: 10 / 0.6
    EXPECT_FLOAT_EQ(rate.fps, float(10 / 0.6));
    EXPECT_EQ(rate.frames, 0);
    rate.count(10.7); // a new half second starts at 10.6
    rate.count(11.1);
    EXPECT_FLOAT_EQ(rate.fps, float(2 / 0.5));
}

TEST(LabWindowText, KeyPsScreenshotTakesTheFirstFreeNumber) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("llum-shots-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    EXPECT_EQ(lab::freeScreenshotName(dir), (dir / "llum-view-001.png").string());
    std::ofstream(dir / "llum-view-001.png") << "x";
    std::ofstream(dir / "llum-view-003.png") << "x";
    EXPECT_EQ(lab::freeScreenshotName(dir), (dir / "llum-view-002.png").string());
    // In the current folder the name comes alone, as the status line says it.
    EXPECT_EQ(std::filesystem::path(lab::freeScreenshotName()).parent_path(), "");
    std::filesystem::remove_all(dir);
}

TEST(LabWindowText, AVocabularyNameIsShownInTheLanguage) {
    EXPECT_EQ(lab::shownName(Language::Catalan, "eye"), "ull (SCO)");
    EXPECT_EQ(lab::shownName(Language::English, "eye"), "eye (SCO)");
    EXPECT_EQ(lab::shownName(Language::Catalan, "no-such-name"), "no-such-name");
}

TEST(LabWindowText, TheKeysHelpSaysWordsInTheLanguageAndKeysAsTheyAre) {
    const auto ca = lab::keyHelp(Language::Catalan);
    ASSERT_EQ(ca.size(), 16u);
    EXPECT_EQ(ca.front(),
              std::make_pair(std::string("arrossegar amb l'esquerre"),
                             std::string(messageText("key.left-drag.does", Language::Catalan))));
    EXPECT_EQ(ca[14], std::make_pair(std::string("H"), std::string("aquesta ajuda")));
    EXPECT_EQ(ca.back(), std::make_pair(std::string("Esc"), std::string("surt")));
    EXPECT_EQ(lab::keyHelp(Language::English).back().second, "quit");
}

TEST(LabWindowText, ObjectsAreNamedByNumberAndPrimitiveOrFile) {
    Scene s = defaultScene();
    ASSERT_GE(s.objects.size(), 2u);
    s.objects[1].spec.primitive.reset();
    s.objects[1].spec.mesh = "/models/bunny.obj";
    const std::vector<std::string> names = lab::objectNames(s);
    ASSERT_EQ(names.size(), s.objects.size());
    EXPECT_EQ(names[0], "0: " + std::string(primitiveInfo(*s.objects[0].spec.primitive).name));
    EXPECT_EQ(names[1], "1: bunny.obj");
}

TEST(LabWindowText, ALightsHeadingSaysItsNumberKindAndSpace) {
    Light l;
    l.space = Space::Eye;
    EXPECT_EQ(lab::lightTitle(2, l, Language::Catalan), "focus 2 [ull (SCO)]");
    l.directional = true;
    l.space = Space::World;
    EXPECT_EQ(lab::lightTitle(0, l, Language::English), "light 0 (directional) [world (SCA)]");
}
