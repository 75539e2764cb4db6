#include "Commands.h"
#include "Options.h"

#include "llum/core/Image.h"
#include "llum/io/Png.h"

#include <memory>

namespace llum::cli {

void addCompareCommand(CLI::App& app, Action& run) {
    struct Args {
        std::string a, b;
        CompareOptions compare;
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Compare two images: print the max and mean channel difference and the "
                   "fraction of pixels over --max-diff; exit 0 if they agree, 1 if they do not "
                   "(or cannot be read), 2 on bad usage");
    cmd->add_option("a", args->a, "first PNG")->required();
    cmd->add_option("b", args->b, "second PNG (the reference)")->required();
    args->compare.add(*cmd);
    args->compare.legend = true;
    cmd->callback([args, &run] {
        run = [args] {
            return args->compare.run(readPng(args->a), readPng(args->b), "comparison");
        };
    });
}

} // namespace llum::cli
