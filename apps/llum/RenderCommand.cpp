#include "Commands.h"
#include "Options.h"
#include "llum/io/Progress.h"
#include "llum/io/Watchdog.h"

#include "llum/core/Error.h"
#ifdef LLUM_HAS_GL
#include "llum/check/Trace.h"
#include "llum/gl/GlRenderer.h"
#endif
#include "llum/core/Image.h"
#include "llum/core/Names.h"
#include "llum/io/Png.h"
#include "llum/soft/SoftRenderer.h"

#include <cstdio>
#include <future>
#include <memory>

namespace llum::cli {

void addRenderCommand(CLI::App& app, Action& run) {
    struct Args {
#ifdef LLUM_HAS_GL
        std::string backend = "gl";
#else
        std::string backend = "cpu"; // built without OpenGL
#endif
        std::string input, output, reference, interpolation = "perspective";
        ImageOptions image;
        LoadArgs load;
        CompareOptions compare;
        bool quiet = false;
        std::string watch;
        bool watchAlone = false;
#ifdef LLUM_HAS_GL
        StudentArgs student;
#endif
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "render", "Render a scene file (.json) or a model alone to a PNG, headless; with "
                  "--reference, compare the render with an image and exit 1 if they differ");
    cmd->add_option("input", args->input, "scene file (.json) or model (OBJ, PLY, STL, OFF, ...)")
        ->required();
    cmd->add_option("-o,--output", args->output, "the image to write: .png, .jpg or .jpeg")
        ->required();
    args->image.add(*cmd);
    args->load.add(*cmd);
    cmd->add_flag("--quiet", args->quiet, "no progress on stderr (shown only on a terminal)");
    cmd->add_option("--backend", args->backend,
                    "gl: OpenGL (EGL, headless); cpu: the CPU reference renderer (one sample "
                    "per pixel)")
#ifdef LLUM_HAS_GL
        ->check(CLI::IsMember(nameList<Backend>()))
#else
        ->check(CLI::IsMember({"cpu"}))
#endif
        ->capture_default_str();
    cmd->add_option("--interpolation", args->interpolation,
                    "cpu backend: perspective (as OpenGL) or affine (the lecture's screen-space "
                    "formulas, for comparison)")
        ->check(CLI::IsMember(nameList<Interpolation>()))
        ->capture_default_str();
    cmd->add_option("--reference", args->reference,
                    "compare the render with this PNG (--max-diff, --max-fraction, --diff)");
    args->compare.add(*cmd);
#ifdef LLUM_HAS_GL
    args->student.add(*cmd, "VERT FRAG: draw with the student's pair instead (bound as llum "
                            "check binds it)");
    cmd->add_option("--watch", args->watch,
                    "NAME[@LINE]: with --shaders, the fragment shader's variable at every pixel "
                    "as false colour (a vector as (v+1)/2, a scalar on a ramp with its range)");
    cmd->add_flag("--watch-alone", args->watchAlone,
                  "with --watch: the variable alone, not the reference's quantity beside it");
#endif
    cmd->callback([args, &run] {
        run = [args] {
            // The extensions first: a wrong one is a usage error before any work (SPEC §4).
            imageFormatOf(args->output);
            if (!args->compare.diff.empty())
                imageFormatOf(args->compare.diff);
            Progress progress(args->quiet);
            progress.stage("loading " + args->input);
            Image image;
            if (parse<Backend>(args->backend) != Backend::Cpu &&
                parse<Interpolation>(args->interpolation) != Interpolation::PerspectiveCorrect)
                throw UsageError("--interpolation affine needs --backend cpu (OpenGL always "
                                 "interpolates with perspective correction)");
#ifdef LLUM_HAS_GL
            if (!args->watch.empty() && !args->student.given())
                throw UsageError("--watch needs --shaders VERT FRAG");
            if (args->student.given()) {
                const check::ShaderPair pair = args->student.pair();
                const check::CheckOptions options = args->student.options();
                Scene scene = readInput(args->input, args->load.options(), &progress);
                args->image.apply(scene);
                progress.stage("drawing the student's pair");
                const Watchdog bound(args->student.budget, "drawing your shaders");
                if (args->watch.empty()) {
                    image = check::renderStudent(pair, options, scene);
                } else {
                    const check::WatchImage w =
                        check::watchVariable(pair, options, scene, args->watch, !args->watchAlone);
                    image = w.sideBySide();
                    if (!w.referenceName.empty())
                        std::fprintf(stderr, "llum: note: beside it, the reference's %s\n",
                                     w.referenceName.c_str());
                    std::fprintf(
                        stderr, "llum: note: %s at %zu pixels%s\n", w.what.c_str(), w.covered,
                        w.vector
                            ? ""
                            : (", from " + std::to_string(w.low) + " to " + std::to_string(w.high))
                                  .c_str());
                }
            } else
#endif
                if (parse<Backend>(args->backend) == Backend::Cpu) {
                Scene scene = readInput(args->input, args->load.options(), &progress);
                args->image.apply(scene);
                progress.stage("drawing (cpu)");
                RenderOptions options;
                options.interpolation = parse<Interpolation>(args->interpolation).value();
                image = SoftRenderer().render(scene, options);
            } else {
#ifdef LLUM_HAS_GL
                // Reading the model and starting OpenGL (loading the driver) take about as
                // long as each other: do both at once.
                auto loading = std::async(std::launch::async, [args, &progress] {
                    Scene scene = readInput(args->input, args->load.options(), &progress);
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
                Scene scene = loading.get();
                progress.stage("drawing");
                image = renderer->render(scene);
#endif
            }
            const Image reference = args->reference.empty() ? Image() : readPng(args->reference);
            progress.stage("writing " + args->output);
            writeImage(image, args->output);
            progress.clear();
            return args->reference.empty() ? 0 : args->compare.run(image, reference, "reference");
        };
    });
}

} // namespace llum::cli
