#include "Lab.h"

#include "WebGl.h"

#include "llum/Error.h"
#include "llum/Explain.h"
#include "llum/SceneLoader.h"
#include "llum/SceneWriter.h"
#include "llum/SoftRenderer.h"
#include "llum/lecture/LectureScenes.h"

#include <chrono>
#include <exception>

namespace llum::web {

namespace {

// The page's memory is at most 1 GiB (web/CMakeLists.txt): 4096x4096 needs about 200 MiB
// (the image, depth and visibility buffers); the command line's 16384 a side would not fit.
constexpr int PAGE_MAX_SIDE = 4096;

// The page has no threads: one, said here so that no renderer asks for more.
RenderOptions pageOptions() {
    RenderOptions o;
    o.threads = 1;
    return o;
}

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

// Why WebGL2 cannot draw the scene as SPEC §2 says, or "".
std::string gpuCannot(const Scene& scene) {
    if (scene.shading == Shading::Flat && scene.provokingVertex == ProvokingVertex::First)
        return "this scene takes flat colours from the first vertex, which WebGL2 cannot: "
               "drawn with the CPU reference";
    return {};
}

} // namespace

Lab::Lab() : scene_(defaultScene()) {}

Lab::~Lab() = default;

std::string Lab::sceneNames() {
    return "default,close-light,floor,square,bunny";
}

std::string Lab::loadNamed(const std::string& name) {
    meshesChanged_ = true;
    return tryChange(scene_, [&](Scene& s) {
        if (name == "default")
            s = defaultScene();
        else if (name == "close-light" || name == "floor")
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
    return tryChange(scene_, [&](Scene& s) { s = loadInput(path); });
}

std::string Lab::setShading(const std::string& mode) {
    return tryChange(scene_, [&](Scene& s) { s.shading = parseShading(mode); });
}

std::string Lab::setNormals(const std::string& mode) {
    meshesChanged_ = true;
    return tryChange(scene_, [&](Scene& s) {
        if (mode != "face" && mode != "vertex")
            throw UsageError("normals are face or vertex, not \"" + mode + "\"");
        for (Object& o : s.objects) {
            o.spec.normals = mode == "face" ? NormalsMode::Face : NormalsMode::Vertex;
            o.spec.preferFileNormals = false;
            buildObject(o);
        }
    });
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

std::vector<float> Lab::lightPosition(int light) const {
    if (light < 0 || light >= lightCount())
        return {};
    const glm::vec3 p = scene_.lights[std::size_t(light)].position;
    return {p.x, p.y, p.z};
}

void Lab::setLightPosition(int light, float x, float y, float z) {
    if (light >= 0 && light < lightCount())
        scene_.lights[std::size_t(light)].position = {x, y, z};
}

std::vector<float> Lab::material() const {
    if (scene_.objects.empty())
        return {};
    const Mesh& mesh = scene_.objects.front().mesh;
    const Material m = mesh.uniformMaterial().value_or(
        scene_.objects.front().spec.material.value_or(Material::defaults()));
    return {m.ambient.x, m.ambient.y,  m.ambient.z,  m.diffuse.x,  m.diffuse.y,
            m.diffuse.z, m.specular.x, m.specular.y, m.specular.z, m.shininess};
}

void Lab::setMaterial(const std::vector<float>& v) {
    if (scene_.objects.empty() || v.size() != 10)
        return;
    const Material m{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}, v[9]};
    Object& o = scene_.objects.front();
    o.spec.material = m;
    o.mesh.setMaterial(m);
    meshesChanged_ = true;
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

std::string Lab::deviceName() const {
    return gpu_ ? gpu_->deviceName() : std::string();
}

double Lab::render() {
    try {
        const auto start = std::chrono::steady_clock::now();
        renderNote_ = useGpu_ ? gpuCannot(scene_) : std::string();
        if (useGpu_ && renderNote_.empty()) {
            image_ = gpu_->render(scene_, meshesChanged_);
            meshesChanged_ = false;
            lastRenderer_ = "gpu";
        } else {
            image_ = SoftRenderer().render(scene_, pageOptions());
            lastRenderer_ = "cpu";
        }
        renderError_.clear();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count();
    } catch (const std::exception& e) { // std::bad_alloc past the page's memory
        renderError_ = e.what();
        return -1.0;
    }
}

std::string Lab::explain(int x, int y) const {
    try {
        return explanationText(explainPixel(scene_, x, y, pageOptions()), scene_);
    } catch (const std::exception& e) {
        return e.what();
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
