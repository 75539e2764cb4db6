#include "Options.h"
#include "llum/io/Progress.h"

#include "llum/core/Error.h"
#include "llum/core/ImageCompare.h"
#include "llum/core/Names.h"
#include "llum/io/Png.h"
#include "llum/scene/SceneLoader.h"

#include <cstdio>
#include <filesystem>

namespace llum::cli {

void ImageOptions::add(CLI::App& cmd) {
    cmd.add_option("--shading", shading, "none, flat, gouraud or phong (overrides the scene)")
        ->check(CLI::IsMember(nameList<Shading>()));
    cmd.add_option("--width", width, "image width in pixels");
    cmd.add_option("--height", height, "image height in pixels");
    cmd.add_option("--samples", samples, "MSAA samples per pixel (1 = off)");
}

void ImageOptions::apply(Scene& scene) const {
    auto inRange = [](const char* name, std::optional<int> v, int lo, int hi) {
        if (v && (*v < lo || *v > hi))
            throw UsageError(std::string("--") + name + " must be between " + std::to_string(lo) +
                             " and " + std::to_string(hi) + ", got " + std::to_string(*v));
    };
    inRange("width", width, 1, MAX_IMAGE_SIZE);
    inRange("height", height, 1, MAX_IMAGE_SIZE);
    inRange("samples", samples, 1, MAX_SAMPLES);
    const long long w = width.value_or(scene.image.width), h = height.value_or(scene.image.height);
    if (w * h > MAX_IMAGE_PIXELS)
        throw UsageError(std::to_string(w) + "x" + std::to_string(h) + " is " +
                         std::to_string(w * h) + " pixels, more than llum renders (" +
                         std::to_string(MAX_IMAGE_PIXELS) + ")");
    if (shading)
        scene.shading = parseShading(*shading);
    if (width)
        scene.image.width = *width;
    if (height)
        scene.image.height = *height;
    if (samples)
        scene.image.samples = *samples;
}

void CompareOptions::add(CLI::App& cmd) {
    cmd.add_option("--max-diff", maxDiff,
                   "per-channel difference (0-255) a pixel may have and still count as equal")
        ->check(CLI::Range(0, 255))
        ->capture_default_str();
    cmd.add_option("--max-fraction", maxFraction,
                   "fraction of the pixels allowed over --max-diff for the comparison to pass")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd.add_option("--diff", diff, "write a heat map of the differences to this PNG");
}

int CompareOptions::run(const Image& actual, const Image& reference,
                        const std::string& what) const {
    const ImageComparison c = compareImages(actual, reference, maxDiff);
    const bool pass = c.passes(maxFraction);
    std::printf("max_diff %d\nmean_diff %.4f\npixels_over %zu\nfraction_over %.6f "
                "(threshold %d/255, allowed %.6f)\n%s: %s\n",
                c.maxDiff, c.meanDiff, c.pixelsOver, c.fractionOver, maxDiff, maxFraction,
                what.c_str(), pass ? "pass" : "FAIL");
    if (!diff.empty())
        writeImage(legend ? withHeatMapLegend(c.heatMap, maxDiff) : c.heatMap, diff);
    return pass ? 0 : 1;
}

void ViewArgs::add(CLI::App& cmd) {
    cmd.add_option("--view", view,
                   "AZIMUTH,ELEVATION[,DISTANCE]: the camera around its target, in degrees (0,0: "
                   "from the front) and scene units (a model alone: radii of its sphere)");
    cmd.add_option("--up", up,
                   "x, y, z or auto: the up axis (auto: a model's format and shape; a scene's "
                   "own camera)");
}

void ViewArgs::into(LoadOptions& options) const {
    if (view)
        options.view = parseViewAngles(*view);
    if (up)
        options.up = parseUpAxis(*up);
}

void LoadArgs::add(CLI::App& cmd) {
    camera.add(cmd);
    cmd.add_option("--normals", normals,
                   "file (the model's own), vertex (smoothed) or face, for every mesh (overrides "
                   "the scene; a model alone uses its file's normals where it has them)")
        ->check(CLI::IsMember({"file", "vertex", "face"}));
    cmd.add_flag("--two-sided", twoSided,
                 "light both sides of every face (the scene's two_sided: true)");
}

LoadOptions LoadArgs::options() const {
    LoadOptions o;
    if (normals)
        o.normals = parse<NormalsMode>(*normals).value(); // IsMember let only a name through
    o.twoSided = twoSided;
    camera.into(o);
    return o;
}

Scene readInput(const std::string& path, const LoadOptions& options, Progress* progress) {
    // `default` names the built-in scene wherever a scene is taken (a file of that name, when
    // there is one, is read instead).
    std::error_code ec;
    if (path == "default" && !std::filesystem::exists(path, ec)) {
        Scene scene = defaultScene();
        applyView(scene.camera, options);
        return scene;
    }
    Scene scene = loadInput(path, options);
    if (progress != nullptr && !scene.notes.empty())
        progress->clear();
    for (const std::string& note : scene.notes)
        std::fprintf(stderr, "llum: note: %s\n", note.c_str());
    return scene;
}

#ifdef LLUM_HAS_GL
void StudentArgs::add(CLI::App& cmd, const char* what) {
    cmd.add_option("--shaders", shaders, what)->expected(2);
    cmd.add_option("--set", set, "NAME=VALUE[,VALUE...]: a uniform of the pair's")->expected(1);
    cmd.add_option("--names", names,
                   "with --shaders: JSON object mapping roles to the pair's names, as llum check "
                   "takes it ({\"posFocus\": \"lightPos\"})");
    cmd.add_option("--budget", budget,
                   "with --shaders: seconds the pair's draws may take in all before llum stops "
                   "(0: no bound)")
        ->check(CLI::Range(0.0, 36000.0))
        ->capture_default_str();
}

check::ShaderPair StudentArgs::pair() const {
    return check::readShaderPair(shaders[0], shaders[1]);
}

check::CheckOptions StudentArgs::options() const {
    check::CheckOptions o;
    for (const std::string& s : set)
        o.set.insert(check::parseSetArgument(s));
    if (!names.empty())
        o.names = check::readNamesFile(names);
    return o;
}
#endif

} // namespace llum::cli
