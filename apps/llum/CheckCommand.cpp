#include "Commands.h"
#include "Options.h"

#include "llum/check/Check.h"
#include "llum/check/StudentProgram.h"
#include "llum/core/Error.h"
#include "llum/core/Messages.h"
#include "llum/core/Names.h"
#include "llum/io/AtomicFile.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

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
    std::string name = dir.filename().string();
    for (const char* ext : {".zip", ".tar.gz", ".tgz", ".tar"}) // Moodle's download itself
        if (name.size() > std::strlen(ext) &&
            name.compare(name.size() - std::strlen(ext), std::string::npos, ext) == 0) {
            name.resize(name.size() - std::strlen(ext));
            break;
        }
    return dir.parent_path() / (name + "-llum-check");
}

} // namespace

void addCheckCommand(CLI::App& app, Action& run) {
    struct Args {
        std::string vert, frag, names, batch, out, exercise, lightSpace = "world";
        std::vector<std::string> sets;
        std::string moodle, worksheet, columns, skeleton, gradescope, lang = "en";
        check::BatchOptions batchOptions;
        bool json = false, followSymlinks = false;
        double budget = 0.0;
        check::CheckOptions options;
        ViewArgs camera;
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
            ->check(CLI::IsMember(nameList<Space>()))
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
    cmd->add_option("--moodle,--grades", args->moodle,
                    "with --batch: also write a CSV for Moodle's grade import (Identifier, "
                    "Grade, Feedback comments; docs/check.md)");
    cmd->add_option("--moodle-worksheet", args->worksheet,
                    "with --moodle: Moodle's grading worksheet as downloaded (Download grading "
                    "worksheet); --moodle writes it back with Grade and Feedback comments "
                    "filled, every other field as read (docs/teachers.md)");
    cmd->add_option("--moodle-columns", args->columns,
                    "IDENTIFIER,GRADE,FEEDBACK: the worksheet's headers for them when Moodle is "
                    "in a language other than English, Catalan or Spanish");
    cmd->add_option("--lang", args->lang,
                    "en, ca or es: the language of the batch's report pages and of the "
                    "feedback comments (default en; verdict and mistake ids stay as they are)")
        ->check(CLI::IsMember({"en", "ca", "es"}));
    cmd->add_option("--gradescope", args->gradescope,
                    "FILE: also write Gradescope's autograder results.json for this pair (score "
                    "under the exercise's rubric, one test per probe; docs/teachers.md)");
    cmd->add_option("--skeleton", args->skeleton,
                    "with --batch: the course's skeleton folder; a shader of it left unchanged "
                    "is not taken for the student's when there is another");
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
    args->camera.add(*cmd);
    cmd->add_option("--batch", args->batch,
                    "check every submission in DIR or in Moodle's download zip (a folder each, "
                    "Moodle's names and flat layout read; docs/teachers.md); writes report.csv "
                    "and report.html");
    cmd->callback([args, lightSpace, &run] {
        args->options.lightSpaceGiven = lightSpace->count() > 0;
        run = [args]() -> int {
            const bool files = !args->vert.empty() || !args->frag.empty();
            if (args->batch.empty() && (args->vert.empty() || args->frag.empty()))
                throw UsageError("check needs STUDENT.vert and STUDENT.frag, or --batch DIR");
            if (args->batch.empty() && !args->moodle.empty())
                throw UsageError("--moodle needs --batch DIR");
            if (!args->worksheet.empty() && args->moodle.empty())
                throw UsageError("--moodle-worksheet needs --moodle OUT.csv (where the filled "
                                 "worksheet goes)");
            if (!args->batch.empty() && !args->gradescope.empty())
                throw UsageError("--gradescope is for one pair (Gradescope runs the autograder "
                                 "once per submission), not --batch");
            if (args->batch.empty() && (!args->skeleton.empty() || !args->worksheet.empty()))
                throw UsageError("--skeleton and --moodle-worksheet need --batch DIR");
            if (!args->batch.empty() && files)
                throw UsageError("check takes either --batch DIR or two shader files, not both");
            check::CheckOptions o = args->options;
            o.lightSpace =
                parse<Space>(args->lightSpace).value(); // IsMember let only a name through
            for (const std::string& a : args->sets)
                o.set.insert(check::parseSetArgument(a));
            const LoadOptions camera = args->camera.options(); // --view, --up: every probe's
            o.view = camera.view;
            o.up = camera.up;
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
                    b.moodleWorksheet = args->worksheet;
                    b.moodleColumns = args->columns;
                    b.language = parseLanguage(args->lang).value(); // IsMember: one of three
                    b.skeleton = args->skeleton;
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
                if (!args->gradescope.empty()) {
                    check::BatchEntry entry;
                    entry.report = r;
                    check::Rubric rubric = o.exercise.rubric;
                    if (!rubric.maxGiven)
                        rubric.max = args->batchOptions.points;
                    writeFileAtomically(args->gradescope,
                                        check::gradescopeJson(
                                            entry, rubric, check::gradingLine(o.exercise, rubric)));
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
            } catch (const ParseError& e) { // a worksheet that is not one
                std::fprintf(stderr, "llum: error: %s\n",
                             check::printable(e.what(), false).c_str());
                return 2;
            }
        };
    });
}

} // namespace llum::cli
