#include "llum/scene/SceneLoader.h"

#include "llum/core/Error.h"
#include "llum/core/Normals.h"
#include "llum/core/Orientation.h"
#include "llum/core/Primitives.h"
#include "llum/core/VertexCache.h"
#include "llum/io/ModelImport.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace llum {

Scene loadInput(const std::filesystem::path& path, const LoadOptions& options) {
    if (!isSceneFile(path))
        return sceneForModel(path, options);
    Scene scene = loadScene(path, options);
    applyView(scene.camera, options);
    return scene;
}

void applyView(Camera& camera, const LoadOptions& options) {
    if (!options.view && options.up == UpAxis::Auto)
        return;
    const ViewAngles angles = options.view.value_or(ViewAngles{});
    if (options.up != UpAxis::Auto) {
        placeCamera(camera, axisVector(options.up), frontFor(options.up), angles);
        return;
    }
    placeCamera(camera, camera.up, camera.eye - camera.target, angles);
}

CameraPlacement placementForModel(const std::filesystem::path& model, const Mesh& mesh,
                                  const LoadOptions& options) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 extent = mesh.positions.empty() ? glm::vec3(1.0f) : hi - lo;
    const UpAxis up = options.up != UpAxis::Auto
                          ? options.up
                          : autoUpAxis(model, glm::abs(fileDirection(model, extent)));
    CameraPlacement p;
    p.up = meshDirection(model, axisVector(up));
    p.front = meshDirection(model, frontFor(up));
    p.angles = options.view.value_or(ViewAngles{});
    return p;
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
        object.notes = std::move(model.notes);
    } else {
        mesh = makePrimitive(*spec.primitive, spec);
    }
    if (times) {
        times->loadMs = msSince(t0);
        t0 = Clock::now();
    }
    if (spec.material)
        mesh.setMaterial(*spec.material);
    const NormalsMode mode =
        spec.preferFileNormals && fileNormals ? NormalsMode::File : spec.normals;
    switch (mode) {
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
    if (isMesh && mode != NormalsMode::Face && mesh.triangleCount() >= REORDER_MIN_TRIANGLES &&
        mesh.triangleCount() <= REORDER_MAX_TRIANGLES)
        optimizeTriangleOrder(mesh);
    if (spec.turnRightWayOut)
        flipWinding(mesh);
    object.mesh = std::move(mesh);
    object.fileNormals = mode == NormalsMode::File;
}

std::optional<std::string> insideOutFinding(const Object& object, const Camera& camera,
                                            const ImageSettings& image) {
    if (object.spec.primitive)
        return std::nullopt;
    // File normals that point against the winding already say where out is (the lighting
    // uses them); ones that follow it (Assimp's 3DS reader makes them from the faces) are
    // inside out with it.
    if (object.fileNormals && !normalsFollowWinding(object.mesh))
        return std::nullopt;
    const float aspect = static_cast<float>(image.width) / static_cast<float>(image.height);
    const Orientation o =
        judgeOrientation(object.mesh, object.transform, camera.proj(aspect) * camera.view());
    if (!o.insideOut)
        return std::nullopt;
    char why[160];
    if (o.closed)
        std::snprintf(why, sizeof why, "a closed mesh of negative signed volume, %.4g", o.volume);
    else
        std::snprintf(why, sizeof why,
                      "an open mesh of which the camera sees %d back faces to %d "
                      "front over a %dx%d grid",
                      o.backSamples, o.frontSamples, ORIENTATION_GRID, ORIENTATION_GRID);
    return object.spec.mesh.string() + ": the faces are wound inside out (" + why + ")";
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
    const std::vector<TransformStep> steps = {TransformStep::translate({0.0f, bottom, 0.0f}),
                                              TransformStep::rotate(-90.0f, {1, 0, 0}),
                                              TransformStep::scale({4.0f, 4.0f, 1.0f})};
    scene.objects.push_back(makeObject(floor, composeTransform(steps)));
    scene.objects.back().spec.steps = steps; // written back as these steps
    scene.objects.push_back(std::move(pot));
    return scene;
}

void fitCamera(Scene& scene) {
    bool any = false;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    std::vector<BoundingSphere> spheres;
    for (const Object& o : scene.objects) {
        const PlacedMesh placed{&o.mesh, o.transform};
        const std::optional<BoundingSphere> sphere = boundingSphere({&placed, 1});
        if (!sphere)
            continue;
        const BoundingSphere& s = *sphere;
        spheres.push_back(s);
        lo = glm::min(lo, glm::dvec3(s.centre) - double(s.radius));
        hi = glm::max(hi, glm::dvec3(s.centre) + double(s.radius));
        any = true;
    }
    if (!any)
        return;
    const glm::dvec3 centre = 0.5 * lo + 0.5 * hi;
    double radius = 0.0;
    for (const BoundingSphere& s : spheres)
        radius = std::max(radius, glm::length(glm::dvec3(s.centre) - centre) + double(s.radius));
    if (!(radius > 0.0) || !std::isfinite(radius))
        radius = 1.0;
    Camera& cam = scene.camera;
    glm::dvec3 dir = glm::dvec3(cam.eye) - glm::dvec3(cam.target);
    dir = glm::length(dir) > 0.0 ? glm::normalize(dir) : glm::dvec3(0.0, 0.0, 1.0);
    const double aspect = double(scene.image.width) / double(scene.image.height);
    double distance;
    if (cam.projection == Projection::Perspective) {
        // The narrower of the two half-angles must hold the sphere.
        const double half =
            std::atan(std::tan(glm::radians(0.5 * double(cam.fovy))) * std::min(1.0, aspect));
        distance = 1.1 * radius / std::sin(half);
    } else {
        cam.height = float(2.2 * radius / std::min(1.0, aspect));
        distance = 2.0 * radius;
    }
    cam.target = glm::vec3(centre);
    cam.eye = glm::vec3(centre + dir * distance);
    cam.near = float(0.5 * (distance - radius));
    cam.far = float(2.0 * (distance + radius));
}

Scene sceneForModel(const std::filesystem::path& model, const LoadOptions& options,
                    BuildTimes* times) {
    ObjectSpec spec;
    spec.mesh = model;
    spec.normals = options.normals.value_or(NormalsMode::Vertex);
    spec.preferFileNormals = !options.normals;
    spec.weighting = Weighting::Uniform;
    Object object = makeObject(spec, glm::mat4(1.0f), times);
    const CameraPlacement placement = placementForModel(model, object.mesh, options);
    Scene scene = sceneForObject(std::move(object), placement);
    scene.twoSided = options.twoSided;
    return scene;
}

Scene sceneForObject(Object object, const CameraPlacement& placement) {
    Scene scene;
    const PlacedMesh placed{&object.mesh, object.transform};
    const BoundingSphere s = boundingSphere({&placed, 1}).value_or(BoundingSphere{});
    const float size = s.radius > 0.0f && std::isfinite(s.radius) ? s.radius : 1.0f;
    // TG takes the bounding sphere to the unit sphere at the origin: a model of any size and
    // place (1e30 across, or 1e7 away from the origin) gets the same, well-conditioned
    // matrices; a float projection of the model as it is would overflow.
    object.transform = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / size)) *
                       glm::translate(glm::mat4(1.0f), -s.centre) * object.transform;
    // The same as steps, so that a written scene says "scale, translate" (SceneWriter checks
    // that they compose to TG, bit for bit, before it writes them).
    object.spec.steps.insert(
        object.spec.steps.begin(),
        {TransformStep::scale(glm::vec3(1.0f / size)), TransformStep::translate(-s.centre)});
    Camera& cam = scene.camera;
    cam.projection = Projection::Perspective;
    cam.fovy = 60.0f;
    cam.target = glm::vec3(0.0f);
    cam.eye = glm::vec3(0.0f, 0.0f, 1.0f);
    // The direction first (frameSphere keeps it), then the distance when one is asked for:
    // in radii of the model's sphere, which TG made the unit sphere.
    ViewAngles direction = placement.angles;
    direction.distance.reset();
    placeCamera(cam, placement.up, placement.front, direction);
    frameSphere(cam, BoundingSphere{glm::vec3(0.0f), 1.0f});
    if (placement.angles.distance)
        placeCamera(cam, placement.up, placement.front, placement.angles);

    Light headlight;
    headlight.position = {0.0f, 0.0f, 0.0f};
    headlight.space = Space::Eye;
    scene.lights.push_back(headlight);

    // Inside out: turned the right way out (the winding reversed and the normals negated are
    // what the formulas give for the reversed mesh), and said so.
    scene.notes = object.notes;
    if (const auto finding = insideOutFinding(object, cam, scene.image)) {
        object.spec.turnRightWayOut = true;
        flipWinding(object.mesh);
        scene.notes.push_back(*finding + ": drawn the right way out");
    }
    scene.objects.push_back(std::move(object));
    return scene;
}

} // namespace llum
