// The lab's session without a window (the viewer's state, script and inspector: llum_lab):
// the script language, camera moves, light attaching, the pixel inspector, the keys and mouse.
#include "llum/lab/CameraMoves.h"
#include "llum/lab/Input.h"
#include "llum/lab/Script.h"
#include "llum/lab/Session.h"

#include "llum/core/Error.h"
#include "llum/scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <functional>

using namespace llum;
using namespace llum::lab;

namespace {

std::string parseError(const std::string& text) {
    try {
        Script::parse(text, "demo.txt");
    } catch (const ParseError& e) {
        return e.what();
    }
    return "";
}

void run(Session& s, const std::string& text) {
    const Script script = Script::parse(text, "t.txt");
    for (const ScriptLine& l : script.lines())
        apply(l, s, 200, 100);
}

} // namespace

TEST(LabScript, UnknownCommandNamesItsLine) {
    const std::string e = parseError("shading phong\n\n# a comment\nfrobnicate 3\n");
    EXPECT_NE(e.find("demo.txt:4: unknown command \"frobnicate\""), std::string::npos) << e;
}

TEST(LabScript, MalformedLinesNameTheirLineAndTheForms) {
    EXPECT_NE(parseError("shading glossy\n").find("demo.txt:1: malformed \"shading\" line"),
              std::string::npos);
    EXPECT_NE(parseError("quit\nlight 0 position 1 2\n").find("demo.txt:2:"), std::string::npos);
    EXPECT_NE(parseError("quit now\n").find("demo.txt:1:"), std::string::npos);
    EXPECT_NE(parseError("wait x\n").find("demo.txt:1:"), std::string::npos);
    EXPECT_EQ(parseError("light 0 position 0 0 1\nsplit gouraud phong\nscreenshot a.png\nquit\n"),
              "");
}

TEST(LabScript, EveryCommandOfTheListParses) {
    for (std::string form : scriptCommands()) {
        for (auto [token, word] : {std::pair{"NUM", "1.5"}, {"INT", "0"}, {"PATH", "x.png"}})
            for (std::size_t at; (at = form.find(token)) != std::string::npos;)
                form.replace(at, std::string(token).size(), word);
        for (std::size_t bar; (bar = form.find('|')) != std::string::npos;) {
            const std::size_t end = form.find(' ', bar);
            form.erase(bar, end == std::string::npos ? std::string::npos : end - bar);
        }
        EXPECT_EQ(parseError(form + "\n"), "") << form;
    }
}

TEST(LabScript, LangChangesTheWindowsLanguage) {
    Session s;
    s.setScene(defaultScene(), "");
    EXPECT_EQ(s.language, llum::Language::English);
    run(s, "lang ca\n");
    EXPECT_EQ(s.language, llum::Language::Catalan);
    run(s, "lang es\n");
    EXPECT_EQ(s.language, llum::Language::Spanish);
    EXPECT_NE(parseError("lang fr\n")
                  .find("demo.txt:1: malformed \"lang\" line (expected lang "
                        "ca|es|en)"),
              std::string::npos);
}

TEST(LabScript, LinesChangeTheState) {
    Session s;
    s.setScene(defaultScene(), "");
    run(s, "shading gouraud\nspecular blinn\nprovoking first\nambient 0.5 0.4 0.3\n"
           "light add\nlight 1 position 1 2 3\nlight 1 color 0 1 0\nsplit flat phong\n"
           "heatmap on\nwireframe on\nselect 0\nsubdivisions 8\nmaterial kd 1 0 0\n"
           "cull-back-faces on\n");
    EXPECT_EQ(s.scene.shading, Shading::Gouraud);
    EXPECT_EQ(s.scene.specular, SpecularModel::Blinn);
    EXPECT_EQ(s.scene.provokingVertex, ProvokingVertex::First);
    EXPECT_TRUE(s.scene.cullBackFaces);
    EXPECT_EQ(s.scene.ambient, glm::vec3(0.5f, 0.4f, 0.3f));
    ASSERT_EQ(s.scene.lights.size(), 2u);
    EXPECT_EQ(s.scene.lights[1].position, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.scene.lights[1].color, glm::vec3(0, 1, 0));
    EXPECT_TRUE(s.split.enabled);
    EXPECT_EQ(s.split.left, Shading::Flat);
    EXPECT_EQ(s.split.views(), 3);
    EXPECT_TRUE(s.overlays.wireframe);
    EXPECT_EQ(s.scene.objects[0].spec.subdivisions, 8);
    EXPECT_EQ(s.dirty[0], Session::REBUILD | Session::MATERIAL);
    EXPECT_EQ(s.scene.objects[0].spec.material->diffuse, glm::vec3(1, 0, 0));
    const Script shot = Script::parse("screenshot a.png", "t");
    const auto window = apply(shot.lines()[0], s, 1, 1);
    EXPECT_EQ(window.kind, Action::Screenshot);
    EXPECT_EQ(window.path, "a.png");
    // The pointer lines are for the window: where and which buttons.
    const Script mouse = Script::parse("mouse 10 20.5 shift-left\nscroll 3 4 -2\ndrop m.obj", "t");
    const auto press = apply(mouse.lines()[0], s, 1, 1);
    EXPECT_EQ(press.kind, Action::Mouse);
    EXPECT_EQ(press.x, 10.0f);
    EXPECT_EQ(press.y, 20.5f);
    EXPECT_TRUE(press.left && press.shift && !press.middle);
    const auto wheel = apply(mouse.lines()[1], s, 1, 1);
    EXPECT_EQ(wheel.scroll, -2.0);
    EXPECT_FALSE(wheel.left || wheel.middle || wheel.shift);
    const auto drop = apply(mouse.lines()[2], s, 1, 1);
    EXPECT_EQ(drop.kind, Action::Drop);
    EXPECT_EQ(drop.path, "m.obj");
}

TEST(LabScript, ALineThatDoesNotFitTheSceneThrows) {
    Session s;
    s.setScene(defaultScene(), "");
    EXPECT_THROW(run(s, "light 3 color 1 1 1\n"), Error);
    EXPECT_THROW(run(s, "select 9\n"), Error);
    EXPECT_THROW(run(s, "select 1\nsubdivisions 3\n"), Error); // the teapot has none
    EXPECT_THROW(run(s, "select 0\nnormals file\n"), Error);   // a primitive has no file normals
}

TEST(Session, AttachingALightKeepsItWhereItIs) {
    Session s;
    s.setScene(defaultScene(), "");
    const glm::vec3 world = s.scene.lights[0].position;
    s.attachLight(0, true);
    EXPECT_EQ(s.scene.lights[0].space, Space::Eye);
    const glm::vec3 eye(s.scene.camera.view() * glm::vec4(world, 1.0f));
    EXPECT_NEAR(glm::distance(s.scene.lights[0].position, eye), 0.0f, 1e-5f);
    s.attachLight(0, false);
    EXPECT_NEAR(glm::distance(s.scene.lights[0].position, world), 0.0f, 1e-5f);
    for (int i = 0; i < 7; ++i) {
        s.addLight();
        EXPECT_EQ(s.selectedLight, i + 1); // the new one, selected
    }
    EXPECT_EQ(s.scene.lights.size(), 8u);
    EXPECT_THROW(s.addLight(), UsageError); // 8 at most
    EXPECT_EQ(s.scene.lights.size(), 8u);
}

TEST(LabInspector, ExplainsThePixelOfTheClickedViewWithItsSettings) {
    // A split gouraud | phong view of a 200x100 area: each view is 100x100. The inspector on
    // the right view must explain the phong render of a 100x100 image, and its colour must be
    // the CPU renderer's pixel of that render.
    Session s;
    Scene scene = defaultScene();
    s.setScene(scene, "default");
    s.split.enabled = true;
    s.split.left = Shading::Gouraud;
    s.split.right = Shading::Phong;
    const PixelExplanation e = s.inspect(60, 70, 1, 200, 100);
    ASSERT_TRUE(e.hit);
    EXPECT_EQ(e.shading, Shading::Phong);
    EXPECT_NE(s.inspection.find("phong"), std::string::npos) << s.inspection;
    Scene right = scene;
    right.shading = Shading::Phong;
    right.image.width = right.image.height = 100;
    const glm::u8vec4 expected = explainPixel(right, 60, 70).rgba8;
    EXPECT_EQ(e.rgba8, expected);
    // The state's scene is as it was.
    EXPECT_EQ(s.scene.image.width, scene.image.width);
    EXPECT_EQ(s.scene.shading, scene.shading);
    // The left view is gouraud; the heat map view has no pipeline to explain.
    EXPECT_EQ(s.inspect(60, 70, 0, 200, 100).shading, Shading::Gouraud);
    s.split.heatMap = true;
    s.inspect(10, 10, 2, 300, 100);
    EXPECT_NE(s.inspection.find("heat map"), std::string::npos) << s.inspection;
}

TEST(LabInspector, TheScriptCommandInspects) {
    Session s;
    s.setScene(defaultScene(), "default");
    run(s, "inspect 100 50\n");
    ASSERT_TRUE(s.inspected.has_value());
    EXPECT_EQ(*s.inspected, glm::ivec2(100, 50));
    EXPECT_NE(s.inspection.find("pixel"), std::string::npos) << s.inspection;
}

namespace {

const VectorsLayout::Arrow* arrow(const VectorsLayout& l, const char* name, std::size_t from = 0) {
    for (std::size_t i = from; i < l.arrows.size(); ++i)
        if (std::string(l.arrows[i].name) == name)
            return &l.arrows[i];
    return nullptr;
}

} // namespace

TEST(LabVectors, PerFragmentAtThePixelFollowingTheLightAndTheCamera) {
    Session s;
    s.setScene(defaultScene(), "default");
    const PixelExplanation e = s.inspect(100, 50, 0, 200, 100);
    ASSERT_TRUE(e.hit);
    ASSERT_TRUE(s.point.has_value());
    EXPECT_FALSE(s.point->perVertex());
    const float length = 0.2f;
    const VectorsLayout a = layoutVectors(*s.point, s.scene, 200, 100, 1, length);
    ASSERT_TRUE(a.visible);
    // The marker is on the picked pixel's centre, every arrow starts there.
    EXPECT_NEAR(a.pixel.x, 100.5f, 0.6f);
    EXPECT_NEAR(a.pixel.y, 50.5f, 0.6f);
    for (const char* n : {"N", "v", "L0", "R0"}) {
        const VectorsLayout::Arrow* x = arrow(a, n);
        ASSERT_NE(x, nullptr) << n;
        EXPECT_LT(glm::length(x->from - a.pixel), 0.01f) << n;
    }
    // The light moves: L follows it, N stays.
    s.scene.lights[0].position = {-2.0f, 1.0f, 1.0f};
    const VectorsLayout b = layoutVectors(*s.point, s.scene, 200, 100, 1, length);
    EXPECT_GT(glm::length(arrow(b, "L0")->to - arrow(a, "L0")->to), 2.0f);
    EXPECT_LT(glm::length(arrow(b, "N")->to - arrow(a, "N")->to), 0.01f);
    // The camera orbits: the point moves on screen with the surface.
    camera::orbit(s.scene.camera, 20.0f, 0.0f);
    const VectorsLayout c = layoutVectors(*s.point, s.scene, 200, 100, 1, length);
    EXPECT_GT(glm::length(c.pixel - a.pixel), 2.0f);
    EXPECT_LT(glm::length(arrow(c, "N")->from - c.pixel), 0.01f);
}

TEST(LabVectors, AVectorAlongTheLineOfSightIsSeenEndOn) {
    // v points from the point at the eye: in perspective it projects onto the point itself.
    Session s;
    s.setScene(defaultScene(), "default");
    s.inspect(100, 50, 0, 200, 100);
    ASSERT_TRUE(s.point.has_value());
    const VectorsLayout a = layoutVectors(*s.point, s.scene, 200, 100, 1, 0.2f);
    const VectorsLayout::Arrow* v = arrow(a, "v");
    ASSERT_NE(v, nullptr);
    EXPECT_LT(v->onScreen, 0.01f);
    EXPECT_TRUE(v->endOn());
    EXPECT_EQ(v->facing, 1);
    // L (the light above and to the side) lies mostly across the view: drawn as a line.
    const VectorsLayout::Arrow* l = arrow(a, "L0");
    ASSERT_NE(l, nullptr);
    EXPECT_FALSE(l->endOn()) << l->onScreen;
}

TEST(LabVectors, LabelsAreStackedWhereTheyWouldOverlap) {
    // Three 50x20 boxes: the second overlaps the first and goes below it (2 pixels apart);
    // the third overlaps neither and stays.
    const std::vector<LabelBox> out =
        stackLabels({{{0, 0}, {50, 20}}, {{10, 5}, {50, 20}}, {{200, 0}, {50, 20}}});
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[0].min, glm::vec2(0, 0));
    EXPECT_EQ(out[1].min, glm::vec2(10, 22));
    EXPECT_EQ(out[2].min, glm::vec2(200, 0));
    // A fourth at the first's place goes below both.
    const std::vector<LabelBox> four = stackLabels(
        {{{0, 0}, {50, 20}}, {{10, 5}, {50, 20}}, {{200, 0}, {50, 20}}, {{0, 0}, {50, 20}}});
    EXPECT_EQ(four[3].min, glm::vec2(0, 44));
}

TEST(LabVectors, LabelsStayInsideTheirViewAndApart) {
    // The right view of two 200-wide views: x from 200 to 400, y from 0 to 100.
    const glm::vec2 lo(200, 0), hi(400, 100);
    const std::vector<LabelBox> out = placeLabels(
        {{{380, 10}, {50, 20}},  // past the right border: moved left to x 350
         {{360, 15}, {50, 20}},  // moved left too, onto the first: stacked below it, y 32
         {{150, 40}, {30, 10}},  // in the left view: moved right to x 200
         {{250, 95}, {40, 20}}}, // past the bottom: up to y 80
        lo, hi);
    ASSERT_EQ(out.size(), 4u);
    EXPECT_EQ(out[0].min, glm::vec2(350, 10));
    EXPECT_EQ(out[1].min, glm::vec2(350, 32));
    EXPECT_EQ(out[2].min, glm::vec2(200, 40));
    EXPECT_EQ(out[3].min, glm::vec2(250, 80));
    // Every box inside the view, no two overlapping.
    for (std::size_t i = 0; i < out.size(); ++i) {
        EXPECT_GE(out[i].min.x, lo.x);
        EXPECT_GE(out[i].min.y, lo.y);
        EXPECT_LE(out[i].min.x + out[i].size.x, hi.x);
        EXPECT_LE(out[i].min.y + out[i].size.y, hi.y);
        for (std::size_t j = 0; j < i; ++j) {
            const bool apart = out[i].min.x >= out[j].min.x + out[j].size.x ||
                               out[j].min.x >= out[i].min.x + out[i].size.x ||
                               out[i].min.y >= out[j].min.y + out[j].size.y ||
                               out[j].min.y >= out[i].min.y + out[i].size.y;
            EXPECT_TRUE(apart) << i << " overlaps " << j;
        }
    }
    // Three stacked at the bottom: the ones pushed past it take the free place nearest to where
    // they were wanted (210, 80, clamped): above the first (70 - 20 - 2 = 48), then beside
    // it (x 210 + 50 + 2 = 262: 52 away, nearer than y 26).
    const std::vector<LabelBox> bottom =
        placeLabels({{{210, 70}, {50, 20}}, {{210, 70}, {50, 20}}, {{210, 70}, {50, 20}}}, lo, hi);
    EXPECT_EQ(bottom[0].min, glm::vec2(210, 70));
    EXPECT_EQ(bottom[1].min, glm::vec2(210, 48));
    EXPECT_EQ(bottom[2].min, glm::vec2(262, 80));
}

TEST(LabVectors, ALabelWithNoRoomIsLeftOutNotDrawnOverAnother) {
    // A view of 100 x 50 and six 60 x 20 labels wanted at its corner: two fit, one above the
    // other (y 0 and 22: any x beside is within 60 of 0); the other four have no free place.
    const glm::vec2 lo(0, 0), hi(100, 50);
    std::vector<LabelBox> wanted(6, LabelBox{{0, 0}, {60, 20}});
    const std::vector<LabelBox> out = placeLabels(wanted, lo, hi);
    ASSERT_EQ(out.size(), 6u);
    std::size_t shown = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (!out[i].shown)
            continue;
        ++shown;
        EXPECT_GE(out[i].min.x, lo.x);
        EXPECT_GE(out[i].min.y, lo.y);
        EXPECT_LE(out[i].min.x + out[i].size.x, hi.x);
        EXPECT_LE(out[i].min.y + out[i].size.y, hi.y);
        for (std::size_t j = 0; j < i; ++j) {
            if (!out[j].shown)
                continue;
            const bool apart = out[i].min.x >= out[j].min.x + out[j].size.x ||
                               out[j].min.x >= out[i].min.x + out[i].size.x ||
                               out[i].min.y >= out[j].min.y + out[j].size.y ||
                               out[j].min.y >= out[i].min.y + out[i].size.y;
            EXPECT_TRUE(apart) << i << " overlaps " << j;
        }
    }
    EXPECT_EQ(shown, 2u);
    EXPECT_TRUE(out[0].shown); // the first (the colour at the pixel) keeps its place
    EXPECT_EQ(out[0].min, glm::vec2(0, 0));
    EXPECT_TRUE(out[1].shown);
    EXPECT_EQ(out[1].min, glm::vec2(0, 22));
    // The view says so, in one line; none left out, no line.
    EXPECT_EQ(vectorsLegend(4), "4 labels left out (no room in this view)");
    EXPECT_EQ(vectorsLegend(1), "1 label left out (no room in this view)");
    EXPECT_EQ(vectorsLegend(0), "");
    EXPECT_EQ(vectorsLegend(4, llum::Language::Catalan),
              "4 etiquetes deixades fora (no hi caben en aquesta vista)");
    EXPECT_EQ(vectorsLegend(1, llum::Language::Spanish),
              "1 etiqueta dejada fuera (no cabe en esta vista)");
}

TEST(LabVectors, PerVertexAtTheTrianglesVerticesInTheClickedView) {
    Session s;
    s.setScene(defaultScene(), "default");
    s.split.enabled = true;
    s.split.left = Shading::Gouraud;
    s.split.right = Shading::Phong;
    // The floor at the bottom of the left view: a gouraud triangle.
    const PixelExplanation e = s.inspect(50, 95, 0, 200, 100);
    ASSERT_TRUE(e.hit);
    ASSERT_TRUE(s.point.has_value());
    EXPECT_TRUE(s.point->perVertex());
    EXPECT_EQ(s.point->view, 0);
    for (int k = 0; k < 3; ++k)
        EXPECT_LT(glm::distance(s.point->points[std::size_t(k)], e.sca[std::size_t(k)]), 1e-4f);
    // The same pixel in the right view: one point, drawn in the right half.
    s.inspect(50, 95, 1, 200, 100);
    ASSERT_TRUE(s.point.has_value());
    EXPECT_FALSE(s.point->perVertex());
    const VectorsLayout r = layoutVectors(*s.point, s.scene, 200, 100, 2, 0.2f);
    EXPECT_NEAR(r.pixel.x, 150.5f, 0.6f);
}

TEST(Session, EachViewIsLabelledWithItsShadingNormalsAndSpecular) {
    Session s;
    s.setScene(defaultScene(), "default");
    s.split.enabled = true;
    s.split.heatMap = true;
    EXPECT_EQ(s.viewLabel(0), "0: gouraud, vertex normals, phong R.v");
    EXPECT_EQ(s.viewLabel(1), "1: phong, vertex normals, phong R.v");
    EXPECT_EQ(s.viewLabel(2), "2: difference |left - right|");
    s.scene.specular = SpecularModel::Blinn;
    s.scene.objects[0].spec.normals = NormalsMode::Face;
    EXPECT_EQ(s.viewLabel(1), "1: phong, mixed normals, blinn N.H");
    // Flat says what it lights with: the provoking vertex's own normal (the default), or the
    // faces' normals when the scene asks for them.
    s.split.left = Shading::Flat;
    EXPECT_EQ(s.viewLabel(0), "0: flat, mixed normals, blinn N.H");
    s.scene.flatNormal = FlatNormal::Face;
    EXPECT_EQ(s.viewLabel(0), "0: flat, lit with face normals, blinn N.H");
}

// --lang ca: the same labels in the catalogue's Catalan (the screenshot's and the window's).
TEST(Session, TheViewLabelsAreInTheViewersLanguage) {
    Session s;
    s.setScene(defaultScene(), "default");
    s.language = llum::Language::Catalan;
    s.split.enabled = true;
    s.split.heatMap = true;
    s.split.left = Shading::None;
    EXPECT_EQ(s.viewLabel(0), "0: cap, normals per vèrtex, phong R.v");
    EXPECT_EQ(s.viewLabel(1), "1: phong, normals per vèrtex, phong R.v");
    EXPECT_EQ(s.viewLabel(2), "2: diferència |esquerra - dreta|");
    s.scene.objects[0].spec.normals = NormalsMode::Face;
    EXPECT_EQ(s.viewLabel(1), "1: phong, normals mixtes, phong R.v");
    s.split.yours[0] = true;
    s.yoursStage = "per-vertex";
    EXPECT_EQ(s.viewLabel(0), "0: el teu, cap shader obert");
    EXPECT_EQ(s.viewLabel(1), "1: phong (el teu és per-vertex), normals mixtes, phong R.v");
    s.language = llum::Language::Spanish;
    EXPECT_EQ(s.viewLabel(2), "2: diferencia |izquierda - derecha|");
}

TEST(LabInspector, AClippedVertexSaysClippedAndTheViewIsNumberedAsTheScript) {
    // Close over the floor: its two big triangles have corners behind the eye.
    Session s;
    s.setScene(defaultScene(), "default");
    s.scene.camera.eye = {0.0f, -0.2f, 1.0f};
    s.scene.camera.target = {0.0f, -0.6f, -2.0f};
    const PixelExplanation e = s.inspect(100, 95, 0, 200, 100);
    ASSERT_TRUE(e.hit);
    ASSERT_TRUE(e.clipped);
    EXPECT_TRUE(e.vertexClipped[0] || e.vertexClipped[1] || e.vertexClipped[2]);
    EXPECT_NE(s.inspection.find("clipped ("), std::string::npos) << s.inspection;
    EXPECT_EQ(s.inspection.find("window (0, 0, 0)"), std::string::npos) << s.inspection;
    EXPECT_EQ(s.inspectedView, 0);
}

// Issue 25 item 2: whatever the inspected pixel depends on recomputes it. After each change
// the inspector's text is the one a fresh inspection of the same pixel gives, and differs from
// the text before the change.
TEST(LabInspector, AChangeOfWhatThePixelDependsOnRecomputesIt) {
    Session s;
    s.setScene(defaultScene(), "default");
    s.scene.shading = Shading::Gouraud;
    // A pixel of the teapot (the default scene's object 0) in a 200x100 view, and in its left
    // half once the view is split.
    const PixelExplanation first = s.inspect(70, 50, 0, 200, 100);
    ASSERT_TRUE(first.hit);
    EXPECT_FALSE(s.refreshInspection(200, 100)); // nothing changed: nothing done
    const int inspections = s.inspections;

    auto fresh = [&] {
        Session t;
        t.scene = s.scene; // the changed scene, its meshes rebuilt as the window would
        t.split = s.split;
        t.inspect(70, 50, 0, 200, 100);
        return t.inspection;
    };
    const std::vector<std::pair<std::string, std::function<void()>>> changes = {
        {"shading phong", [&] { s.scene.shading = Shading::Phong; }},
        {"a light moved", [&] { s.scene.lights[0].position += glm::vec3(-2.0f, 1.0f, 0.5f); }},
        {"the material",
         [&] {
             Material m = Material::defaults();
             m.diffuse = {0.1f, 0.7f, 0.2f};
             s.setMaterial(0, m);
             s.scene.objects[0].mesh.setMaterial(m); // as ViewRenderer::sync does
         }},
        {"the camera", [&] { camera::orbit(s.scene.camera, 4.0f, 2.0f); }},
        {"the normals",
         [&] {
             s.scene.objects[0].spec.normals = NormalsMode::Face;
             buildObject(s.scene.objects[0]); // as ViewRenderer::sync does
         }},
        {"the student's program", [&] { s.yoursGeneration += 1; }},
        {"the split",
         [&] {
             s.split.enabled = true;
             s.split.left = Shading::Gouraud;
         }},
    };
    std::string before = s.inspection;
    for (const auto& [what, change] : changes) {
        change();
        EXPECT_TRUE(s.refreshInspection(200, 100)) << what;
        EXPECT_EQ(s.inspection, fresh()) << what;
        if (what != "the student's program") // the reference's explanation itself is the same
            EXPECT_NE(s.inspection, before) << what;
        before = s.inspection;
        EXPECT_FALSE(s.refreshInspection(200, 100)) << what << ": once is enough";
    }
    EXPECT_EQ(s.inspections, inspections + int(changes.size()));
    EXPECT_NE(s.inspection.find("gouraud"), std::string::npos) << s.inspection;
    // Another scene opened: nothing is inspected any more.
    s.setScene(defaultScene(), "default");
    EXPECT_FALSE(s.refreshInspection(200, 100));
    EXPECT_FALSE(s.inspected.has_value());
}

// Issue 25 item 1: the reference beside a "yours" side says whether it follows the stage llum
// check read in the student's program.
TEST(Session, TheReferenceLabelSaysWhetherItFollowsTheStudentsStage) {
    Session s;
    s.setScene(defaultScene(), "default");
    s.split.enabled = true;
    s.split.yours = {true, false};
    s.split.right = Shading::Gouraud;
    s.shaderNames = "a.vert + b.frag";
    EXPECT_EQ(s.viewLabel(1), "1: gouraud, vertex normals, phong R.v"); // not known yet
    s.yoursStage = "per-vertex";
    EXPECT_EQ(s.viewLabel(0), "0: yours, a.vert + b.frag");
    EXPECT_EQ(s.viewLabel(1), "1: gouraud (your stage), vertex normals, phong R.v");
    s.split.right = Shading::Phong; // the user picked another one since
    EXPECT_EQ(s.viewLabel(1), "1: phong (yours is per-vertex), vertex normals, phong R.v");
    s.yoursStage = "per-fragment";
    EXPECT_EQ(s.viewLabel(1), "1: phong (your stage), vertex normals, phong R.v");
    s.watch = "L@31";
    EXPECT_EQ(s.viewLabel(0), "0: yours, watch L@31");
}

TEST(LabScript, InspectOnYoursAndWatchAreHandedToTheWindow) {
    Session s;
    s.setScene(defaultScene(), "default");
    s.split.enabled = true;
    s.split.yours = {true, false};
    const Script script = Script::parse("inspect 20 30 0\ninspect 20 30 1\nwatch N@12\nwatch "
                                        "off\ninspector\n",
                                        "t.txt");
    const std::vector<ScriptLine>& l = script.lines();
    EXPECT_EQ(apply(l[0], s, 200, 100).kind, Action::Inspect); // printed with its trace
    EXPECT_TRUE(s.inspectedYours());
    const Action printed = apply(l[1], s, 200, 100); // the reference: printed now
    EXPECT_EQ(printed.kind, Action::Print);
    EXPECT_EQ(printed.text, s.inspection);
    EXPECT_FALSE(s.inspectedYours());
    const Action w = apply(l[2], s, 200, 100);
    EXPECT_EQ(w.kind, Action::Watch);
    EXPECT_EQ(s.watch, "N@12");
    apply(l[3], s, 200, 100);
    EXPECT_EQ(s.watch, "");
    EXPECT_EQ(apply(l[4], s, 200, 100).kind, Action::Inspector);
}

// The keys of docs/viewer.md, by their character: each changes what it names, P and Esc ask
// the window.
TEST(LabInput, TheKeysChangeTheSessionAsTheirLettersSay) {
    Session s;
    s.setScene(defaultScene(), "default");
    EXPECT_EQ(pressKey(s, '2'), KeyAction::None);
    EXPECT_EQ(s.scene.shading, Shading::Flat);
    pressKey(s, '4');
    EXPECT_EQ(s.scene.shading, Shading::Phong);
    const Projection p = s.scene.camera.projection;
    pressKey(s, 'O');
    EXPECT_NE(s.scene.camera.projection, p);
    camera::orbit(s.scene.camera, 30.0f, 10.0f);
    pressKey(s, 'R');
    EXPECT_EQ(s.scene.camera.eye, s.home.eye);
    EXPECT_EQ(s.scene.camera.projection, s.home.projection);
    pressKey(s, 'S');
    pressKey(s, 'D');
    pressKey(s, 'W');
    pressKey(s, 'N');
    pressKey(s, 'L');
    pressKey(s, 'H');
    EXPECT_TRUE(s.split.enabled);
    EXPECT_TRUE(s.split.heatMap);
    EXPECT_TRUE(s.overlays.wireframe);
    EXPECT_TRUE(s.overlays.vertexNormals);
    EXPECT_TRUE(s.overlays.lightMarkers);
    EXPECT_FALSE(s.overlays.faceNormals);
    EXPECT_TRUE(s.help);
    EXPECT_EQ(pressKey(s, 'P'), KeyAction::Screenshot);
    EXPECT_EQ(pressKey(s, KEY_ESCAPE), KeyAction::Quit);
    EXPECT_EQ(pressKey(s, 'Z'), KeyAction::None);
}

// A click that does not move inspects the pixel of the view it is in; a left drag orbits by
// 0.4 degrees a pixel (the eye keeps its distance); the wheel zooms 1.1 times a step.
TEST(LabInput, AClickInspectsADragOrbitsTheWheelZooms) {
    Session s;
    s.setScene(defaultScene(), "default");
    s.split.enabled = true;
    Mouse mouse;
    mouse.update({{250.0f, 40.0f}, true}, s, 400, 100);
    mouse.update({{250.0f, 40.0f}, false}, s, 400, 100);
    ASSERT_TRUE(s.inspected.has_value());
    EXPECT_EQ(*s.inspected, glm::ivec2(50, 40)); // the right view's own pixel
    EXPECT_EQ(s.inspectedView, 1);

    Camera expected = s.scene.camera;
    camera::orbit(expected, 0.4f * 30.0f, 0.4f * -10.0f);
    const float distance = glm::length(s.scene.camera.eye - s.scene.camera.target);
    mouse.update({{100.0f, 50.0f}, true}, s, 400, 100);
    mouse.update({{130.0f, 40.0f}, true}, s, 400, 100);
    mouse.update({{130.0f, 40.0f}, false}, s, 400, 100);
    EXPECT_LT(glm::length(s.scene.camera.eye - expected.eye), 1e-5f);
    EXPECT_NEAR(glm::length(s.scene.camera.eye - s.scene.camera.target), distance, 1e-4f);
    EXPECT_EQ(s.inspections, 1); // the drag inspected nothing

    camera::zoom(expected, 1.1f);
    Pointer wheel{{100.0f, 50.0f}};
    wheel.scroll = 1.0;
    mouse.update(wheel, s, 400, 100);
    EXPECT_LT(glm::length(s.scene.camera.eye - expected.eye), 1e-5f);
    wheel.overPanel = true; // the panel's: the 3D area does not zoom
    mouse.update(wheel, s, 400, 100);
    EXPECT_LT(glm::length(s.scene.camera.eye - expected.eye), 1e-5f);
}

// With the markers shown, a drag that starts on a point light's marker moves the light with
// the pointer, at its depth, and selects it.
TEST(LabInput, ADragOnALightsMarkerMovesTheLight) {
    Session s;
    s.setScene(defaultScene(), "default");
    s.overlays.lightMarkers = true;
    s.scene.lights.resize(1);
    Light& l = s.scene.lights[0];
    l.directional = false;
    l.space = Space::World;
    l.position = s.scene.camera.target + glm::vec3(0.3f, 0.2f, 0.0f);
    const glm::vec3 at = camera::project(s.scene.camera, l.position, 200, 100);
    Mouse mouse;
    mouse.update({{at.x, at.y}, true}, s, 200, 100);
    mouse.update({{at.x + 20.0f, at.y - 10.0f}, true}, s, 200, 100);
    const glm::vec3 now = camera::project(s.scene.camera, l.position, 200, 100);
    EXPECT_NEAR(now.x, at.x + 20.0f, 1e-2f);
    EXPECT_NEAR(now.y, at.y - 10.0f, 1e-2f);
    EXPECT_NEAR(now.z, at.z, 1e-5f);
    EXPECT_EQ(s.selectedLight, 0);
}

// The reference side follows the stage llum check read in the student's program, once it is
// known, and only beside a "yours" side.
TEST(LabSession, TheReferenceSideFollowsTheStudentsStage) {
    Session s;
    s.setScene(defaultScene(), "default");
    s.split.enabled = true;
    s.split.yours = {true, false};
    s.split.right = Shading::Phong;
    EXPECT_EQ(s.followStage(), std::nullopt); // not read yet
    s.yoursStage = "per-vertex";
    EXPECT_EQ(s.followStage(), Shading::Gouraud);
    EXPECT_EQ(s.split.right, Shading::Gouraud);
    EXPECT_EQ(s.followStage(), std::nullopt); // already there
    s.yoursStage = "per-fragment";
    s.split.yours = {false, true};
    s.split.left = Shading::Flat;
    EXPECT_EQ(s.followStage(), Shading::Phong);
    EXPECT_EQ(s.split.left, Shading::Phong);
    s.split.yours = {true, true}; // no reference side
    s.split.left = s.split.right = Shading::Flat;
    EXPECT_EQ(s.followStage(), std::nullopt);
    EXPECT_EQ(s.split.right, Shading::Flat);
}

// A number is one as std::from_chars reads it, on the page's build too (which has no float
// from_chars): no '+', no hex, nothing after it, finite.
TEST(LabScript, NumbersAreFromCharsNumbers) {
    for (const char* good : {"1", "-2.5", ".5", "5.", "1e-3", "-0", "3E2"})
        EXPECT_EQ(parseError(std::string("ambient ") + good + " 0 0\n"), "") << good;
    for (const char* bad : {"+1", "0x10", "-0x1p3", "1.5x", "inf", "nan", "1e50", "-", "1,5"})
        EXPECT_NE(parseError(std::string("ambient ") + bad + " 0 0\n"), "") << bad;
    Session s;
    s.setScene(defaultScene(), "");
    run(s, "ambient 0.1 2.5e-1 .75\n");
    EXPECT_EQ(s.scene.ambient, glm::vec3(0.1f, 0.25f, 0.75f));
}
