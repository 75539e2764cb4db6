// llum_lab's scene edits (llum/lab/SceneEdits.h): the values both front ends take, refused with
// the one message each, and what an accepted edit leaves in the scene.
#include "llum/lab/SceneEdits.h"

#include "llum/core/Error.h"
#include "llum/core/Primitives.h"

#include <gtest/gtest.h>

#include <glm/matrix.hpp>

#include <cmath>
#include <limits>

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
