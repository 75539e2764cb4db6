#include "Lab.h"

#include "llum/lab/CameraMoves.h"
#include "llum/lab/SceneEdits.h"

#include "WebGl.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"
#include "llum/core/Primitives.h"
#include "llum/lecture/LectureScenes.h"
#include "llum/scene/SceneLoader.h"
#include "llum/scene/SceneWriter.h"
#include "llum/soft/SoftRenderer.h"

#include <glm/matrix.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <new>
#include <optional>

namespace llum::web {

namespace {

// The page's memory is at most 1 GiB (web/CMakeLists.txt): 4096x4096 needs about 200 MiB
// (the image, depth and visibility buffers); the command line's 16384 a side would not fit.
constexpr int PAGE_MAX_SIDE = 4096;

// Runs `change` on a copy of the scene and keeps it only if nothing threw.
template <class F> std::string tryChange(Scene& scene, F&& change) {
    try {
        Scene next = scene;
        change(next);
        scene = std::move(next);
        return {};
    } catch (const std::exception& e) {
        return e.what();
    }
}

// Runs an edit that checks everything before it changes anything (lab::edit's setters), on the
// scene itself: no copy of its meshes per slider step.
template <class F> std::string tryEdit(F&& edit) {
    try {
        edit();
        return {};
    } catch (const std::exception& e) {
        return e.what();
    }
}

// Why WebGL2 cannot draw the scene as SPEC §2 says, or "".
std::string gpuCannot(const Scene& scene) {
    if (scene.shading == Shading::Flat && scene.provokingVertex == ProvokingVertex::First)
        return "this scene takes flat colours from the first vertex, which WebGL2 cannot: "
               "drawn with the CPU reference";
    return {};
}

Light* lightAt(Scene& scene, int light) {
    return &lab::edit::light(scene, light);
}

} // namespace

// The page has no threads: one, said here so that no renderer asks for more.
RenderOptions Lab::pageOptions() {
    RenderOptions o;
    o.threads = 1;
    return o;
}

Lab::Lab() : scene_(defaultScene()) {}

Lab::~Lab() = default;

std::string Lab::sceneNames() {
    std::string names = "default,close-light,floor,square,bunny";
    // The scenes of the lecture's figures (docs/scenes/lecture: `llum figures`' scene files).
    std::vector<std::string> lecture;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/scenes/lecture", ec))
        if (e.path().extension() == ".json")
            lecture.push_back(e.path().stem().string());
    std::sort(lecture.begin(), lecture.end());
    for (const std::string& name : lecture)
        names += ",lecture/" + name;
    return names;
}

std::string Lab::loadNamed(const std::string& name) {
    meshesChanged_ = true;
    return tryChange(scene_, [&](Scene& s) {
        if (name == "default")
            s = defaultScene();
        else if (name == "close-light" || name == "floor" ||
                 (name.rfind("lecture/", 0) == 0 && name.find('/', 8) == std::string::npos &&
                  name.find("..") == std::string::npos &&
                  std::filesystem::exists("/scenes/" + name + ".json")))
            s = loadScene("/scenes/" + name + ".json");
        else if (name == "square")
            s = lecture::squareUnderLight(0.5f, Shading::Phong, 8, 256);
        else if (name == "bunny")
            s = sceneForModel(lecture::BUNNY);
        else
            throw UsageError("no scene named \"" + name + "\" (" + sceneNames() + ")");
    });
}

std::string Lab::loadFile(const std::string& path) {
    meshesChanged_ = true;
    try {
        Scene next = loadInput(path);
        scene_ = std::move(next);
        return {};
    } catch (const std::bad_alloc&) { // past -sMAXIMUM_MEMORY: nothing of it is kept
        const bool scene = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
        return path + ": the " + (scene ? "scene" : "model") +
               " does not fit in the page's memory (1 GiB); the last scene stays";
    } catch (const std::exception& e) {
        return e.what();
    }
}

std::string Lab::setShading(const std::string& mode) {
    return tryChange(scene_, [&](Scene& s) { s.shading = parseShading(mode); });
}

std::string Lab::setNormals(const std::string& mode) {
    meshesChanged_ = true;
    return tryChange(scene_, [&](Scene& s) { lab::edit::setNormals(s, mode); });
}

std::string Lab::setSize(int width, int height) {
    return tryChange(scene_, [&](Scene& s) {
        if (width < 1 || height < 1 || width > PAGE_MAX_SIDE || height > PAGE_MAX_SIDE)
            throw UsageError("the page draws 1 to " + std::to_string(PAGE_MAX_SIDE) +
                             " pixels a side, not " + std::to_string(width) + "x" +
                             std::to_string(height));
        s.image.width = width;
        s.image.height = height;
    });
}

std::string Lab::setWeighting(const std::string& mode) {
    meshesChanged_ = true;
    return tryChange(scene_, [&](Scene& s) { lab::edit::setWeighting(s, mode); });
}

std::string Lab::weighting() const {
    if (scene_.objects.empty())
        return {};
    return std::string(format(scene_.objects.front().spec.weighting));
}

std::string Lab::setSubdivisions(int n) {
    meshesChanged_ = true;
    return tryChange(scene_, [&](Scene& s) { lab::edit::setSubdivisions(s, n); });
}

int Lab::subdivisions() const {
    for (const Object& o : scene_.objects)
        if (const PrimitiveParameter* p =
                o.spec.primitive ? findParameter(*o.spec.primitive, "subdivisions") : nullptr)
            return o.spec.*p->field;
    return -1;
}

std::string Lab::setSpecular(const std::string& model) {
    return tryChange(scene_, [&](Scene& s) {
        const std::optional<SpecularModel> m = parse<SpecularModel>(model);
        if (!m)
            throw UsageError("the specular model is phong or blinn, not \"" + model + "\"");
        s.specular = *m;
    });
}

std::string Lab::specular() const {
    return std::string(format(scene_.specular));
}

std::vector<float> Lab::lightColor(int light) const {
    if (light < 0 || light >= lightCount())
        return {};
    const glm::vec3 c = scene_.lights[std::size_t(light)].color;
    return {c.x, c.y, c.z};
}

std::string Lab::setLightColor(int light, float r, float g, float b) {
    return tryChange(
        scene_, [&](Scene& s) { lab::edit::setColour(*lightAt(s, light), glm::vec3(r, g, b)); });
}

std::string Lab::lightSpace(int light) const {
    if (light < 0 || light >= lightCount())
        return {};
    return std::string(format(scene_.lights[std::size_t(light)].space));
}

std::string Lab::setLightSpace(int light, const std::string& space) {
    return tryChange(scene_, [&](Scene& s) {
        const std::optional<Space> v = parse<Space>(space);
        if (!v)
            throw UsageError("a light's space is world or eye, not \"" + space + "\"");
        lightAt(s, light)->space = *v;
    });
}

std::string Lab::dragLight(int light, float x0, float y0, float x1, float y1) {
    return tryChange(scene_, [&](Scene& s) {
        Light& l = *lightAt(s, light);
        if (l.directional)
            throw UsageError("light " + std::to_string(light) +
                             " is directional: it has no position to drag");
        const float w = float(s.image.width), h = float(s.image.height);
        if (split_.enabled) { // a drag that starts in a view moves within that view's coordinates
            const float view = std::floor(x0 / w);
            x0 -= view * w;
            x1 -= view * w;
        }
        const std::optional<glm::vec3> to =
            lab::camera::dragPoint(s.camera, lab::camera::lightWorldPosition(s.camera, l), {x0, y0},
                                   {x1, y1}, int(w), int(h));
        if (!to)
            throw UsageError("light " + std::to_string(light) +
                             " is behind the camera: move it with the sliders");
        lab::camera::placeLight(s.camera, l, *to);
    });
}

std::vector<float> Lab::lightPosition(int light) const {
    if (light < 0 || light >= lightCount())
        return {};
    const glm::vec3 p = scene_.lights[std::size_t(light)].position;
    return {p.x, p.y, p.z};
}

std::string Lab::setLightPosition(int light, float x, float y, float z) {
    return tryEdit([&] { lab::edit::movePosition(*lightAt(scene_, light), glm::vec3(x, y, z)); });
}

std::vector<float> Lab::material(int object) const {
    if (object < 0 || object >= objectCount())
        return {};
    const Object& o = scene_.objects[std::size_t(object)];
    const Material m =
        o.mesh.uniformMaterial().value_or(o.spec.material.value_or(Material::defaults()));
    return {m.ambient.x, m.ambient.y,  m.ambient.z,  m.diffuse.x,  m.diffuse.y,
            m.diffuse.z, m.specular.x, m.specular.y, m.specular.z, m.shininess};
}

std::string Lab::setMaterial(int object, const std::vector<float>& v) {
    return tryEdit([&] {
        lab::edit::setMaterial(lab::edit::object(scene_, object), lab::edit::material(v));
        meshesChanged_ = true;
    });
}

std::string Lab::setRenderer(const std::string& name) {
    if (name == "cpu") {
        useGpu_ = false;
        return {};
    }
    if (name != "gpu")
        return "the renderer is gpu or cpu, not \"" + name + "\"";
    if (!gpu_) {
        try {
            gpu_ = std::make_unique<WebGlRenderer>("#gl-canvas");
        } catch (const std::exception& e) {
            return std::string("WebGL2 is not available here (") + e.what() +
                   "): the page draws with the CPU reference";
        }
    }
    useGpu_ = true;
    meshesChanged_ = true;
    return {};
}

void Lab::loseGpu() {
    gpu_.reset(); // its GL calls on a lost context do nothing
    useGpu_ = false;
    meshesChanged_ = true;
}

std::string Lab::deviceName() const {
    return gpu_ ? gpu_->deviceName() : std::string();
}

Image Lab::renderOne(const Scene& scene) {
    const std::string note = useGpu_ ? gpuCannot(scene) : std::string();
    if (!note.empty())
        renderNote_ = note;
    if (useGpu_ && note.empty()) {
        Image image = gpu_->render(scene, meshesChanged_);
        meshesChanged_ = false;
        lastRenderer_ = "gpu";
        return image;
    }
    lastRenderer_ = "cpu";
    return SoftRenderer().render(scene, pageOptions());
}

Image Lab::renderShaded(Shading shading) {
    renderNote_.clear();
    Scene s = scene_;
    s.shading = shading;
    return renderOne(s);
}

double Lab::render() {
    try {
        const auto start = std::chrono::steady_clock::now();
        renderNote_.clear();
        lab::SplitPicture picture =
            lab::drawSplit(scene_, split_, [this](const Scene& s) { return renderOne(s); });
        image_ = std::move(picture.image);
        heatMax_ = picture.heatMax;
        renderError_.clear();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count();
    } catch (const std::exception& e) { // std::bad_alloc past the page's memory
        renderError_ = e.what();
        return -1.0;
    }
}

std::string Lab::sceneJson() const {
    return llum::sceneJson(scene_, "/");
}

std::string Lab::shading() const {
    return toString(scene_.shading);
}

std::string Lab::normals() const {
    if (scene_.objects.empty())
        return {};
    return scene_.objects.front().spec.normals == NormalsMode::Face ? "face" : "vertex";
}

std::string Lab::notes() const {
    std::string out;
    for (const std::string& n : scene_.notes)
        out += n + "\n";
    return out;
}

} // namespace llum::web
