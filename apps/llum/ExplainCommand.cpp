#include "Commands.h"
#include "Options.h"
#include "llum/io/Watchdog.h"

#include "llum/core/Error.h"
#include "llum/soft/Explain.h"
#ifdef LLUM_HAS_GL
#include "llum/check/Trace.h"
#include "llum/gl/GlRenderer.h"
#endif

#include <cstdio>
#include <memory>

namespace llum::cli {

void addExplainCommand(CLI::App& app, Action& run) {
    struct Args {
        std::string input, pixel;
        ImageOptions image;
        ViewArgs camera;
        bool json = false, noGpu = false;
#ifdef LLUM_HAS_GL
        StudentArgs student;
#endif
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "explain", "Explain one pixel: the triangle hit, its vertices in SCA and SCO, the "
                   "interpolation weights, each lighting term, the colour before and after "
                   "clamping, and what the GPU renderer wrote there");
    cmd->add_option("input", args->input, "scene file (.json) or model")->required();
    cmd->add_option("--pixel", args->pixel, "X,Y of the pixel (row 0 is the top, as in the PNG)")
        ->required();
    args->image.add(*cmd);
    args->camera.add(*cmd);
    cmd->add_flag("--json", args->json, "print one JSON object instead of text");
    cmd->add_flag("--no-gpu", args->noGpu, "do not render with OpenGL for comparison");
#ifdef LLUM_HAS_GL
    args->student.add(*cmd, "VERT FRAG: the student's pair, traced at the pixel on the driver (its "
                            "values line by line beside the reference's quantities), then the "
                            "reference's own explanation");
#endif
    cmd->callback([args, &run] {
        run = [args] {
            int x = 0, y = 0;
            char end = 0;
            if (std::sscanf(args->pixel.c_str(), "%d,%d%c", &x, &y, &end) != 2)
                throw UsageError("--pixel takes X,Y (two integers), got \"" + args->pixel + "\"");
            Scene scene = readInput(args->input, args->camera.options());
            args->image.apply(scene);
            PixelExplanation e = explainPixel(scene, x, y);
#ifdef LLUM_HAS_GL
            std::string traced;
            if (args->student.given()) {
                const check::ShaderPair pair = args->student.pair();
                const check::CheckOptions options = args->student.options();
                const Watchdog bound(args->student.budget, "the trace of your shaders at pixel " +
                                                               std::to_string(x) + "," +
                                                               std::to_string(y));
                const check::PixelTrace t = check::tracePixel(pair, options, scene, x, y);
                traced = args->json ? check::traceJson(t, pair) : check::traceText(t, pair);
            }
            if (!args->noGpu) {
                Scene single = scene;
                single.image.samples = 1; // the CPU pipeline's one sample
                e.gpu = GlRenderer().render(single).at(x, y);
            }
#endif
            std::string out =
                args->json ? explanationJson(e, scene) + "\n" : explanationText(e, scene);
#ifdef LLUM_HAS_GL
            if (!traced.empty())
                out = args->json ? "{\"trace\": " + traced + ",\n\"reference\": " + out + "}\n"
                                 : traced + "\nthe reference (llum's own pipeline):\n" + out;
#endif
            std::fputs(out.c_str(), stdout);
            return 0;
        };
    });
}

} // namespace llum::cli
