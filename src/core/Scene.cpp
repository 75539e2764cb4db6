#include "llum/Scene.h"

#include "llum/Error.h"
#include "llum/ModelImport.h"
#include "llum/Normals.h"
#include "llum/Primitives.h"
#include "llum/SceneLoader.h"
#include "llum/VertexCache.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>

namespace llum {

const char* toString(Shading s) {
    switch (s) {
    case Shading::None:
        return "none";
    case Shading::Flat:
        return "flat";
    case Shading::Gouraud:
        return "gouraud";
    case Shading::Phong:
        return "phong";
    }
    return "?";
}

Shading parseShading(const std::string& s) {
    for (Shading m : {Shading::None, Shading::Flat, Shading::Gouraud, Shading::Phong})
        if (s == toString(m))
            return m;
    throw UsageError("unknown shading mode \"" + s + "\" (valid: none, flat, gouraud, phong)");
}

Scene loadInput(const std::filesystem::path& path) {
    return isSceneFile(path) ? loadScene(path) : sceneForModel(path);
}

bool isSceneFile(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".json";
}

namespace {

Object makeObject(ObjectSpec spec, const glm::mat4& tg, BuildTimes* times = nullptr) {
    Object o;
    o.spec = std::move(spec);
    o.transform = tg;
    buildObject(o, times);
    return o;
}

} // namespace

void buildObject(Object& object, BuildTimes* times) {
    using Clock = std::chrono::steady_clock;
    const auto msSince = [](Clock::time_point t0) {
        return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    };
    auto t0 = Clock::now();
    const ObjectSpec& spec = object.spec;
    const bool isMesh = !spec.primitive;
    const std::string where = isMesh
                                  ? spec.mesh.string()
                                  : "primitive " + std::string(primitiveInfo(*spec.primitive).name);
    Mesh mesh;
    bool fileNormals = false;
    if (isMesh) {
        ImportedModel model = importModel(spec.mesh);
        mesh = std::move(model.mesh);
        fileNormals = model.hasFileNormals && !mesh.normals.empty();
    } else {
        mesh = makePrimitive(*spec.primitive, spec);
    }
    if (times) {
        times->loadMs = msSince(t0);
        t0 = Clock::now();
    }
    if (spec.material)
        mesh.setMaterial(*spec.material);
    switch (spec.normals) {
    case NormalsMode::Vertex:
        computeVertexNormals(mesh, spec.weighting);
        break;
    case NormalsMode::Face:
        mesh = expandFlat(mesh);
        break;
    case NormalsMode::File:
        if (!fileNormals)
            throw ParseError(where + ": normals \"file\" asked for, but " +
                             (isMesh ? "the file has no normals" : "a primitive has none") +
                             " (use \"vertex\" or \"face\")");
        break;
    }
    if (times)
        times->normalsMs = msSince(t0);
    mesh.validate(where);
    // A model file's triangle order can defeat the post-transform vertex cache (glmark2's
    // bunny: 130k vertex shader runs for 35k vertices on llvmpipe; 45k once reordered).
    // Reordered after the normals, so that their sums are taken in the file's order; both
    // renderers draw this order. Small meshes are left as they are (nothing to gain), and
    // huge ones too (the reorder costs about 0.4 us per triangle).
    if (isMesh && spec.normals != NormalsMode::Face &&
        mesh.triangleCount() >= REORDER_MIN_TRIANGLES &&
        mesh.triangleCount() <= REORDER_MAX_TRIANGLES)
        optimizeTriangleOrder(mesh);
    object.mesh = std::move(mesh);
}

Scene defaultScene() {
    Scene scene;
    scene.camera.eye = {2.2f, 1.9f, 3.4f};
    scene.camera.target = {0.0f, -0.15f, 0.0f};
    scene.camera.fovy = 45.0f;
    scene.camera.near = 0.1f;
    scene.camera.far = 50.0f;
    scene.ambient = glm::vec3(0.2f);
    scene.shading = Shading::Phong;
    scene.image.background = {0.08f, 0.08f, 0.1f};

    Light light;
    light.position = {1.1f, 0.3f, -0.1f}; // close to the floor: a highlight between its corners
    light.space = Space::World;
    scene.lights.push_back(light);

    ObjectSpec teapot;
    teapot.primitive = Primitive::Teapot;
    teapot.material =
        Material{{0.8f, 0.35f, 0.15f}, {0.8f, 0.35f, 0.15f}, {0.9f, 0.9f, 0.9f}, 64.0f};
    Object pot = makeObject(teapot, glm::mat4(1.0f));

    // Stand the floor exactly under the teapot, whatever its tessellation.
    float bottom = 0.0f;
    if (!pot.mesh.positions.empty()) {
        bottom = std::numeric_limits<float>::max();
        for (const glm::vec3& p : pot.mesh.positions)
            bottom = std::min(bottom, p.y);
    }

    ObjectSpec floor;
    floor.primitive = Primitive::Quad;
    floor.subdivisions = 1; // the four corners only: Gouraud misses the close light's highlight
    floor.material = Material{{0.5f, 0.5f, 0.55f}, {0.5f, 0.5f, 0.55f}, {0.8f, 0.8f, 0.8f}, 32.0f};
    glm::mat4 tg(1.0f);
    tg = glm::translate(tg, glm::vec3(0.0f, bottom, 0.0f));
    tg = glm::rotate(tg, glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    tg = glm::scale(tg, glm::vec3(4.0f, 4.0f, 1.0f));

    scene.objects.push_back(makeObject(floor, tg));
    scene.objects.push_back(std::move(pot));
    return scene;
}

Scene sceneForModel(const std::filesystem::path& model, BuildTimes* times) {
    ObjectSpec spec;
    spec.mesh = model;
    spec.normals = NormalsMode::Vertex;
    spec.weighting = Weighting::Uniform;
    return sceneForObject(makeObject(spec, glm::mat4(1.0f), times));
}

Scene sceneForObject(Object object) {
    Scene scene;
    const PlacedMesh placed{&object.mesh, object.transform};
    const BoundingSphere s = boundingSphere({&placed, 1}).value_or(BoundingSphere{});
    const float size = s.radius > 0.0f && std::isfinite(s.radius) ? s.radius : 1.0f;
    // TG takes the bounding sphere to the unit sphere at the origin: a model of any size and
    // place (1e30 across, or 1e7 away from the origin) gets the same, well-conditioned
    // matrices; a float projection of the model as it is would overflow.
    object.transform = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / size)) *
                       glm::translate(glm::mat4(1.0f), -s.centre) * object.transform;
    Camera& cam = scene.camera;
    cam.projection = Projection::Perspective;
    cam.fovy = 60.0f;
    cam.target = glm::vec3(0.0f);
    cam.eye = glm::vec3(0.0f, 0.0f, 1.0f); // from +Z: frameSphere keeps the direction
    cam.up = {0.0f, 1.0f, 0.0f};
    frameSphere(cam, BoundingSphere{glm::vec3(0.0f), 1.0f});

    Light headlight;
    headlight.position = {0.0f, 0.0f, 0.0f};
    headlight.space = Space::Eye;
    scene.lights.push_back(headlight);

    scene.objects.push_back(std::move(object));
    return scene;
}

} // namespace llum
