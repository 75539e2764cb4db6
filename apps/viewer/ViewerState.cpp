#include "ViewerState.h"

#include "llum/Error.h"
#include "llum/Names.h"
#include "llum/SceneWriter.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <utility>

namespace llum::viewer {

void ViewerState::setScene(Scene s, std::filesystem::path from) {
    scene = std::move(s);
    home = scene.camera;
    source = std::move(from);
    selectedObject = 0;
    selectedLight = 0;
    inspected.reset();
    point.reset();
    inspection.clear();
    trace.clear();
    tracing = false;
    dirty.assign(scene.objects.size(), 0);
    reuploadAll = true;
}

Object* ViewerState::object() {
    if (selectedObject < 0 || std::size_t(selectedObject) >= scene.objects.size())
        return nullptr;
    return &scene.objects[std::size_t(selectedObject)];
}

Light* ViewerState::light() {
    if (selectedLight < 0 || std::size_t(selectedLight) >= scene.lights.size())
        return nullptr;
    return &scene.lights[std::size_t(selectedLight)];
}

void ViewerState::markRebuild(std::size_t i) {
    dirty.resize(scene.objects.size(), 0);
    dirty.at(i) |= REBUILD;
}

void ViewerState::markMaterial(std::size_t i) {
    dirty.resize(scene.objects.size(), 0);
    dirty.at(i) |= MATERIAL;
}

bool ViewerState::addLight() {
    if (scene.lights.size() >= std::size_t(MAX_LIGHTS))
        return false;
    Light l;
    l.position = scene.camera.eye;
    l.space = Space::World;
    scene.lights.push_back(l);
    selectedLight = int(scene.lights.size()) - 1;
    return true;
}

void ViewerState::removeLight(std::size_t i) {
    if (i >= scene.lights.size())
        return;
    scene.lights.erase(scene.lights.begin() + std::ptrdiff_t(i));
    selectedLight = std::clamp(selectedLight, 0, std::max(0, int(scene.lights.size()) - 1));
}

void ViewerState::attachLight(std::size_t i, bool attached) {
    Light& l = scene.lights.at(i);
    const Space want = attached ? Space::Eye : Space::World;
    if (l.space == want)
        return;
    const glm::mat4 view = scene.camera.view();
    const glm::mat4 m = attached ? view : glm::inverse(view);
    l.position = glm::vec3(m * glm::vec4(l.position, 1.0f));
    l.direction = glm::normalize(glm::vec3(m * glm::vec4(l.direction, 0.0f)));
    l.space = want;
}

void ViewerState::setMaterial(std::size_t i, const Material& m) {
    scene.objects.at(i).spec.material = m;
    markMaterial(i);
}

std::string ViewerState::viewLabel(int view) const {
    const std::string n = std::to_string(view) + ": ";
    if (view >= 2)
        return n + "difference |left - right|";
    if (split.enabled && split.yours[std::size_t(view)] && !watch.empty())
        return n + "yours, watch " + watch;
    if (split.enabled && split.yours[std::size_t(view)])
        return n + "yours, " + (shaderNames.empty() ? "no shaders open" : shaderNames);
    const Shading shading = split.enabled ? (view == 0 ? split.left : split.right) : scene.shading;
    // A reference beside a "yours" side says whether it follows the stage llum check read in
    // the student's program (per-vertex: gouraud; per-fragment: phong).
    std::string stage;
    if (split.enabled && split.yours[std::size_t(1 - view)] && !yoursStage.empty()) {
        const Shading follows = yoursStage == "per-vertex" ? Shading::Gouraud : Shading::Phong;
        stage = shading == follows ? " (your stage)" : " (yours is " + yoursStage + ")";
    }
    std::string normals;
    for (const Object& o : scene.objects) {
        const std::string mine = std::string(format(o.spec.normals)) + " normals";
        normals = normals.empty() || normals == mine ? mine : "mixed normals";
    }
    // Flat lights with each triangle's face normal whatever the meshes carry (litWithFaceNormals).
    if (shading == Shading::Flat && scene.flatNormal == FlatNormal::Face && !normals.empty())
        normals = "lit with face normals";
    const char* specular = scene.specular == SpecularModel::Blinn ? "blinn N.H" : "phong R.v";
    return n + toString(shading) + stage + (normals.empty() ? "" : ", " + normals) + ", " +
           specular;
}

std::size_t ViewerState::triangles() const {
    std::size_t n = 0;
    for (const Object& o : scene.objects)
        n += o.mesh.triangleCount();
    return n;
}

float ViewerState::sceneScale() const {
    return llum::sceneScale(scene);
}

namespace {

// The student's colour at the pixel beside the reference's (the CPU pipeline's, explained
// below it) and the difference per channel.
std::string yoursAgainstReference(const Image& yours, const PixelExplanation& e, int x, int y,
                                  Shading reference) {
    if (x < 0 || y < 0 || x >= yours.width || y >= yours.height)
        return "yours: not drawn yet at this size\n\n";
    const glm::u8vec4 s = yours.at(x, y), r = e.rgba8;
    char text[256];
    std::snprintf(text, sizeof text,
                  "yours (the student's program): %d %d %d\n"
                  "reference (%s, explained below): %d %d %d\n"
                  "difference yours - reference: %+d %+d %+d\n\n",
                  s.r, s.g, s.b, toString(reference), r.r, r.g, r.b, int(s.r) - int(r.r),
                  int(s.g) - int(r.g), int(s.b) - int(r.b));
    return text;
}

} // namespace

Shading ViewerState::referenceShading(int view) const {
    const int other = 1 - view;
    return split.yours[std::size_t(other)] ? Shading::Phong : other == 0 ? split.left : split.right;
}

bool ViewerState::inspectedYours() const {
    return inspected && split.enabled && inspectedView >= 0 && inspectedView < 2 &&
           split.yours[std::size_t(inspectedView)];
}

std::string ViewerState::inspectionKey(int width, int height) const {
    std::string key = sceneJson(scene, "");
    char more[256];
    std::snprintf(more, sizeof more, "|%d %d %d %d %d %d %d|%d %d|%d|", int(split.enabled),
                  int(split.left), int(split.right), int(split.heatMap), int(split.yours[0]),
                  int(split.yours[1]), split.views(), width, height, yoursGeneration);
    key += more;
    if (referenceLight) {
        const Light& l = *referenceLight;
        std::snprintf(more, sizeof more, "%d %d %a %a %a %a %a %a %a %a %a", int(l.directional),
                      int(l.space), double(l.position.x), double(l.position.y),
                      double(l.position.z), double(l.direction.x), double(l.direction.y),
                      double(l.direction.z), double(l.color.r), double(l.color.g),
                      double(l.color.b));
        key += more;
    }
    return key;
}

bool ViewerState::refreshInspection(int width, int height) {
    if (!inspected || inspectionKey(width, height) == inspectedKey)
        return false;
    inspect(inspected->x, inspected->y, inspectedView, width, height);
    return true;
}

PixelExplanation ViewerState::inspect(int x, int y, int view, int width, int height) {
    inspected = glm::ivec2(x, y);
    inspectedView = view;
    inspectedArea = glm::ivec2(width, height);
    inspectedKey = inspectionKey(width, height);
    ++inspections;
    trace.clear();
    // The view's own settings: its size in a split, and its side's shading.
    const int n = split.views();
    const Shading shading = scene.shading;
    const ImageSettings image = scene.image;
    scene.image.width = std::max(1, width / n);
    scene.image.height = std::max(1, height);
    if (split.enabled)
        scene.shading = view == 0 ? split.left : split.right;
    const bool yours = split.enabled && view >= 0 && view < 2 && split.yours[std::size_t(view)];
    if (yours)
        scene.shading = referenceShading(view);
    PixelExplanation e;
    point.reset();
    // The reference sides are lit by the light the student's shader fixes, once it is known
    // (ViewRenderer): so is their explanation.
    std::vector<Light> lights;
    if (referenceLight)
        lights = std::exchange(scene.lights, {*referenceLight});
    try {
        if (view >= 2)
            throw UsageError("the heat map view shows a difference, not a pipeline: click the "
                             "left or right view");
        e = explainPixel(scene, x, y);
        inspection =
            (yours ? yoursAgainstReference(yoursImages[std::size_t(view)], e, x, y, scene.shading)
                   : std::string()) +
            explanationText(e, scene);
        point = InspectedPoint::from(e, scene, view);
    } catch (const Error& err) {
        inspection = err.what();
    }
    if (!lights.empty())
        scene.lights = std::move(lights);
    scene.shading = shading;
    scene.image = image;
    return e;
}

} // namespace llum::viewer
