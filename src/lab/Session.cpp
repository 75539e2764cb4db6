#include "llum/lab/Session.h"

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

namespace llum::lab {

void Session::setScene(Scene s, std::filesystem::path from) {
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

Object* Session::object() {
    if (selectedObject < 0 || std::size_t(selectedObject) >= scene.objects.size())
        return nullptr;
    return &scene.objects[std::size_t(selectedObject)];
}

Light* Session::light() {
    if (selectedLight < 0 || std::size_t(selectedLight) >= scene.lights.size())
        return nullptr;
    return &scene.lights[std::size_t(selectedLight)];
}

void Session::markRebuild(std::size_t i) {
    dirty.resize(scene.objects.size(), 0);
    dirty.at(i) |= REBUILD;
}

void Session::markMaterial(std::size_t i) {
    dirty.resize(scene.objects.size(), 0);
    dirty.at(i) |= MATERIAL;
}

void Session::addLight() {
    selectedLight = int(lab::edit::addLight(scene));
}

void Session::removeLight(int i) {
    lab::edit::removeLight(scene, i);
    selectedLight = std::clamp(selectedLight, 0, std::max(0, int(scene.lights.size()) - 1));
}

void Session::attachLight(std::size_t i, bool attached) {
    lab::edit::attach(scene.lights.at(i), scene.camera, attached);
}

void Session::setMaterial(std::size_t i, const Material& m) {
    scene.objects.at(i).spec.material = m;
    markMaterial(i);
}

std::string Session::viewLabel(int view) const {
    return lab::viewLabel(split, scene, view, {shaderNames, watch, yoursStage}, language);
}

std::optional<Shading> Session::followStage() {
    if (yoursStage.empty() || !split.enabled || split.yours[0] == split.yours[1])
        return std::nullopt;
    const Shading follows = yoursStage == "per-vertex" ? Shading::Gouraud : Shading::Phong;
    Shading& reference = split.yours[0] ? split.right : split.left;
    if (reference == follows)
        return std::nullopt;
    reference = follows;
    return follows;
}

std::size_t Session::triangles() const {
    std::size_t n = 0;
    for (const Object& o : scene.objects)
        n += o.mesh.triangleCount();
    return n;
}

float Session::sceneScale() const {
    return llum::sceneScale(scene);
}

namespace {

// The student's colour at the pixel beside the reference's (the CPU pipeline's, explained
// below it) and the difference per channel.
std::string yoursAgainstReference(const Image& yours, const PixelExplanation& e, int x, int y,
                                  Shading reference, Language l) {
    if (x < 0 || y < 0 || x >= yours.width || y >= yours.height)
        return message("view.yours-not-drawn", l) + "\n\n";
    const glm::u8vec4 s = yours.at(x, y), r = e.rgba8;
    char mine[64], theirs[64], difference[64];
    std::snprintf(mine, sizeof mine, "%d %d %d", s.r, s.g, s.b);
    std::snprintf(theirs, sizeof theirs, "%d %d %d", r.r, r.g, r.b);
    std::snprintf(difference, sizeof difference, "%+d %+d %+d", int(s.r) - int(r.r),
                  int(s.g) - int(r.g), int(s.b) - int(r.b));
    return message("view.yours-colour", l, {mine}) + "\n" +
           message("view.reference-colour", l, {toString(reference), theirs}) + "\n" +
           message("view.difference-colour", l, {difference}) + "\n\n";
}

} // namespace

bool Session::inspectedYours() const {
    return inspected && split.isYours(inspectedView);
}

std::string Session::inspectionKey(int width, int height) const {
    std::string key = sceneJson(scene, "");
    char more[256];
    // The language too: the inspector's own lines are in it.
    std::snprintf(more, sizeof more, "|%d %d %d %d %d %d %d|%d %d|%d|%d|", int(split.enabled),
                  int(split.left), int(split.right), int(split.heatMap), int(split.yours[0]),
                  int(split.yours[1]), split.views(), width, height, yoursGeneration,
                  int(language));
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

bool Session::refreshInspection(int width, int height) {
    if (!inspected || inspectionKey(width, height) == inspectedKey)
        return false;
    inspect(inspected->x, inspected->y, inspectedView, width, height);
    return true;
}

PixelExplanation Session::inspect(int x, int y, int view, int width, int height) {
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
            throw UsageError(message("view.heat-not-pipeline", language));
        e = explainPixel(scene, x, y);
        inspection = (yours ? yoursAgainstReference(yoursImages[std::size_t(view)], e, x, y,
                                                    scene.shading, language)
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

} // namespace llum::lab
