#include "Commands.h"

#include "llum/Check.h"
#include "llum/Error.h"
#include "llum/StudentProgram.h"
#include "llum/StudentServer.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include <unistd.h>

namespace llum::cli {

namespace {

// Beside the batch folder, never inside it (where a student's folder could be a link into it):
// `submissions/` -> `submissions-llum-check/`.
std::filesystem::path defaultBatchOut(const std::string& batch) {
    std::error_code ec;
    std::filesystem::path dir = std::filesystem::weakly_canonical(batch, ec);
    if (ec)
        dir = std::filesystem::absolute(batch);
    if (!dir.has_filename())
        dir = dir.parent_path();
    if (dir.filename().empty() || dir == dir.root_path())
        return std::filesystem::current_path() / "llum-check";
    return dir.parent_path() / (dir.filename().string() + "-llum-check");
}

} // namespace

void addCheckCommand(CLI::App& app, Action& run) {
    struct Args {
        std::string vert, frag, names, batch, out, exercise, lightSpace = "world";
        std::vector<std::string> sets;
        std::string moodle;
        check::BatchOptions batchOptions;
        bool json = false, serve = false, followSymlinks = false;
        double budget = 0.0;
        int trial = 0;
        check::CheckOptions options;
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "check", "Run a student's lighting shaders against llum's reference on probe scenes and "
                 "say what is wrong (docs/check.md); exit 0 if every probe passes, 1 if any "
                 "fails, 2 on bad usage or a file that cannot be read");
    cmd->add_option("vertex", args->vert, "the student's vertex shader (GLSL 330 core)");
    cmd->add_option("fragment", args->frag, "the student's fragment shader");
    cmd->add_option(
        "--names", args->names,
        "JSON object mapping roles to the student's names ({\"posFocus\": \"lightPos\"})");
    cmd->add_option("--out", args->out,
                    "write each probe's student, reference and diff images here "
                    "(batch: the reports and thumbnails; default DIR-llum-check beside DIR)");
    CLI::Option* lightSpace =
        cmd->add_option("--light-space", args->lightSpace,
                        "world: the shader multiplies posFocus by view (the lecture); eye: it gets "
                        "posFocus in SCO")
            ->check(CLI::IsMember({"world", "eye"}))
            ->capture_default_str();
    cmd->add_option("--timeout", args->options.timeoutSeconds,
                    "seconds a student render may take per probe")
        ->check(CLI::Range(0.05, 3600.0))
        ->capture_default_str();
    cmd->add_option("--size", args->options.size, "probe image size in pixels")
        ->check(CLI::Range(16, 1024))
        ->capture_default_str();
    cmd->add_option("--max-diff", args->options.maxDiff,
                    "per-channel difference (0-255) a pixel may have against the reference")
        ->check(CLI::Range(0, 255))
        ->capture_default_str();
    cmd->add_option("--max-fraction", args->options.maxFraction,
                    "fraction of pixels allowed over --max-diff for a probe to pass")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--set", args->sets,
                    "NAME=VALUE[,VALUE...]: a uniform that is no role (an array element as "
                    "NAME[i]); repeatable")
        ->allow_extra_args(false);
    cmd->add_flag("--json", args->json, "print one JSON object instead of the text report");
    cmd->add_option("--exercise", args->exercise,
                    "FILE: what the exercise asks (JSON: stage per-vertex|per-fragment|either, "
                    "lights [{kind: scene|camera}], specular phong; docs/check.md)");
    // The viewer's trial of a new version (llum/StudentProgram.h), not for users: no group.
    cmd->add_option("--trial", args->trial, "draw the first probe once at N x N, exit 0 or 1")
        ->check(CLI::Range(1, 1024))
        ->group("");
    // The viewer's "yours" view drawn every frame (llum/StudentServer.h): requests on stdin,
    // images on stdout, until stdin ends. Not for users either.
    cmd->add_flag("--serve", args->serve,
                  "draw the pair for each request on stdin, images on stdout")
        ->group("");
    cmd->add_option("--moodle,--grades", args->moodle,
                    "with --batch: also write a CSV for Moodle's grade import (Identifier, "
                    "Grade, Feedback comments; docs/check.md)");
    cmd->add_option("--points", args->batchOptions.points,
                    "with --moodle: the grade of a pass (a fail gets up to half)")
        ->check(CLI::Range(0.0, 1000.0))
        ->capture_default_str();
    cmd->add_option("--jobs", args->batchOptions.jobs,
                    "with --batch: submissions checked at once (0: one per core)")
        ->check(CLI::Range(0, 256))
        ->capture_default_str();
    cmd->add_flag("--follow-symlinks", args->followSymlinks,
                  "with --batch: follow symbolic links (a submission folder, a shader file) "
                  "instead of giving each an error row");
    cmd->add_option("--budget", args->budget,
                    "with --batch: seconds one submission may take in all (default 15, or "
                    "LLUM_CHECK_BUDGET)")
        ->check(CLI::Range(1.0, 36000.0));
    cmd->add_option("--batch", args->batch,
                    "check every subfolder of DIR (one .vert and one .frag each); writes "
                    "report.csv and report.html");
    cmd->callback([args, lightSpace, &run] {
        args->options.lightSpaceGiven = lightSpace->count() > 0;
        run = [args]() -> int {
            const bool files = !args->vert.empty() || !args->frag.empty();
            if (args->batch.empty() && (args->vert.empty() || args->frag.empty()))
                throw UsageError("check needs STUDENT.vert and STUDENT.frag, or --batch DIR");
            if (args->batch.empty() && !args->moodle.empty())
                throw UsageError("--moodle needs --batch DIR");
            if (!args->batch.empty() && files)
                throw UsageError("check takes either --batch DIR or two shader files, not both");
            check::CheckOptions o = args->options;
            o.lightSpace =
                args->lightSpace == "eye" ? check::LightSpace::Eye : check::LightSpace::World;
            for (const std::string& a : args->sets)
                o.set.insert(check::parseSetArgument(a));
            try {
                if (!args->names.empty())
                    o.names = check::readNamesFile(args->names);
                if (!args->exercise.empty())
                    o.exercise = check::readExerciseFile(args->exercise);
                if (!args->batch.empty()) {
                    const std::filesystem::path out = args->out.empty()
                                                          ? defaultBatchOut(args->batch)
                                                          : std::filesystem::path(args->out);
                    check::BatchOptions b = args->batchOptions;
                    b.moodle = args->moodle;
                    b.followSymlinks = args->followSymlinks;
                    b.budgetSeconds = args->budget;
                    check::catchInterrupts();
                    std::vector<check::BatchEntry> entries;
                    try {
                        entries = check::checkBatch(args->batch, o, out, b);
                    } catch (const check::Interrupted& e) {
                        std::fprintf(
                            stderr, "llum: interrupted: the rows finished are in %s and %s\n",
                            check::printable((out / "report.csv").string(), false).c_str(),
                            check::printable((out / "report.html").string(), false).c_str());
                        return 128 + e.signal();
                    }
                    int passed = 0;
                    for (const auto& e : entries)
                        passed += e.error.empty() && e.report.passed;
                    std::printf("%d of %zu submissions pass; wrote %s and %s\n", passed,
                                entries.size(),
                                check::printable((out / "report.csv").string(), false).c_str(),
                                check::printable((out / "report.html").string(), false).c_str());
                    return passed == int(entries.size()) ? 0 : 1;
                }
                if (args->serve || args->trial > 0) // the viewer's children: capped too
                    check::limitThisProcess(args->serve ? 0 : 120);
                if (args->serve)
                    return check::serveHere(check::readShaderPair(args->vert, args->frag), o,
                                            STDIN_FILENO, STDOUT_FILENO);
                if (args->trial > 0) {
                    const std::string e = check::trialRenderHere(
                        check::readShaderPair(args->vert, args->frag), o, args->trial);
                    if (!e.empty())
                        std::fprintf(stderr, "%s\n", e.c_str());
                    return e.empty() ? 0 : 1;
                }
                o.outDir = args->out;
                // Files given the wrong way round: one line saying so, not the driver's noise
                // about the other stage's built-ins.
                check::refuseSwappedPair(args->vert, args->frag, args->followSymlinks);
                check::catchInterrupts();
                check::CheckReport r;
                try {
                    r = check::checkShaders(args->vert, args->frag, o);
                } catch (const check::Interrupted& e) {
                    std::fprintf(stderr, "llum: interrupted\n");
                    return 128 + e.signal();
                }
                // The student's text (an #error's) reaches the terminal with its control
                // characters shown, not obeyed; JSON escapes them itself.
                std::fputs((args->json ? check::formatJson(r)
                                       : check::printable(check::formatText(r), true))
                               .c_str(),
                           stdout);
                return r.passed ? 0 : 1;
            } catch (const IoError& e) {
                std::fprintf(stderr, "llum: error: %s\n",
                             check::printable(e.what(), false).c_str());
                return 2; // the issue: a file that cannot be read is a usage error here
            }
        };
    });
}

} // namespace llum::cli
