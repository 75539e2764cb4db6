#include "Commands.h"

#include "llum/lecture/Demo.h"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace llum::cli {

void addDemoCommand(CLI::App& app, Action& run) {
    auto out = std::make_shared<std::string>("llum-demo");
    CLI::App* cmd = app.add_subcommand(
        "demo", "Render the built-in default scene (a teapot on a square under a close light) "
                "in the four shading modes and print the PNGs' paths");
    cmd->add_option("--out", *out, "folder for the PNGs (created if missing)")
        ->capture_default_str();
    cmd->callback([out, &run] {
        run = [out] {
            lecture::writeDemo(*out, [](const std::filesystem::path& file) {
                std::printf("%s\n", file.string().c_str());
            });
            return 0;
        };
    });
}

} // namespace llum::cli
