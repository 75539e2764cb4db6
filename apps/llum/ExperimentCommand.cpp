#include "Commands.h"

#include "llum/lecture/Experiments.h"

#include "llum/core/Error.h"
#include "llum/core/Names.h"

#include <cstdio>
#include <memory>

namespace llum::cli {

void addExperimentCommand(CLI::App& app, Action& run) {
    struct Args {
        std::string name, out = "llum-experiment", shading;
        bool full = false;
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "experiment", "Answer one of the lecture's closing questions by measuring: vs-or-fs, "
                      "smoothing or cost; prints the answer and writes its figure");
    cmd->add_option("name", args->name, "vs-or-fs, smoothing or cost")
        ->required()
        ->check(CLI::IsMember({"vs-or-fs", "smoothing", "cost"}));
    cmd->add_option("--out", args->out, "folder for the figure (created if missing)")
        ->capture_default_str();
    cmd->add_option("--shading", args->shading,
                    "vs-or-fs: the mode to examine (default: gouraud and phong)")
        ->check(CLI::IsMember(nameList<Shading>()));
    cmd->add_flag("--full", args->full, "cost: the full sweep (256^2..2048^2, 2..2M triangles)");
    cmd->callback([args, &run] {
        run = [args] {
            if (args->name == "vs-or-fs") {
                std::printf("How to tell, by running a program, whether it lights per vertex or "
                            "per fragment: put a light close above the centre of a big square "
                            "(two triangles) and compare the centre pixel with the pixels at "
                            "the vertices. Interpolated colours cannot be brighter at the centre "
                            "than at every vertex; per-fragment lighting is.\n");
                std::vector<Shading> modes;
                if (args->shading.empty())
                    modes = {Shading::Gouraud, Shading::Phong};
                else
                    modes = {parseShading(args->shading)};
                for (Shading s : modes) {
                    const lecture::VsOrFsResult r = lecture::vsOrFs(s, args->out);
                    std::printf("%s:\n%s  %s%s: per %s\n", toString(s), r.report.c_str(),
                                r.answer.c_str(), toString(s),
                                r.perFragment ? "fragment" : "vertex");
                }
            } else if (args->name == "smoothing") {
                std::printf("When is edge smoothing (suavitzat d'arestes) needed?\n%s",
                            lecture::smoothing(args->out).c_str());
            } else {
                std::printf("Why does per-fragment lighting cost more (same formula)?\n%s",
                            lecture::cost(args->out, args->full).c_str());
            }
            return 0;
        };
    });
}

} // namespace llum::cli
