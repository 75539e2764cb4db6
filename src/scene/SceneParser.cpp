#include "llum/scene/SceneLoader.h"

#include "JsonReader.h"
#include "llum/core/Error.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <cstdint>
#include <fstream>
#include <sstream>

namespace llum {

namespace {

using namespace json_reader;
namespace fs = std::filesystem;

// Every primitive's shape parameters, each once, in the order of the table.
std::vector<std::string_view> shapeKeys() {
    std::vector<std::string_view> keys;
    auto add = [&](std::string_view k) {
        if (std::find(keys.begin(), keys.end(), k) == keys.end())
            keys.push_back(k);
    };
    for (const PrimitiveInfo& info : primitives()) {
        for (const PrimitiveParameter& p : info.parameters)
            add(p.name);
        for (const PrimitiveRadius& r : info.radii)
            add(r.name);
    }
    return keys;
}

/// Reads the parsed document into a Scene, section by section.
class SceneReader : JsonReader {
  public:
    SceneReader(std::string_view text, const fs::path& baseDir, std::string_view source,
                const LoadOptions& options)
        : JsonReader(text, source), baseDir_(baseDir), options_(options) {}

    Scene read() {
        const Json doc = parse();
        if (const auto& dup = loc_.duplicate())
            failAt(dup->second, dup->path,
                   "duplicate key (first given at " + std::to_string(dup->first.line) + ":" +
                       std::to_string(dup->first.column) + ")");
        if (!doc.is_object())
            fail("", std::string("expected an object at the top level, got ") + typeName(doc));
        checkKeys(doc, "",
                  {"version", "camera", "ambient", "lights", "shading", "specular", "two_sided",
                   "cull_back_faces", "provoking_vertex", "flat_normal", "objects", "image"});
        Scene scene;
        if (const Json* v = find(doc, "version"); v && integer(*v, "version", 1, 1) != 1)
            fail("version", "unsupported");
        if (const Json* v = find(doc, "camera"))
            scene.camera = camera(*v, "camera");
        if (const Json* v = find(doc, "ambient"))
            scene.ambient = color(*v, "ambient");
        if (const Json* v = find(doc, "lights")) {
            const Json& list = expectArray(*v, "lights");
            for (std::size_t i = 0; i < list.size(); ++i) {
                if (i >= static_cast<std::size_t>(MAX_LIGHTS))
                    fail(element("lights", i), "too many lights: at most " +
                                                   std::to_string(MAX_LIGHTS) + ", got " +
                                                   std::to_string(list.size()));
                scene.lights.push_back(light(list[i], element("lights", i)));
            }
        } else {
            // No "lights" key: a headlight, so that a minimal scene is lit ("lights": [] is dark).
            Light headlight;
            headlight.position = {0.0f, 0.0f, 0.0f};
            headlight.space = Space::Eye;
            scene.lights.push_back(headlight);
        }
        if (const Json* v = find(doc, "shading"))
            scene.shading = enumeration<Shading>(*v, "shading");
        if (const Json* v = find(doc, "specular"))
            scene.specular = enumeration<SpecularModel>(*v, "specular");
        if (const Json* v = find(doc, "two_sided"))
            scene.twoSided = boolean(*v, "two_sided");
        scene.twoSided = scene.twoSided || options_.twoSided;
        if (const Json* v = find(doc, "cull_back_faces"))
            scene.cullBackFaces = boolean(*v, "cull_back_faces");
        if (const Json* v = find(doc, "provoking_vertex"))
            scene.provokingVertex = enumeration<ProvokingVertex>(*v, "provoking_vertex");
        if (const Json* v = find(doc, "flat_normal"))
            scene.flatNormal = enumeration<FlatNormal>(*v, "flat_normal");
        if (const Json* v = find(doc, "image"))
            scene.image = image(*v, "image");
        if (const Json* v = find(doc, "objects")) {
            const Json& list = expectArray(*v, "objects");
            for (std::size_t i = 0; i < list.size(); ++i)
                scene.objects.push_back(object(list[i], element("objects", i)));
        }
        if (fit_)
            fitCamera(scene);
        for (const Object& o : scene.objects)
            for (const std::string& note : o.notes) // a model used twice: noted once
                if (std::find(scene.notes.begin(), scene.notes.end(), note) == scene.notes.end())
                    scene.notes.push_back(note);
        // A scene draws what it says (SPEC §4); an inside-out mesh is only noted, unless both
        // sides are lit anyway.
        for (std::size_t i = 0; i < scene.objects.size() && !scene.twoSided; ++i)
            if (const auto finding = insideOutFinding(scene.objects[i], scene.camera, scene.image))
                scene.notes.push_back(source_ + ": " + element("objects", i) + ": " + *finding +
                                      "; drawn as it is: \"two_sided\": true (or --two-sided) "
                                      "lights its inner side");
        return scene;
    }

  private:
    // --- sections -------------------------------------------------------------------------

    Camera camera(const Json& v, const std::string& path) {
        expectObject(v, path, "an object");
        checkKeys(v, path,
                  {"eye", "target", "up", "projection", "fovy", "height", "near", "far", "fit"});
        Camera c;
        if (const Json* x = find(v, "fit"))
            fit_ = boolean(*x, path + ".fit");
        if (const Json* x = find(v, "eye"))
            c.eye = vec3(*x, path + ".eye");
        if (const Json* x = find(v, "target"))
            c.target = vec3(*x, path + ".target");
        if (const Json* x = find(v, "up"))
            c.up = nonZero(*x, path + ".up");
        if (const Json* x = find(v, "projection"))
            c.projection = enumeration<Projection>(*x, path + ".projection");
        if (const Json* x = find(v, "fovy")) {
            c.fovy = number(*x, path + ".fovy");
            if (!(c.fovy > 0.0f && c.fovy < 180.0f))
                fail(path + ".fovy", "must be in (0, 180) degrees, got " + got(*x, path + ".fovy"));
        }
        if (const Json* x = find(v, "height"))
            c.height = positive(*x, path + ".height");
        if (const Json* x = find(v, "near"))
            c.near = positive(*x, path + ".near");
        if (const Json* x = find(v, "far"))
            c.far = number(*x, path + ".far");
        if (!(c.far > c.near))
            fail(given({path + ".far", path + ".near"}), "far must be > near, got near " +
                                                             formatNumber(c.near) + " and far " +
                                                             formatNumber(c.far));
        const glm::vec3 sight = c.target - c.eye;
        if (glm::length(sight) == 0.0f)
            fail(given({path + ".target", path + ".eye"}), "eye and target are the same point");
        if (glm::length(glm::cross(glm::normalize(sight), glm::normalize(c.up))) < 1e-6f)
            fail(given({path + ".up", path}), "up is parallel to the line of sight");
        return c;
    }

    Light light(const Json& v, const std::string& path) const {
        expectObject(v, path, "an object");
        checkKeys(v, path, {"position", "direction", "color", "space", "attenuation"});
        Light l;
        const Json* position = find(v, "position");
        const Json* direction = find(v, "direction");
        if (position && direction)
            failAtKey(path + ".direction",
                      "a light has a position (point light) or a direction, not both");
        if (position)
            l.position = vec3(*position, path + ".position");
        if (direction) {
            l.directional = true;
            l.direction = nonZero(*direction, path + ".direction");
        }
        if (const Json* x = find(v, "color"))
            l.color = color(*x, path + ".color");
        if (const Json* x = find(v, "space"))
            l.space = enumeration<Space>(*x, path + ".space");
        if (const Json* x = find(v, "attenuation")) {
            l.attenuation = color(*x, path + ".attenuation");
            if (l.attenuation == glm::vec3(0.0f))
                fail(path + ".attenuation", "c, l and q must not all be 0");
        }
        return l;
    }

    ImageSettings image(const Json& v, const std::string& path) const {
        expectObject(v, path, "an object");
        checkKeys(v, path, {"width", "height", "background", "samples"});
        ImageSettings im;
        if (const Json* x = find(v, "width"))
            im.width = integer(*x, path + ".width", 1, MAX_IMAGE_SIZE);
        if (const Json* x = find(v, "height"))
            im.height = integer(*x, path + ".height", 1, MAX_IMAGE_SIZE);
        if (const Json* x = find(v, "background"))
            im.background = color(*x, path + ".background", 1.0f);
        if (const Json* x = find(v, "samples"))
            im.samples = integer(*x, path + ".samples", 1, MAX_SAMPLES);
        if (std::int64_t(im.width) * im.height > MAX_IMAGE_PIXELS)
            fail(path, std::to_string(im.width) + "x" + std::to_string(im.height) + " is " +
                           std::to_string(std::int64_t(im.width) * im.height) +
                           " pixels, more than llum renders (" + std::to_string(MAX_IMAGE_PIXELS) +
                           ")");
        return im;
    }

    Material material(const Json& v, const std::string& path) const {
        expectObject(v, path, "an object");
        checkKeys(v, path, {"ambient", "diffuse", "specular", "shininess"});
        Material m = Material::defaults();
        if (const Json* x = find(v, "ambient"))
            m.ambient = color(*x, path + ".ambient");
        if (const Json* x = find(v, "diffuse"))
            m.diffuse = color(*x, path + ".diffuse");
        if (const Json* x = find(v, "specular"))
            m.specular = color(*x, path + ".specular");
        if (const Json* x = find(v, "shininess"))
            m.shininess = atLeast(*x, path + ".shininess", 0.0f);
        return m;
    }

    glm::mat4 matrix(const Json& v, const std::string& path) const {
        const std::vector<float> a = numbers(v, path, 16);
        glm::mat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                m[c][r] = a[static_cast<std::size_t>(c * 4 + r)];
        if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
            fail(path, "must be affine: its last row (elements 3, 7, 11, 15) must be 0 0 0 1");
        const float det = glm::determinant(glm::mat3(m));
        if (!(std::abs(det) > 0.0f) || !std::isfinite(det))
            fail(path, "is singular (its 3x3 part has determinant 0)");
        return m;
    }

    // Fills `steps` with the list as written (left empty for the {"matrix": ...} form).
    glm::mat4 transform(const Json& v, const std::string& path,
                        std::vector<TransformStep>& steps) const {
        if (v.is_object()) {
            if (!v.contains("matrix"))
                fail(path, "must be a list of steps, e.g. [{\"translate\": [0, 1, 0]}, "
                           "{\"rotate\": [90, 0, 1, 0]}] (or {\"matrix\": [16 numbers]}), "
                           "got an object");
            checkKeys(v, path, {"matrix"});
            return matrix(*find(v, "matrix"), path + ".matrix");
        }
        if (!v.is_array())
            fail(path, std::string("expected a list of steps or {\"matrix\": [16 numbers]}, got ") +
                           typeName(v));
        static const std::vector<std::string_view> kinds = {"translate", "rotate", "scale",
                                                            "matrix"};
        steps.clear();
        for (std::size_t i = 0; i < v.size(); ++i) {
            const std::string step = element(path, i);
            expectObject(v[i], step, "an object with one of translate, rotate, scale, matrix");
            checkKeys(v[i], step, kinds);
            if (v[i].empty())
                fail(step, "a step needs one of translate, rotate, scale, matrix");
            if (v[i].size() > 1) {
                // Name the keys in the order written (nlohmann sorts them).
                std::vector<std::string> keys;
                for (const auto& [k, ignored] : v[i].items())
                    keys.push_back(k);
                std::sort(keys.begin(), keys.end(), [&](const auto& a, const auto& b) {
                    return loc_.key(member(step, a)).offset < loc_.key(member(step, b)).offset;
                });
                failAtKey(member(step, keys[1]),
                          "a step has exactly one of translate, rotate, scale, matrix; this one "
                          "also has \"" +
                              keys[0] + "\" (write two steps)");
            }
            const std::string kind = v[i].begin().key();
            const Json& arg = v[i].begin().value();
            const std::string p = member(step, kind);
            TransformStep t;
            if (kind == "translate") {
                t.value = glm::vec4(vec3(arg, p), 0.0f);
            } else if (kind == "rotate") {
                const std::vector<float> r = numbers(arg, p, 4);
                const glm::vec3 axis(r[1], r[2], r[3]);
                if (glm::length(axis) == 0.0f)
                    fail(p, "the rotation axis (elements 1..3) must not be the zero vector");
                t.kind = TransformStep::Kind::Rotate;
                t.value = {r[0], r[1], r[2], r[3]};
            } else if (kind == "scale") {
                const glm::vec3 s = arg.is_number() ? glm::vec3(number(arg, p)) : vec3(arg, p);
                if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f)
                    fail(p, "a scale factor of 0 flattens the object (its normals are undefined)");
                t.kind = TransformStep::Kind::Scale;
                t.value = glm::vec4(s, 0.0f);
            } else {
                t.kind = TransformStep::Kind::Matrix;
                t.matrix = matrix(arg, p);
            }
            steps.push_back(t);
        }
        const glm::mat4 tg = composeTransform(steps);
        const float det = glm::determinant(glm::mat3(tg));
        if (!(std::abs(det) > 0.0f) || !std::isfinite(det))
            fail(path, "the composed transform is singular or not finite");
        return tg;
    }

    Object object(const Json& v, const std::string& path) const {
        expectObject(v, path, "an object");
        checkKeys(v, path,
                  {"name", "primitive", "mesh", "subdivisions", "slices", "stacks", "rings",
                   "sides", "major_radius", "minor_radius", "tessellation", "transform", "normals",
                   "weighting", "material"});
        Object o;
        ObjectSpec& s = o.spec;
        if (const Json* x = find(v, "name"))
            string(*x, path + ".name");
        const Json* primitive = find(v, "primitive");
        const Json* mesh = find(v, "mesh");
        if (!primitive && !mesh)
            fail(path, "an object needs a \"primitive\" or a \"mesh\"");
        if (primitive && mesh)
            failAtKey(path + ".mesh", "an object has a \"primitive\" or a \"mesh\", not both");

        // Which shape parameters each kind of object takes; any other is an error.
        std::vector<std::string_view> takes;
        const PrimitiveInfo* info = nullptr;
        if (primitive) {
            const std::string name = string(*primitive, path + ".primitive");
            s.primitive = findPrimitive(name);
            if (!s.primitive)
                fail(path + ".primitive",
                     "unknown value \"" + name + "\" (valid: " + primitiveNames() + ")");
            info = &primitiveInfo(*s.primitive);
            for (const PrimitiveParameter& p : info->parameters) {
                takes.push_back(p.name);
                s.*p.field = p.defaultValue;
            }
            for (const PrimitiveRadius& r : info->radii)
                takes.push_back(r.name);
        } else {
            const std::string file = string(*mesh, path + ".mesh");
            if (file.empty())
                fail(path + ".mesh", "the path is empty");
            s.mesh = fs::path(file).is_absolute() ? fs::path(file) : baseDir_ / file;
            s.mesh = s.mesh.lexically_normal();
            std::error_code ec;
            if (!fs::exists(s.mesh, ec))
                fail(path + ".mesh", "file not found: " + s.mesh.string());
            if (fs::is_directory(s.mesh, ec))
                fail(path + ".mesh", "is a directory, not a model file: " + s.mesh.string());
        }
        for (std::string_view k : shapeKeys()) {
            if (!v.contains(k) || std::find(takes.begin(), takes.end(), k) != takes.end())
                continue;
            const std::string what = info ? "a " + std::string(info->name) : std::string("a mesh");
            failAtKey(member(path, k),
                      "does not apply to " + what +
                          (takes.empty() ? std::string(" (it takes none)")
                                         : " (it takes: " + joinList(takes) + ")"));
        }
        if (info) {
            for (const PrimitiveParameter& p : info->parameters)
                if (const Json* x = find(v, p.name))
                    s.*p.field = integer(*x, member(path, p.name), p.min, p.max);
            for (const PrimitiveRadius& r : info->radii)
                if (const Json* x = find(v, r.name))
                    s.*r.field = positive(*x, member(path, r.name));
        }

        if (const Json* x = find(v, "normals")) {
            s.normals = enumeration<NormalsMode>(*x, path + ".normals");
            if (s.normals == NormalsMode::File && primitive)
                fail(path + ".normals",
                     "a primitive has no file normals (use \"vertex\" or \"face\")");
        }
        if (options_.normals && (!primitive || *options_.normals != NormalsMode::File))
            s.normals = *options_.normals;
        if (const Json* x = find(v, "weighting"))
            s.weighting = enumeration<Weighting>(*x, path + ".weighting");
        if (const Json* x = find(v, "material"))
            s.material = material(*x, path + ".material");
        if (const Json* x = find(v, "transform"))
            o.transform = transform(*x, path + ".transform", o.spec.steps);

        const std::string at = member(path, primitive ? "primitive" : "mesh");
        try {
            buildObject(o);
        } catch (const IoError& e) {
            const TextPosition p = loc_.value(at);
            throw IoError(oneLine(source_ + ":" + std::to_string(p.line) + ":" +
                                  std::to_string(p.column) + ": " + at + ": " + e.what()));
        } catch (const Error& e) {
            fail(at, e.what());
        }
        return o;
    }

    fs::path baseDir_;
    LoadOptions options_;
    bool fit_ = false; ///< camera.fit
};

} // namespace

Scene parseScene(std::string_view text, const fs::path& baseDir, std::string_view sourceName,
                 const LoadOptions& options) {
    return SceneReader(text, baseDir, sourceName, options).read();
}

Scene loadScene(const fs::path& path, const LoadOptions& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError("cannot open scene file " + path.string());
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad())
        throw IoError("cannot read scene file " + path.string());
    const std::string text = buffer.str();
    return parseScene(text, path.parent_path(), path.string(), options);
}

} // namespace llum
