// llum_lab's scene edits (llum/lab/SceneEdits.h): the values both front ends take, refused with
// the one message each, and what an accepted edit leaves in the scene.
#include "llum/lab/SceneEdits.h"

#include "llum/core/Error.h"
#include "llum/core/Primitives.h"
#include "llum/scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <glm/matrix.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace llum;
namespace edit = llum::lab::edit;

namespace {

// The message a call throws, "" when it throws none.
template <class F> std::string refusal(F&& f) {
    try {
        f();
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

Scene twoLights() {
    Scene s;
    s.camera.eye = {0, 0, 4};
    s.lights.resize(2);
    return s;
}

constexpr float NaN = std::numeric_limits<float>::quiet_NaN();

} // namespace

TEST(LabEdits, LightsAndObjectsByIndex) {
    Scene s = twoLights();
    EXPECT_EQ(&edit::light(s, 1), &s.lights[1]);
    EXPECT_EQ(refusal([&] { edit::light(s, 2); }),
              "light 2: the scene has 2 light(s), numbered from 0");
    EXPECT_EQ(refusal([&] { edit::light(s, -1); }),
              "light -1: the scene has 2 light(s), numbered from 0");
    EXPECT_EQ(refusal([&] { edit::object(s, 0); }),
              "object 0: the scene has 0 object(s), numbered from 0");
}

TEST(LabEdits, ALightsPositionDirectionAndColour) {
    Scene s = twoLights();
    Light& l = s.lights[0];
    edit::setDirection(l, {0, 0, -2});
    EXPECT_TRUE(l.directional);
    EXPECT_EQ(l.direction, glm::vec3(0, 0, -1)); // normalised
    edit::setPosition(l, {1, 2, 3});
    EXPECT_FALSE(l.directional);
    EXPECT_EQ(l.position, glm::vec3(1, 2, 3));
    const std::string zero = "a light's direction is three finite numbers, not the zero vector";
    EXPECT_EQ(refusal([&] { edit::setDirection(l, {0, 0, 0}); }), zero);
    EXPECT_EQ(refusal([&] { edit::setDirection(l, {NaN, 0, 1}); }), zero);
    EXPECT_EQ(refusal([&] {
                  edit::setPosition(l, {0, INFINITY, 0});
              }),
              "a light's position is three finite numbers");
    EXPECT_FALSE(l.directional); // a refused edit changes nothing
    EXPECT_EQ(l.position, glm::vec3(1, 2, 3));
    edit::setColour(l, {0.5f, 0.0f, 2.0f}); // over 1 is allowed: a bright light
    EXPECT_EQ(l.color, glm::vec3(0.5f, 0.0f, 2.0f));
    const std::string colour = "a colour is three finite numbers, none negative";
    EXPECT_EQ(refusal([&] { edit::setColour(l, {0.5f, -0.1f, 0}); }), colour);
    EXPECT_EQ(refusal([&] { edit::setColour(l, {NaN, 0, 0}); }), colour);
    EXPECT_EQ(l.color, glm::vec3(0.5f, 0.0f, 2.0f));
}

TEST(LabEdits, AttachingMovesALightIntoTheEyesSpaceWhereItIs) {
    Scene s = twoLights();
    Light& l = s.lights[0];
    l.position = {1, 0, 0};
    l.space = Space::World;
    edit::attach(l, s.camera, true);
    // The camera at (0, 0, 4) looking at the origin: the eye space is the world shifted by -4
    // in z, so (1, 0, 0) is (1, 0, -4) there.
    EXPECT_EQ(l.space, Space::Eye);
    EXPECT_NEAR(l.position.x, 1.0f, 1e-6f);
    EXPECT_NEAR(l.position.y, 0.0f, 1e-6f);
    EXPECT_NEAR(l.position.z, -4.0f, 1e-6f);
    edit::attach(l, s.camera, true); // already: nothing
    EXPECT_NEAR(l.position.z, -4.0f, 1e-6f);
    edit::attach(l, s.camera, false);
    EXPECT_EQ(l.space, Space::World);
    EXPECT_NEAR(l.position.z, 0.0f, 1e-6f);
}

TEST(LabEdits, AddingAndRemovingLights) {
    Scene s = twoLights();
    s.lights[1].color = {0.1f, 0.2f, 0.3f};
    EXPECT_EQ(edit::addLight(s), 2u);
    EXPECT_EQ(s.lights[2].position, glm::vec3(0, 0, 4)); // at the eye
    EXPECT_EQ(s.lights[2].space, Space::World);
    EXPECT_EQ(s.lights[2].color, glm::vec3(1.0f)); // white
    while (s.lights.size() < std::size_t(MAX_LIGHTS))
        edit::addLight(s);
    EXPECT_EQ(refusal([&] { edit::addLight(s); }),
              "the scene has 8 lights already, the most there can be");
    EXPECT_EQ(s.lights.size(), 8u);
    edit::removeLight(s, 0);
    EXPECT_EQ(s.lights.size(), 7u);
    EXPECT_EQ(s.lights[0].color, glm::vec3(0.1f, 0.2f, 0.3f)); // the next moved down
    EXPECT_EQ(refusal([&] { edit::removeLight(s, 7); }),
              "light 7: the scene has 7 light(s), numbered from 0");
}

TEST(LabEdits, AMaterialIsCheckedWhole) {
    Material m = Material::defaults();
    m.shininess = 0.0f; // allowed: no specular term at all (docs/model.md)
    EXPECT_EQ(edit::material(m).shininess, 0.0f);
    m.shininess = -1.0f;
    EXPECT_EQ(refusal([&] { edit::material(m); }),
              "the shininess n is a finite number, not negative");
    m.shininess = 10.0f;
    m.diffuse = {0.2f, -0.01f, 0.2f};
    EXPECT_EQ(refusal([&] { edit::material(m); }),
              "a colour is three finite numbers, none negative");
}

TEST(LabEdits, NormalsAndSubdivisionsByWhatTheObjectIs) {
    ObjectSpec quad;
    quad.primitive = Primitive::Quad;
    ObjectSpec model; // a model: no primitive
    edit::setNormals(model, NormalsMode::File);
    EXPECT_EQ(model.normals, NormalsMode::File);
    EXPECT_EQ(refusal([&] { edit::setNormals(quad, NormalsMode::File); }),
              "a primitive has no file normals (use vertex or face)");
    edit::setNormals(quad, NormalsMode::Face);
    EXPECT_EQ(quad.normals, NormalsMode::Face);

    const PrimitiveParameter* p = findParameter(Primitive::Quad, "subdivisions");
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(edit::takesSubdivisions(quad));
    EXPECT_FALSE(edit::takesSubdivisions(model));
    edit::setSubdivisions(quad, p->max);
    EXPECT_EQ(quad.*p->field, p->max);
    const std::string ranges = "subdivisions apply to " + parameterRanges("subdivisions");
    EXPECT_EQ(refusal([&] { edit::setSubdivisions(quad, p->max + 1); }),
              ranges + ", not " + std::to_string(p->max + 1));
    EXPECT_EQ(refusal([&] { edit::setSubdivisions(quad, p->min - 1); }),
              ranges + ", not " + std::to_string(p->min - 1));
    EXPECT_EQ(quad.*p->field, p->max);
    ObjectSpec cube;
    cube.primitive = Primitive::Cube;
    EXPECT_EQ(refusal([&] { edit::setSubdivisions(cube, 2); }), ranges);
    EXPECT_EQ(refusal([&] { edit::setSubdivisions(model, 2); }), ranges);
}

namespace {

// A quad of 2 subdivisions and a cube, their meshes built as a scene file's are.
Scene quadAndCube() {
    Scene s;
    s.objects.resize(2);
    s.objects[0].spec.primitive = Primitive::Quad;
    s.objects[0].spec.subdivisions = 2;
    s.objects[1].spec.primitive = Primitive::Cube;
    for (Object& o : s.objects)
        buildObject(o);
    return s;
}

} // namespace

// The page's controls: every object at once, each mesh rebuilt; a refused value changes none.
TEST(LabEdits, ThePagesEditsActOnEveryObjectAndRebuildIt) {
    Scene s = quadAndCube();
    EXPECT_EQ(s.objects[0].mesh.triangleCount(), 2u * 2u * 2u); // 2 x 2 cells, 2 triangles each
    edit::setSubdivisions(s, 5);
    EXPECT_EQ(s.objects[0].spec.subdivisions, 5);
    EXPECT_EQ(s.objects[0].mesh.triangleCount(), 2u * 5u * 5u);
    EXPECT_EQ(s.objects[1].mesh.triangleCount(), 12u); // the cube takes none
    Scene cube;
    cube.objects = {s.objects[1]};
    EXPECT_EQ(refusal([&] { edit::setSubdivisions(cube, 3); }),
              "no object of this scene takes subdivisions (" + parameterRanges("subdivisions") +
                  ")");

    s.objects[1].mesh = Mesh{}; // rebuilt by the edit, whatever it was
    edit::setWeighting(s, "angle");
    EXPECT_EQ(s.objects[0].spec.weighting, Weighting::Angle);
    EXPECT_EQ(s.objects[1].spec.weighting, Weighting::Angle);
    EXPECT_EQ(s.objects[1].mesh.triangleCount(), 12u);
    EXPECT_EQ(refusal([&] { edit::setWeighting(s, "equal"); }),
              "the weighting is uniform, area or angle, not \"equal\"");

    s.objects[1].spec.preferFileNormals = true;
    edit::setNormals(s, "face");
    EXPECT_EQ(s.objects[0].spec.normals, NormalsMode::Face);
    EXPECT_EQ(s.objects[1].spec.normals, NormalsMode::Face);
    EXPECT_FALSE(s.objects[1].spec.preferFileNormals);
    EXPECT_EQ(refusal([&] { edit::setNormals(s, "file"); }),
              "normals are face or vertex, not \"file\"");
    EXPECT_EQ(s.objects[0].spec.normals, NormalsMode::Face);
}

TEST(LabEdits, ThePagesMaterialAndLightPosition) {
    const Material m = edit::material(
        std::vector<float>{0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f, 12.0f});
    EXPECT_EQ(m.ambient, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(m.diffuse, glm::vec3(0.4f, 0.5f, 0.6f));
    EXPECT_EQ(m.specular, glm::vec3(0.7f, 0.8f, 0.9f));
    EXPECT_EQ(m.shininess, 12.0f);
    EXPECT_EQ(refusal([&] { edit::material(std::vector<float>(9, 0.5f)); }),
              "a material is ten numbers (ka rgb, kd rgb, ks rgb, n), not 9");
    std::vector<float> negative(10, 0.5f);
    negative[4] = -0.5f;
    EXPECT_EQ(refusal([&] { edit::material(negative); }),
              "a colour is three finite numbers, none negative");

    Scene s = quadAndCube();
    edit::setMaterial(s.objects[1], m);
    EXPECT_EQ(s.objects[1].spec.material->diffuse, m.diffuse);
    ASSERT_TRUE(s.objects[1].mesh.uniformMaterial().has_value());
    EXPECT_EQ(s.objects[1].mesh.uniformMaterial()->diffuse, m.diffuse);

    Light l;
    l.directional = true;
    l.direction = {0, 0, -1};
    edit::movePosition(l, {1, 2, 3});
    EXPECT_EQ(l.position, glm::vec3(1, 2, 3));
    EXPECT_TRUE(l.directional); // a slider moves a position, it does not change the kind
    EXPECT_EQ(refusal([&] {
                  edit::movePosition(l, {1, NaN, 3});
              }),
              "a light's position is three finite numbers");
    EXPECT_EQ(l.position, glm::vec3(1, 2, 3));
}
