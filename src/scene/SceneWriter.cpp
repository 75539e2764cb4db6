#include "llum/scene/SceneWriter.h"

#include "llum/core/Names.h"
#include "llum/io/AtomicFile.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace llum {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// A float goes out as the shortest decimal that reads back (as a double, then a float, as
// the parser reads it) to the same float: 2.4f is written 2.4, not 2.4000000953674316. The
// fewest significant digits that do, by snprintf: to_chars of a float would say it in one
// call, but emscripten's libc++ 13 (the web build, scripts/web.sh) has none. llum never calls
// setlocale, so the point is '.'.
Json num(float f) {
    char buf[48];
    for (int digits = 1; digits <= 9; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, double(f));
        const double d = std::strtod(buf, nullptr);
        // The parser refuses a double beyond FLT_MAX, even one that would round down to it.
        if (float(d) == f && std::abs(d) <= double(std::numeric_limits<float>::max()))
            return d;
    }
    return double(f);
}

Json vec(const glm::vec3& v) {
    return Json::array({num(v.x), num(v.y), num(v.z)});
}

Json matrix(const glm::mat4& m) {
    Json a = Json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            a.push_back(num(m[c][r]));
    return a;
}

// The steps as the scene listed them when they still make TG; one matrix step otherwise.
Json transform(const Object& o) {
    Json list = Json::array();
    if (o.spec.steps.empty() || composeTransform(o.spec.steps) != o.transform) {
        if (o.transform != glm::mat4(1.0f))
            list.push_back(Json{{"matrix", matrix(o.transform)}});
        return list;
    }
    for (const TransformStep& t : o.spec.steps) {
        const glm::vec4& v = t.value;
        switch (t.kind) {
        case TransformStep::Kind::Translate:
            list.push_back(Json{{"translate", vec(glm::vec3(v))}});
            break;
        case TransformStep::Kind::Rotate:
            list.push_back(Json{{"rotate", Json::array({num(v.x), num(v.y), num(v.z), num(v.w)})}});
            break;
        case TransformStep::Kind::Scale:
            list.push_back(
                Json{{"scale", v.x == v.y && v.y == v.z ? num(v.x) : vec(glm::vec3(v))}});
            break;
        case TransformStep::Kind::Matrix:
            list.push_back(Json{{"matrix", matrix(t.matrix)}});
            break;
        }
    }
    return list;
}

Json camera(const Camera& c) {
    return Json{{"eye", vec(c.eye)},   {"target", vec(c.target)},
                {"up", vec(c.up)},     {"projection", format(c.projection)},
                {"fovy", num(c.fovy)}, {"height", num(c.height)},
                {"near", num(c.near)}, {"far", num(c.far)}};
}

Json light(const Light& l) {
    Json j = Json::object();
    if (l.directional)
        j["direction"] = vec(l.direction);
    else
        j["position"] = vec(l.position);
    j["color"] = vec(l.color);
    j["space"] = format(l.space);
    j["attenuation"] = vec(l.attenuation);
    return j;
}

Json material(const Material& m) {
    return Json{{"ambient", vec(m.ambient)},
                {"diffuse", vec(m.diffuse)},
                {"specular", vec(m.specular)},
                {"shininess", num(m.shininess)}};
}

std::string meshPath(const fs::path& mesh, const fs::path& baseDir) {
    std::error_code ec;
    const fs::path abs = fs::absolute(mesh, ec).lexically_normal();
    const fs::path base = fs::absolute(baseDir.empty() ? fs::path(".") : baseDir, ec);
    const fs::path rel = abs.lexically_relative(base.lexically_normal());
    if (!rel.empty() && *rel.begin() != "..")
        return rel.generic_string();
    return abs.generic_string();
}

Json object(const Object& o, const fs::path& baseDir) {
    const ObjectSpec& s = o.spec;
    Json j = Json::object();
    if (!s.primitive) {
        j["mesh"] = meshPath(s.mesh, baseDir);
    } else {
        const PrimitiveInfo& info = primitiveInfo(*s.primitive);
        j["primitive"] = info.name;
        for (const PrimitiveParameter& p : info.parameters)
            j[std::string(p.name)] = s.*p.field;
        for (const PrimitiveRadius& r : info.radii)
            j[std::string(r.name)] = num(s.*r.field);
    }
    if (Json t = transform(o); !t.empty())
        j["transform"] = std::move(t);
    // A model alone drawn with its file's normals (SPEC §4) says so, or it would read back
    // smoothed.
    const NormalsMode normals =
        s.preferFileNormals && o.fileNormals ? NormalsMode::File : s.normals;
    j["normals"] = format(normals);
    j["weighting"] = format(s.weighting);
    if (s.material)
        j["material"] = material(*s.material);
    return j;
}

} // namespace

std::string sceneJson(const Scene& scene, const fs::path& baseDir) {
    Json doc = Json::object();
    doc["version"] = 1;
    doc["camera"] = camera(scene.camera);
    doc["ambient"] = vec(scene.ambient);
    doc["lights"] = Json::array();
    for (const Light& l : scene.lights)
        doc["lights"].push_back(light(l));
    doc["shading"] = format(scene.shading);
    doc["specular"] = format(scene.specular);
    doc["two_sided"] = scene.twoSided;
    if (scene.cullBackFaces) // written only when set: SPEC §2's files stay as they were
        doc["cull_back_faces"] = true;
    doc["provoking_vertex"] = format(scene.provokingVertex);
    if (scene.flatNormal != FlatNormal::Provoking) // written only when not the default
        doc["flat_normal"] = format(scene.flatNormal);
    doc["objects"] = Json::array();
    for (const Object& o : scene.objects)
        doc["objects"].push_back(object(o, baseDir));
    const ImageSettings& img = scene.image;
    doc["image"] = Json{{"width", img.width},
                        {"height", img.height},
                        {"background", vec(img.background)},
                        {"samples", img.samples}};
    return doc.dump(2) + "\n";
}

void writeScene(const Scene& scene, const fs::path& path) {
    writeFileAtomically(path, sceneJson(scene, path.parent_path()));
}

} // namespace llum
