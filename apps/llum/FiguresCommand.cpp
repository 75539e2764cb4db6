#include "Commands.h"

#include "llum/lecture/Figures.h"

#include "llum/core/Error.h"

#include <cstdio>
#include <memory>

namespace llum::cli {

void addFiguresCommand(CLI::App& app, Action& run) {
    struct Args {
        std::string out = "llum-figures";
        int size = 224;
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "figures", "Render the lecture's figures (PNG + scene JSON each) and an index.html, "
                   "headless, and print the PNGs' paths");
    cmd->add_option("--out", args->out, "folder for the gallery (created if missing)")
        ->capture_default_str();
    cmd->add_option("--size", args->size, "pixels per panel side")
        ->capture_default_str()
        ->check(CLI::Range(32, 2048));
    cmd->callback([args, &run] {
        run = [args] {
            for (const auto& path : lecture::writeFigures(args->out, args->size))
                std::printf("%s\n", path.string().c_str());
            std::printf("%s\n", (std::filesystem::path(args->out) / "index.html").string().c_str());
            return 0;
        };
    });
}

} // namespace llum::cli
