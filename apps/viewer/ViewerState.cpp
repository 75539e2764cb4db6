#include "ViewerState.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"
#include "llum/lab/SceneEdits.h"
#include "llum/scene/SceneWriter.h"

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

void ViewerState::addLight() {
    selectedLight = int(lab::edit::addLight(scene));
}

void ViewerState::removeLight(int i) {
    lab::edit::removeLight(scene, i);
    selectedLight = std::clamp(selectedLight, 0, std::max(0, int(scene.lights.size()) - 1));
}

void ViewerState::attachLight(std::size_t i, bool attached) {
    lab::edit::attach(scene.lights.at(i), scene.camera, attached);
}

void ViewerState::setMaterial(std::size_t i, const Material& m) {
    scene.objects.at(i).spec.material = m;
    markMaterial(i);
}

std::string ViewerState::viewLabel(int view) const {
    return lab::viewLabel(split, scene, view, {shaderNames, watch, yoursStage});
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

bool ViewerState::inspectedYours() const {
    return inspected && split.isYours(inspectedView);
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
        scene.shading = split.shading(view, scene.shading);
    const bool yours = split.isYours(view);
    if (yours)
        scene.shading = split.referenceShading(view);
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
