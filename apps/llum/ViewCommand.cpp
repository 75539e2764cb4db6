#include "Commands.h"

#include "llum/Error.h"

#include "Viewer.h"

#include <memory>

namespace llum::cli {

void addViewCommand(CLI::App& app, Action& run) {
    struct Args {
        std::string input, size, script;
        int benchmarkFrames = 0;
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "view", "Open the interactive viewer (a window) on a scene, a model, or the default scene");
    cmd->add_option("input", args->input, "scene file (.json) or model; the default scene if none");
    cmd->add_option("--size", args->size, "the 3D view's exact size, WxH (the window is fixed)");
    cmd->add_option("--script", args->script, "a file of viewer commands, run one per frame");
    cmd->add_option("--benchmark-frames", args->benchmarkFrames,
                    "draw N frames as fast as possible, print the frame rate, quit")
        ->check(CLI::PositiveNumber);
    cmd->callback([args, &run] {
        run = [args] {
            viewer::ViewerOptions o;
            if (!args->input.empty())
                o.input = args->input;
            if (!args->size.empty()) {
                int w = 0, h = 0;
                char x = 0, extra = 0;
                if (std::sscanf(args->size.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 ||
                    (x != 'x' && x != 'X') || w < 1 || h < 1 || w > 16384 || h > 16384)
                    throw UsageError("--size: expected WxH with 1 <= W, H <= 16384, got \"" +
                                     args->size + "\"");
                o.width = w;
                o.height = h;
            }
            if (!args->script.empty())
                o.script = args->script;
            o.benchmarkFrames = args->benchmarkFrames;
            return viewer::runViewer(o);
        };
    });
}

} // namespace llum::cli
