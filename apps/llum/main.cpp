// llum: the command line. Registers each subcommand (one file each: parse the options, call
// the library) and turns what they throw into SPEC §4's error line and exit status.
#include "Commands.h"

#include "llum/core/Error.h"
#include "llum/core/HeapTuning.h"
#include "llum/core/Names.h"
#include "llum/core/Version.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

// SPEC §4: one line on stderr starting with "llum: error:".
int fail(const std::string& message, int status) {
    std::string line = message;
    for (char& c : line)
        if (c == '\n')
            c = ' ';
    std::fprintf(stderr, "llum: error: %s\n", line.c_str());
    return status;
}

// " (did you mean \"render\"?)" when one command is near enough, else nothing.
std::string didYouMean(const std::string& typed, const std::vector<std::string>& commands) {
    std::string best;
    std::size_t bestDistance = 0;
    for (const std::string& c : commands) {
        const std::size_t d = llum::editDistance(typed, c);
        if (best.empty() || d < bestDistance) {
            best = c;
            bestDistance = d;
        }
    }
    // At most 2 edits, and fewer than half the word: "rendr" is render, "xyz" is nothing.
    if (best.empty() || bestDistance > 2 || 2 * bestDistance >= typed.size())
        return "";
    return " (did you mean \"" + best + "\"?)";
}

} // namespace

int main(int argc, char** argv) {
    llum::tuneHeap();
    CLI::App app("llum: a lighting laboratory for the classic empirical illumination model "
                 "(ambient + Lambert + Phong) with OpenGL 3.3",
                 "llum");
    app.set_version_flag("--version", std::string("llum ") + llum::VERSION);
    app.require_subcommand(1);
    llum::cli::Action run;
    llum::cli::addRenderCommand(app, run);
    llum::cli::addNormalsCommand(app, run);
    llum::cli::addCompareCommand(app, run);
    llum::cli::addExplainCommand(app, run);
    std::string commands = "render, compare, explain, normals";
#ifdef LLUM_HAS_GL
    llum::cli::addBenchCommand(app, run);
    llum::cli::addDemoCommand(app, run);
    llum::cli::addFiguresCommand(app, run);
    llum::cli::addExperimentCommand(app, run);
    llum::cli::addCheckCommand(app, run);
    commands += ", check, bench, demo, figures, experiment";
#endif
#ifdef LLUM_HAS_VIEWER
    llum::cli::addViewCommand(app, run);
    commands += ", view";
#endif
    const auto known = [&app](const char* name) {
        for (const CLI::App* sub : app.get_subcommands({}))
            if (sub->get_name() == name)
                return true;
        return false;
    };
    if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
        std::vector<std::string> names;
        for (const CLI::App* sub : app.get_subcommands({}))
            names.push_back(sub->get_name());
        return fail(std::string("unknown command \"") + argv[1] + "\"" +
                        didYouMean(argv[1], names) + " (commands: " + commands +
                        "; see llum --help)",
                    2);
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return fail(std::string(e.what()) + " (see llum --help)", 2);
    }
    try {
        return run();
    } catch (const llum::UsageError& e) {
        return fail(std::string(e.what()) + " (see llum --help)", 2);
    } catch (const std::exception& e) {
        return fail(e.what(), 1);
    }
}
