#include "Commands.h"
#include "Options.h"

#include "llum/Error.h"
#include "llum/GlRenderer.h"
#include "llum/Image.h"
#include "llum/SceneLoader.h"
#include "llum/SoftRenderer.h"

#include <future>
#include <memory>

namespace llum::cli {

void addRenderCommand(CLI::App& app, Action& run) {
    struct Args {
        std::string input, output, backend = "gl", reference, interpolation = "perspective";
        ImageOptions image;
        CompareOptions compare;
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "render", "Render a scene file (.json) or a model alone to a PNG, headless; with "
                  "--reference, compare the render with an image and exit 1 if they differ");
    cmd->add_option("input", args->input, "scene file (.json) or model (OBJ, PLY, STL, OFF, ...)")
        ->required();
    cmd->add_option("-o,--output", args->output, "the PNG to write")->required();
    args->image.add(*cmd);
    cmd->add_option("--backend", args->backend,
                    "gl: OpenGL (EGL, headless); cpu: the CPU reference renderer (one sample "
                    "per pixel)")
        ->check(CLI::IsMember({"gl", "cpu"}))
        ->capture_default_str();
    cmd->add_option("--interpolation", args->interpolation,
                    "cpu backend: perspective (as OpenGL) or affine (the lecture's screen-space "
                    "formulas, for comparison)")
        ->check(CLI::IsMember({"perspective", "affine"}))
        ->capture_default_str();
    cmd->add_option("--reference", args->reference,
                    "compare the render with this PNG (--max-diff, --max-fraction, --diff)");
    args->compare.add(*cmd);
    cmd->callback([args, &run] {
        run = [args] {
            Image image;
            if (args->backend != "cpu" && args->interpolation != "perspective")
                throw UsageError("--interpolation affine needs --backend cpu (OpenGL always "
                                 "interpolates with perspective correction)");
            if (args->backend == "cpu") {
                Scene scene = loadInput(args->input);
                args->image.apply(scene);
                RenderOptions options;
                if (args->interpolation == "affine")
                    options.interpolation = Interpolation::Affine;
                image = SoftRenderer().render(scene, options);
            } else {
                // Reading the model and starting OpenGL (loading the driver) take about as
                // long as each other: do both at once.
                auto loading = std::async(std::launch::async, [args] {
                    Scene scene = loadInput(args->input);
                    args->image.apply(scene);
                    return scene;
                });
                std::unique_ptr<GlRenderer> renderer;
                try {
                    renderer = std::make_unique<GlRenderer>();
                } catch (...) {
                    loading.get(); // a bad input is the error to report, if there is one
                    throw;
                }
                image = renderer->render(loading.get());
            }
            const Image reference = args->reference.empty() ? Image() : readPng(args->reference);
            writePng(image, args->output);
            return args->reference.empty() ? 0 : args->compare.run(image, reference, "reference");
        };
    });
}

} // namespace llum::cli
