#include "Commands.h"
#include "Options.h"

#include "llum/GlRenderer.h"
#include "llum/Image.h"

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
            Scene scene = loadInput(args->input);
            args->image.apply(scene);
            GlRenderer renderer;
            writePng(renderer.render(scene), args->output);
            return 0;
        };
    });
}

} // namespace llum::cli
