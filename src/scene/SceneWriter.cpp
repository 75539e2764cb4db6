#include "llum/SceneWriter.h"

#include "llum/AtomicFile.h"

#include <nlohmann/json.hpp>

namespace llum {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// A float goes out as the double it converts to exactly, so it reads back to the same float.
Json vec(const glm::vec3& v) {
    return Json::array({double(v.x), double(v.y), double(v.z)});
}

Json camera(const Camera& c) {
    return Json{
        {"eye", vec(c.eye)},
        {"target", vec(c.target)},
        {"up", vec(c.up)},
        {"projection", c.projection == Projection::Perspective ? "perspective" : "orthographic"},
        {"fovy", double(c.fovy)},
        {"height", double(c.height)},
        {"near", double(c.near)},
        {"far", double(c.far)}};
}

Json light(const Light& l) {
    Json j = Json::object();
    if (l.directional)
        j["direction"] = vec(l.direction);
    else
        j["position"] = vec(l.position);
    j["color"] = vec(l.color);
    j["space"] = l.space == Space::World ? "world" : "eye";
    j["attenuation"] = vec(l.attenuation);
    return j;
}

Json material(const Material& m) {
    return Json{{"ambient", vec(m.ambient)},
                {"diffuse", vec(m.diffuse)},
                {"specular", vec(m.specular)},
                {"shininess", double(m.shininess)}};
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
            j[std::string(r.name)] = double(s.*r.field);
    }
    Json m = Json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            m.push_back(double(o.transform[c][r]));
    j["transform"] = Json{{"matrix", m}};
    j["normals"] = s.normals == NormalsMode::Vertex ? "vertex"
                   : s.normals == NormalsMode::Face ? "face"
                                                    : "file";
    j["weighting"] = s.weighting == Weighting::Uniform ? "uniform"
                     : s.weighting == Weighting::Area  ? "area"
                                                       : "angle";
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
    doc["shading"] = toString(scene.shading);
    doc["specular"] = scene.specular == SpecularModel::Phong ? "phong" : "blinn";
    doc["two_sided"] = scene.twoSided;
    if (scene.cullBackFaces) // written only when set: SPEC §2's files stay as they were
        doc["cull_back_faces"] = true;
    doc["provoking_vertex"] = scene.provokingVertex == ProvokingVertex::Last ? "last" : "first";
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
