// llum_lab's controls (llum/lab/Controls.h): the page's controls as lines of the viewer's
// command language, run as one change with the script's messages; the meshes their edits
// leave out of date; a light dragged on the picture, checked by the test's own lookAt and
// perspective; and the values the controls show.
#include "llum/lab/Controls.h"

#include "llum/core/Error.h"
#include "llum/lab/Script.h"
#include "llum/scene/SceneLoader.h"
#include "llum/scene/SceneWriter.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <cmath>

using namespace llum;

namespace {

lab::Session pageSession() {
    lab::Session s;
    s.setScene(defaultScene(), {});
    s.scene.image.width = 256;
    s.scene.image.height = 192;
    return s;
}

// The message a call throws, "" when it throws none.
template <class F> std::string refusal(F&& f) {
    try {
        f();
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

// SPEC §3's camera, by hand: a world point to eye space, and eye space to the picture's
// pixels (row 0 at the top), as the browser test's toEye and eyeToPixel.
glm::vec3 toEye(const Camera& c, const glm::vec3& p) {
    const glm::vec3 f = glm::normalize(c.target - c.eye);
    const glm::vec3 s = glm::normalize(glm::cross(f, c.up));
    const glm::vec3 u = glm::cross(s, f);
    const glm::vec3 d = p - c.eye;
    return {glm::dot(s, d), glm::dot(u, d), -glm::dot(f, d)};
}

glm::vec2 toPixel(const Camera& c, const glm::vec3& e, float w, float h) {
    const double t = std::tan(double(c.fovy) * M_PI / 360.0);
    const double x = e.x / (t * w / h) / -e.z, y = e.y / t / -e.z;
    return {float((x + 1) / 2 * w), float((1 - y) / 2 * h)};
}

} // namespace

TEST(LabControls, ALineChangesWhatTheViewersScriptLineChanges) {
    lab::Session page = pageSession(), viewer = pageSession();
    const std::string lines = "shading gouraud\nspecular blinn\nlight 0 color 1 0.5 0\n"
                              "light 0 space eye\nsplit flat phong\nheatmap on";
    EXPECT_EQ(lab::runLines(page, lines), "");
    const lab::Script script = lab::Script::parse(lines, "t.txt");
    for (const lab::ScriptLine& l : script.lines())
        lab::apply(l, viewer, 256, 192);
    EXPECT_EQ(page.scene.shading, Shading::Gouraud);
    EXPECT_EQ(page.scene.specular, SpecularModel::Blinn);
    EXPECT_EQ(page.scene.lights[0].color, glm::vec3(1, 0.5f, 0));
    EXPECT_EQ(page.scene.lights[0].space, Space::Eye);
    EXPECT_TRUE(page.split.enabled && page.split.heatMap);
    EXPECT_EQ(page.split.left, Shading::Flat);
    EXPECT_EQ(sceneJson(page.scene, "/"), sceneJson(viewer.scene, "/"));
}

TEST(LabControls, AnErrorChangesNothingAndHasNoFilePlace) {
    lab::Session s = pageSession();
    const std::string before = sceneJson(s.scene, "/");
    // The first line is good, the second refers to a light the scene lacks: neither runs.
    EXPECT_EQ(lab::runLines(s, "shading flat\nlight 3 color 1 1 1"),
              "light 3: the scene has 1 light(s), numbered from 0");
    EXPECT_EQ(lab::runLines(s, "light 0 color -1 0 0"),
              "a colour is three finite numbers, none negative");
    EXPECT_EQ(lab::runLines(s, "shading bogus"),
              "malformed \"shading\" line (expected shading none|flat|gouraud|phong)");
    EXPECT_EQ(lab::runLines(s, "shine on"),
              "unknown command \"shine\" (see docs/viewer.md for the script language)");
    EXPECT_EQ(lab::runLines(s, "shading phong\nscreenshot x.png"),
              "\"screenshot\" asks a window for something: the controls change the lab alone");
    EXPECT_EQ(sceneJson(s.scene, "/"), before);
    EXPECT_FALSE(s.split.enabled);
}

TEST(LabControls, AMaterialLineReachesTheMeshOnceSettled) {
    lab::Session s = pageSession();
    EXPECT_TRUE(s.reuploadAll); // a new scene: everything goes up, nothing to rebuild
    EXPECT_TRUE(lab::settleEdits(s).empty());
    ASSERT_GE(s.scene.objects.size(), 2u);
    EXPECT_EQ(lab::runLines(s, "select 1\nmaterial ka 0.1 0.2 0.3\nmaterial kd 0 1 0\n"
                               "material ks 0.5 0.5 0.5\nmaterial n 40"),
              "");
    EXPECT_EQ(s.selectedObject, 1);
    EXPECT_EQ(lab::settleEdits(s), std::vector<std::size_t>{1});
    const std::optional<Material> m = s.scene.objects[1].mesh.uniformMaterial();
    ASSERT_TRUE(m);
    EXPECT_EQ(m->ambient, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(m->diffuse, glm::vec3(0, 1, 0));
    EXPECT_EQ(m->specular, glm::vec3(0.5f));
    EXPECT_EQ(m->shininess, 40.0f);
    EXPECT_TRUE(lab::settleEdits(s).empty());
    const nlohmann::json c = nlohmann::json::parse(lab::controlsJson(s));
    EXPECT_EQ(c["materials"][1], nlohmann::json({0.1f, 0.2f, 0.3f, 0, 1, 0, 0.5, 0.5, 0.5, 40}));
}

TEST(LabControls, ARebuiltObjectIsTheOneItsSpecBuilds) {
    lab::Session s = pageSession();
    lab::settleEdits(s);
    const std::vector<glm::vec3> smooth = s.scene.objects[1].mesh.normals;
    EXPECT_EQ(lab::runLines(s, "select 1\nnormals face"), "");
    EXPECT_EQ(s.scene.objects[1].mesh.normals, smooth); // not until settled
    ASSERT_EQ(lab::settleEdits(s), std::vector<std::size_t>{1});
    EXPECT_NE(s.scene.objects[1].mesh.normals, smooth);
    Object fresh;
    fresh.spec = s.scene.objects[1].spec;
    fresh.transform = s.scene.objects[1].transform;
    buildObject(fresh);
    EXPECT_EQ(fresh.spec.normals, NormalsMode::Face);
    EXPECT_EQ(s.scene.objects[1].mesh.positions, fresh.mesh.positions);
    EXPECT_EQ(s.scene.objects[1].mesh.normals, fresh.mesh.normals);
    EXPECT_EQ(s.scene.objects[1].mesh.indices, fresh.mesh.indices);
}

TEST(LabControls, AMeshThatCannotBeBuiltLeavesEveryMeshAsItWas) {
    lab::Session s = pageSession();
    ASSERT_GE(s.scene.objects.size(), 2u);
    const std::vector<glm::vec3> smooth = s.scene.objects[0].mesh.normals;
    EXPECT_EQ(lab::runLines(s, "select 0\nnormals face"), "");
    s.scene.objects[1].spec.primitive.reset(); // a model whose file has gone
    s.scene.objects[1].spec.mesh = "/nonexistent/gone.obj";
    s.markRebuild(1);
    EXPECT_THROW(lab::settleEdits(s), Error);
    EXPECT_EQ(s.scene.objects[0].mesh.normals, smooth);
    EXPECT_EQ(s.dirty, (std::vector<std::uint8_t>{lab::Session::REBUILD, lab::Session::REBUILD}));
}

TEST(LabControls, ADraggedLightStaysUnderThePointerAtItsDepth) {
    for (const bool split : {false, true}) {
        lab::Session s = pageSession();
        s.split.enabled = split;
        const Camera& c = s.scene.camera;
        const glm::vec3 eye = toEye(c, s.scene.lights[0].position);
        const glm::vec2 at = toPixel(c, eye, 256, 192);
        const float offset = split ? 256.0f : 0.0f; // the drag starts in the second view
        lab::dragLight(s, 0, {at.x + offset, at.y}, {at.x + offset + 40, at.y + 25});
        const glm::vec3 moved = toEye(c, s.scene.lights[0].position);
        EXPECT_NEAR(moved.z, eye.z, 1e-4);
        const glm::vec2 now = toPixel(c, moved, 256, 192);
        EXPECT_NEAR(now.x, at.x + 40, 0.01);
        EXPECT_NEAR(now.y, at.y + 25, 0.01);
    }
}

TEST(LabControls, ADragRefusesADirectionalLightAndOneBehindTheCamera) {
    lab::Session s = pageSession();
    s.scene.lights[0].directional = true;
    EXPECT_EQ(refusal([&] {
                  lab::dragLight(s, 0, {10, 10}, {20, 20});
              }),
              "light 0 is directional: it has no position to drag");
    s.scene.lights[0].directional = false;
    const Camera& c = s.scene.camera;
    s.scene.lights[0].position = c.eye + (c.eye - c.target); // behind the eye
    const glm::vec3 before = s.scene.lights[0].position;
    EXPECT_EQ(refusal([&] {
                  lab::dragLight(s, 0, {10, 10}, {20, 20});
              }),
              "light 0 is behind the camera: move it with the sliders");
    EXPECT_EQ(s.scene.lights[0].position, before);
    EXPECT_EQ(refusal([&] {
                  lab::dragLight(s, 1, {10, 10}, {20, 20});
              }),
              "light 1: the scene has 1 light(s), numbered from 0");
}

TEST(LabControls, TheControlsShowTheScenesValues) {
    lab::Session s = pageSession();
    EXPECT_EQ(lab::runLines(s, "light 0 color 0.25 0.5 1\nsplit gouraud phong"), "");
    const nlohmann::json c = nlohmann::json::parse(lab::controlsJson(s));
    EXPECT_EQ(c["shading"], toString(s.scene.shading));
    EXPECT_EQ(c["specular"], "phong");
    EXPECT_EQ(c["split"], true);
    EXPECT_EQ(c["width"], 256);
    EXPECT_EQ(c["height"], 192);
    EXPECT_EQ(c["normals"], "vertex");
    EXPECT_EQ(c["weighting"], "uniform");
    const Light& l = s.scene.lights[0];
    ASSERT_EQ(c["lights"].size(), 1u);
    EXPECT_EQ(c["lights"][0]["position"],
              nlohmann::json({l.position.x, l.position.y, l.position.z}));
    EXPECT_EQ(c["lights"][0]["color"], nlohmann::json({0.25, 0.5, 1}));
    EXPECT_EQ(c["lights"][0]["space"], "world");
    ASSERT_EQ(c["materials"].size(), s.scene.objects.size());
    // The default scene's quad takes subdivisions: its own is the first shown.
    int first = -1;
    for (const Object& o : s.scene.objects)
        if (first < 0 && o.spec.primitive == Primitive::Quad)
            first = o.spec.subdivisions;
    EXPECT_EQ(c["subdivisions"], first);
    s.scene.objects.clear();
    const nlohmann::json none = nlohmann::json::parse(lab::controlsJson(s));
    EXPECT_EQ(none["normals"], "");
    EXPECT_EQ(none["subdivisions"], -1);
}
