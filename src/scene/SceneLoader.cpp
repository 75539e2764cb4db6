#include "llum/SceneLoader.h"

#include "llum/Error.h"
#include "llum/ModelImport.h"
#include "llum/Normals.h"
#include "llum/Primitives.h"
#include "llum/VertexCache.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace llum {

bool isSceneFile(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".json";
}

namespace {

Mesh makePrimitive(const ObjectSpec& spec) {
    const std::string& p = spec.primitive;
    if (p == "quad")
        return makeQuad(spec.subdivisions);
    if (p == "cube")
        return makeCube();
    if (p == "sphere")
        return makeSphere(spec.slices, spec.stacks);
    if (p == "icosphere")
        return makeIcosphere(spec.subdivisions);
    if (p == "torus")
        return makeTorus(spec.majorRadius, spec.minorRadius, spec.rings, spec.sides);
    if (p == "teapot")
        return makeTeapot(spec.tessellation);
    throw ParseError("unknown primitive \"" + p +
                     "\" (valid: quad, cube, sphere, icosphere, torus, teapot)");
}

struct Sphere {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
};

// The centre of the bounding box and the farthest vertex from it: not the smallest sphere,
// but a tight enough one for framing, and stable.
Sphere boundingSphere(const Mesh& mesh, const glm::mat4& tg) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : mesh.positions) {
        const glm::vec3 q = glm::vec3(tg * glm::vec4(p, 1.0f));
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    Sphere s;
    s.centre = 0.5f * lo + 0.5f * hi; // (lo + hi) / 2 would overflow near FLT_MAX
    // In double: the squared distances of a 1e30-sized model overflow a float.
    double r2 = 0.0;
    const glm::dvec3 c(s.centre);
    for (const glm::vec3& p : mesh.positions) {
        const glm::dvec3 d = glm::dvec3(glm::vec3(tg * glm::vec4(p, 1.0f))) - c;
        r2 = std::max(r2, glm::dot(d, d));
    }
    s.radius = float(std::sqrt(r2));
    return s;
}

Object makeObject(ObjectSpec spec, const glm::mat4& tg) {
    Object o;
    o.spec = std::move(spec);
    o.transform = tg;
    buildObject(o);
    return o;
}

} // namespace

void buildObject(Object& object) {
    const ObjectSpec& spec = object.spec;
    const bool isMesh = spec.primitive.empty();
    const std::string where = isMesh ? spec.mesh.string() : "primitive " + spec.primitive;
    Mesh mesh;
    bool fileNormals = false;
    if (isMesh) {
        ImportedModel model = importModel(spec.mesh);
        mesh = std::move(model.mesh);
        fileNormals = model.hasFileNormals && !mesh.normals.empty();
    } else {
        mesh = makePrimitive(spec);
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
    teapot.primitive = "teapot";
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
    floor.primitive = "quad";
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

Scene sceneForModel(const std::filesystem::path& model) {
    ObjectSpec spec;
    spec.mesh = model;
    spec.normals = NormalsMode::Vertex;
    spec.weighting = Weighting::Uniform;
    return sceneForObject(makeObject(spec, glm::mat4(1.0f)));
}

Scene sceneForObject(Object object) {
    Scene scene;
    const Sphere s = boundingSphere(object.mesh, object.transform);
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
    const float radius = 1.0f;
    // The sphere fits a cone of half-angle fovy/2 at distance r / sin(fovy/2); 10% margin.
    Camera& cam = scene.camera;
    cam.projection = Projection::Perspective;
    cam.fovy = 60.0f;
    const float distance = 1.1f * radius / std::sin(glm::radians(0.5f * cam.fovy));
    cam.target = glm::vec3(0.0f);
    cam.eye = glm::vec3(0.0f, 0.0f, distance);
    cam.up = {0.0f, 1.0f, 0.0f};
    cam.near = 0.5f * (distance - radius);
    cam.far = 2.0f * (distance + radius);

    Light headlight;
    headlight.position = {0.0f, 0.0f, 0.0f};
    headlight.space = Space::Eye;
    scene.lights.push_back(headlight);

    scene.objects.push_back(std::move(object));
    return scene;
}

} // namespace llum
