#include "llum/lab/Controls.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"
#include "llum/core/Primitives.h"
#include "llum/lab/CameraMoves.h"
#include "llum/lab/SceneEdits.h"
#include "llum/lab/Script.h"
#include "llum/scene/SceneLoader.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <exception>
#include <utility>

namespace llum::lab {

namespace {

// A script's message without the "FILE:LINE: " that Script::parse puts first (the lines of a
// control have no file): ":1: unknown command ..." is "unknown command ...".
std::string withoutPlace(const std::string& message) {
    if (message.rfind(':', 0) != 0)
        return message;
    const std::size_t end = message.find(": ", 1);
    return end == std::string::npos ? message : message.substr(end + 2);
}

nlohmann::json numbers(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}

} // namespace

std::string runLines(Session& s, std::string_view lines) {
    try {
        const Script script = Script::parse(lines, "");
        Session next = s;
        for (const ScriptLine& line : script.lines())
            if (apply(line, next, next.scene.image.width, next.scene.image.height).kind !=
                Action::None)
                throw UsageError("\"" + line.words[0] +
                                 "\" asks a window for something: the controls change the lab "
                                 "alone");
        s = std::move(next);
        return {};
    } catch (const std::exception& e) {
        return withoutPlace(e.what());
    }
}

std::vector<std::size_t> settleEdits(Session& s) {
    s.dirty.resize(s.scene.objects.size(), 0);
    std::vector<Mesh> rebuilt; // every marked mesh built before any is replaced
    for (std::size_t i = 0; i < s.dirty.size(); ++i)
        if (s.dirty[i] & Session::REBUILD) {
            Object o;
            o.spec = s.scene.objects[i].spec;
            o.transform = s.scene.objects[i].transform;
            buildObject(o);
            rebuilt.push_back(std::move(o.mesh));
        }
    std::vector<std::size_t> changed;
    auto next = rebuilt.begin();
    for (std::size_t i = 0; i < s.dirty.size(); ++i) {
        Object& o = s.scene.objects[i];
        if (s.dirty[i] & Session::REBUILD)
            o.mesh = std::move(*next++);
        else if ((s.dirty[i] & Session::MATERIAL) && o.spec.material)
            o.mesh.setMaterial(*o.spec.material);
        if (s.dirty[i] != 0)
            changed.push_back(i);
    }
    s.dirty.assign(s.scene.objects.size(), 0);
    return changed;
}

void dragLight(Session& s, int light, glm::vec2 from, glm::vec2 to) {
    Light& l = edit::light(s.scene, light);
    if (l.directional)
        throw UsageError("light " + std::to_string(light) +
                         " is directional: it has no position to drag");
    const int w = s.scene.image.width, h = s.scene.image.height;
    if (s.split.enabled) { // a drag that starts in a view moves within that view's coordinates
        const float view = std::floor(from.x / float(w));
        from.x -= view * float(w);
        to.x -= view * float(w);
    }
    const Camera& c = s.scene.camera;
    const std::optional<glm::vec3> p =
        camera::dragPoint(c, camera::lightWorldPosition(c, l), from, to, w, h);
    if (!p)
        throw UsageError("light " + std::to_string(light) +
                         " is behind the camera: move it with the sliders");
    camera::placeLight(c, l, *p);
}

std::string controlsJson(const Session& s) {
    const Scene& scene = s.scene;
    nlohmann::json out = {{"shading", toString(scene.shading)},
                          {"specular", std::string(format(scene.specular))},
                          {"split", s.split.enabled},
                          {"width", scene.image.width},
                          {"height", scene.image.height},
                          {"normals", ""},
                          {"weighting", ""},
                          {"subdivisions", -1},
                          {"lights", nlohmann::json::array()},
                          {"materials", nlohmann::json::array()}};
    if (!scene.objects.empty()) {
        const ObjectSpec& first = scene.objects.front().spec;
        out["normals"] = first.normals == NormalsMode::Face ? "face" : "vertex";
        out["weighting"] = std::string(format(first.weighting));
    }
    for (const Object& o : scene.objects)
        if (const PrimitiveParameter* p =
                o.spec.primitive ? findParameter(*o.spec.primitive, "subdivisions") : nullptr) {
            out["subdivisions"] = o.spec.*p->field;
            break;
        }
    for (const Light& l : scene.lights)
        out["lights"].push_back({{"position", numbers(l.position)},
                                 {"color", numbers(l.color)},
                                 {"space", std::string(format(l.space))}});
    for (const Object& o : scene.objects) {
        const Material m =
            o.mesh.uniformMaterial().value_or(o.spec.material.value_or(Material::defaults()));
        nlohmann::json v = numbers(m.ambient);
        for (const glm::vec3& c : {m.diffuse, m.specular})
            for (int i = 0; i < 3; ++i)
                v.push_back(c[i]);
        v.push_back(m.shininess);
        out["materials"].push_back(v);
    }
    return out.dump();
}

} // namespace llum::lab
