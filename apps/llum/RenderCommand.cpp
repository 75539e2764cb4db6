#include "Commands.h"
#include "Options.h"

#include "llum/GlRenderer.h"
#include "llum/Image.h"

#include <future>
#include <memory>

namespace llum::cli {

void addRenderCommand(CLI::App& app, Action& run) {
    struct Args {
        std::string input, output;
        ImageOptions image;
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "render", "Render a scene file (.json) or a model alone to a PNG, headless");
    cmd->add_option("input", args->input, "scene file (.json) or model (OBJ, PLY, STL, OFF, ...)")
        ->required();
    cmd->add_option("-o,--output", args->output, "the PNG to write")->required();
    args->image.add(*cmd);
    cmd->callback([args, &run] {
        run = [args] {
            // Reading the model and starting OpenGL (loading the driver) take about as long
            // as each other: do both at once.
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
            const Scene scene = loading.get();
            writePng(renderer->render(scene), args->output);
            return 0;
        };
    });
}

} // namespace llum::cli
