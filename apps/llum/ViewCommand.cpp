#include "Commands.h"
#include "Options.h"

#include "llum/check/Check.h"
#include "llum/core/Error.h"
#include "llum/core/Messages.h"
#include "llum/lab/SceneSync.h"

#include "Viewer.h"

#include <memory>
#include <optional>

namespace llum::cli {

void addViewCommand(CLI::App& app, Action& run) {
    struct Args {
        std::string input, size, script, names, lang = "en";
        int benchmarkFrames = 0;
        std::vector<std::string> shaders, sets;
        ViewArgs camera;
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "view", "Open the interactive viewer (a window) on a scene, a model, or the default scene");
    cmd->add_option("input", args->input, "scene file (.json) or model; the default scene if none");
    cmd->add_option("--size", args->size, "the 3D view's exact size, WxH (the window is fixed)");
    cmd->add_option("--script", args->script, "a file of viewer commands, run one per frame");
    cmd->add_option("--lang", args->lang,
                    "ca, es or en: the language of the panel, the view labels, the inspector and "
                    "the status lines (default en)");
    args->camera.add(*cmd);
    cmd->add_option("--benchmark-frames", args->benchmarkFrames,
                    "draw N frames as fast as possible, print the frame rate, quit")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--shaders", args->shaders,
                    "the student's pair, VERT FRAG: the \"yours\" view, beside the reference")
        ->expected(2);
    cmd->add_option("--names", args->names,
                    "with --shaders: JSON object mapping roles to the student's names (as llum "
                    "check)");
    cmd->add_option("--set", args->sets,
                    "with --shaders: NAME=VALUE, a uniform's value (as llum check); repeatable");
    cmd->callback([args, &run] {
        run = [args] {
            viewer::ViewerOptions o;
            const std::optional<Language> language = parseLanguage(args->lang);
            if (!language)
                throw UsageError("--lang: expected ca, es or en, got \"" + args->lang + "\"");
            o.language = *language;
            if (!args->input.empty())
                o.input = args->input;
            args->camera.into(o.load);
            if (!args->size.empty()) {
                const glm::ivec2 size = lab::parseViewSize(args->size);
                o.width = size.x;
                o.height = size.y;
            }
            if (!args->script.empty())
                o.script = args->script;
            o.benchmarkFrames = args->benchmarkFrames;
            if (!args->shaders.empty())
                o.shaders = {args->shaders[0], args->shaders[1]};
            else if (!args->names.empty() || !args->sets.empty())
                throw UsageError("--names and --set go with --shaders VERT FRAG");
            if (!args->names.empty()) {
                o.checkOptions.names = check::readNamesFile(args->names);
                o.checkArguments.insert(o.checkArguments.end(), {"--names", args->names});
            }
            for (const std::string& a : args->sets) {
                o.checkOptions.set.insert(check::parseSetArgument(a));
                o.checkArguments.insert(o.checkArguments.end(), {"--set", a});
            }
            return viewer::runViewer(o);
        };
    });
}

} // namespace llum::cli
