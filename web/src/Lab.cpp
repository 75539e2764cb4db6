#include "Lab.h"

#include "WebGl.h"

#include "llum/core/Error.h"
#include "llum/core/Messages.h"
#include "llum/lab/Controls.h"
#include "llum/lab/PictureClicks.h"
#include "llum/lab/SceneEdits.h"
#include "llum/lab/SplitViews.h"
#include "llum/lecture/LectureScenes.h"
#include "llum/scene/SceneLoader.h"
#include "llum/scene/SceneWriter.h"
#include "llum/soft/SoftRenderer.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <new>
#include <utility>

namespace llum::web {

namespace {

// The page's memory is at most 1 GiB (web/CMakeLists.txt): 4096x4096 needs about 200 MiB
// (the image, depth and visibility buffers); the command line's 16384 a side would not fit.
constexpr int PAGE_MAX_SIDE = 4096;

// "" or the message of what `f` threw: lab::edit's calls check everything before they change
// anything.
template <class F> std::string attempt(F&& f) {
    try {
        f();
        return {};
    } catch (const std::exception& e) {
        return e.what();
    }
}

// The page has no threads: one, said here so that no renderer asks for more.
RenderOptions pageOptions() {
    RenderOptions o;
    o.threads = 1;
    return o;
}

// Why WebGL2 cannot draw the scene as SPEC §2 says, or "".
std::string gpuCannot(const Scene& scene) {
    if (scene.shading == Shading::Flat && scene.provokingVertex == ProvokingVertex::First)
        return "this scene takes flat colours from the first vertex, which WebGL2 cannot: "
               "drawn with the CPU reference";
    return {};
}

} // namespace

Lab::Lab() {
    lab_.setScene(defaultScene(), {});
}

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
    return attempt([&] {
        if (name == "default")
            return lab_.setScene(defaultScene(), {});
        if (name == "square")
            return lab_.setScene(lecture::squareUnderLight(0.5f, Shading::Phong, 8, 256), {});
        if (name == "bunny")
            return lab_.setScene(sceneForModel(lecture::BUNNY), {});
        if (name == "close-light" || name == "floor" ||
            (name.rfind("lecture/", 0) == 0 && name.find('/', 8) == std::string::npos &&
             name.find("..") == std::string::npos &&
             std::filesystem::exists("/scenes/" + name + ".json")))
            return lab_.setScene(loadScene("/scenes/" + name + ".json"), {});
        throw UsageError("no scene named \"" + name + "\" (" + sceneNames() + ")");
    });
}

std::string Lab::loadFile(const std::string& path) {
    try {
        lab_.setScene(loadInput(path), {});
        return {};
    } catch (const std::bad_alloc&) { // past -sMAXIMUM_MEMORY: nothing of it is kept
        const bool scene = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
        return path + ": the " + (scene ? "scene" : "model") +
               " does not fit in the page's memory (1 GiB); the last scene stays";
    } catch (const std::exception& e) {
        return e.what();
    }
}

std::string Lab::run(const std::string& lines) {
    return lab::runLines(lab_, lines);
}

std::string Lab::controls() const {
    return lab::controlsJson(lab_);
}

std::string Lab::setShading(const std::string& mode) {
    return attempt([&] { lab_.scene.shading = parseShading(mode); });
}

std::string Lab::setSize(int width, int height) {
    if (width < 1 || height < 1 || width > PAGE_MAX_SIDE || height > PAGE_MAX_SIDE)
        return "the page draws 1 to " + std::to_string(PAGE_MAX_SIDE) + " pixels a side, not " +
               std::to_string(width) + "x" + std::to_string(height);
    lab_.scene.image.width = width;
    lab_.scene.image.height = height;
    return {};
}

// The every-object edits rebuild every mesh (lab::edit), on a copy of the scene kept only
// if none threw (a model read again may be gone); the GPU's copy goes too.
template <class F> std::string Lab::everyObject(F&& edit) {
    lab_.reuploadAll = true;
    return attempt([&] {
        Scene next = lab_.scene;
        edit(next);
        lab_.scene = std::move(next);
    });
}

std::string Lab::setNormals(const std::string& mode) {
    return everyObject([&](Scene& s) { lab::edit::setNormals(s, mode); });
}

std::string Lab::setWeighting(const std::string& mode) {
    return everyObject([&](Scene& s) { lab::edit::setWeighting(s, mode); });
}

std::string Lab::setSubdivisions(int n) {
    return everyObject([&](Scene& s) { lab::edit::setSubdivisions(s, n); });
}

std::string Lab::setLightPosition(int light, float x, float y, float z) {
    return attempt([&] {
        lab::edit::movePosition(lab::edit::light(lab_.scene, light), {x, y, z});
    });
}

std::string Lab::dragLight(int light, float x0, float y0, float x1, float y1) {
    return attempt([&] { lab::dragLight(lab_, light, {x0, y0}, {x1, y1}); });
}

std::string Lab::viewLabels(const std::string& language) const {
    return lab::viewLabels(lab_.split, lab_.scene, {},
                           parseLanguage(language).value_or(Language::English));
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
    lab_.reuploadAll = true;
    return {};
}

void Lab::loseGpu() {
    gpu_.reset(); // its GL calls on a lost context do nothing
    useGpu_ = false;
    lab_.reuploadAll = true;
}

std::string Lab::deviceName() const {
    return gpu_ ? gpu_->deviceName() : std::string();
}

// The edits' meshes rebuilt (lab::settleEdits); the GPU's copy is out of date after any,
// and after a new scene or renderer, until the GPU next draws.
void Lab::settle() {
    const bool edited = !lab::settleEdits(lab_).empty();
    upload_ = std::exchange(lab_.reuploadAll, false) || edited || upload_;
}

// Draws one view. The meshes go up to the GPU when an edit changed them since the GPU last
// drew (settleEdits says so; a frame the CPU draws leaves that for the GPU's next one).
Image Lab::renderOne(const Scene& scene) {
    const std::string note = useGpu_ ? gpuCannot(scene) : std::string();
    if (!note.empty())
        renderNote_ = note;
    if (useGpu_ && note.empty()) {
        Image image = gpu_->render(scene, std::exchange(upload_, false));
        lastRenderer_ = "gpu";
        return image;
    }
    lastRenderer_ = "cpu";
    return SoftRenderer().render(scene, pageOptions());
}

Image Lab::renderShaded(Shading shading) {
    renderNote_.clear();
    settle();
    Scene s = lab_.scene;
    s.shading = shading;
    return renderOne(s);
}

double Lab::render() {
    try {
        const auto start = std::chrono::steady_clock::now();
        renderNote_.clear();
        settle();
        lab::SplitPicture picture =
            lab::drawSplit(lab_.scene, lab_.split, [this](const Scene& s) { return renderOne(s); });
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

std::string Lab::explain(int x, int y) const {
    return lab::explainPicture(lab_.scene, lab_.split, image_, x, y, pageOptions());
}

std::vector<float> Lab::vectors(int x, int y) const {
    return lab::pictureVectors(lab_.scene, lab_.split, x, y, pageOptions());
}

std::string Lab::sceneJson() const {
    return llum::sceneJson(lab_.scene, "/");
}

std::string Lab::notes() const {
    std::string out;
    for (const std::string& n : lab_.scene.notes)
        out += n + "\n";
    return out;
}

} // namespace llum::web
