// llum: the command line. Parses, fills options, calls the library; nothing else.
#include "Commands.h"

#include "llum/Error.h"
#include "llum/Version.h"

#include <cstdio>
#include <exception>
#include <string>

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

} // namespace

int main(int argc, char** argv) {
    CLI::App app("llum: a lighting laboratory for the classic empirical illumination model "
                 "(ambient + Lambert + Phong) with OpenGL 3.3",
                 "llum");
    app.set_version_flag("--version", std::string("llum ") + llum::VERSION);
    app.require_subcommand(1);
    llum::cli::Action run;
    llum::cli::addRenderCommand(app, run);
    llum::cli::addNormalsCommand(app, run);
    llum::cli::addBenchCommand(app, run);
    llum::cli::addDemoCommand(app, run);
    const auto known = [&app](const char* name) {
        for (const CLI::App* sub : app.get_subcommands({}))
            if (sub->get_name() == name)
                return true;
        return false;
    };
    if (argc > 1 && argv[1][0] != '-' && !known(argv[1]))
        return fail(std::string("unknown command \"") + argv[1] +
                        "\" (commands: render, normals, bench, demo; see llum --help)",
                    2);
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
