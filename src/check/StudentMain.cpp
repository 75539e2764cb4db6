// llum-student: the student's program in a process of its own, outside llum check's probes,
// which the library starts (StudentProgram.cpp's TrialRender, StudentServer.cpp): a loop, a
// driver crash or an allocation the caps refuse ends this process only.
//
//   llum-student --trial SIZE VERT FRAG OPTIONS   draws llum check's first probe at SIZE x
//                                                 SIZE once: exit 0, or 1 and why on stderr
//   llum-student --serve VERT FRAG OPTIONS        a scene per request on stdin, its image on
//                                                 stdout, until stdin ends (StudentServer.cpp)
//   llum-student --check TMPDIR                   a batch's submission checked per request on
//                                                 stdin, its report on stdout, until stdin ends
//                                                 (CheckWorker.h); its temporary folders in
//                                                 TMPDIR
//
// OPTIONS is the JSON the caller wrote beside the pair (StudentHelper.cpp).
#include "CheckWorker.h"
#include "StudentHelper.h"

#include "llum/check/Check.h"
#include "llum/check/StudentProgram.h"
#include "llum/check/StudentServer.h"
#include "llum/core/Error.h"
#include "llum/core/HeapTuning.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

int usage() {
    std::fprintf(stderr, "usage: llum-student --trial SIZE VERT FRAG OPTIONS\n"
                         "       llum-student --serve VERT FRAG OPTIONS\n"
                         "       llum-student --check TMPDIR\n"
                         "(llum runs this to draw the student's program in a process of its "
                         "own)\n");
    return 2;
}

// As `llum` says an error: one line.
int fail(std::string message, int status) {
    for (char& c : message)
        if (c == '\n')
            c = ' ';
    std::fprintf(stderr, "llum: error: %s\n", message.c_str());
    return status;
}

} // namespace

int main(int argc, char** argv) {
    using namespace llum;
    tuneHeap(); // as `llum` does: Mesa's buffers stay in the heap between draws
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "--check") {
        if (argc != 3)
            return usage();
        // Its answers alone on stdout: whatever else prints goes to stderr.
        const int answers = dup(STDOUT_FILENO);
        if (answers < 0 || dup2(STDERR_FILENO, STDOUT_FILENO) < 0 ||
            setenv("TMPDIR", argv[2], 1) != 0)
            return fail("cannot set up the check's process", 1);
        try {
            return check::serveChecks(STDIN_FILENO, answers);
        } catch (const std::exception& e) {
            return fail(e.what(), 1);
        }
    }
    const bool serve = mode == "--serve", trial = mode == "--trial";
    if ((!serve && !trial) || argc != (serve ? 5 : 6))
        return usage();
    const int first = serve ? 2 : 3;
    int size = 0;
    if (trial) {
        char* end = nullptr;
        const long n = std::strtol(argv[2], &end, 10);
        if (*end != '\0' || n < 1 || n > 1024)
            return usage();
        size = int(n);
    }
    // The caps of every process that runs the student's program (docs/robustness.md); the
    // CPU time only for the trial: --serve draws for as long as the viewer shows the pair.
    check::limitThisProcess(serve ? 0 : 120);
    try {
        const check::CheckOptions options = check::readStudentOptions(argv[first + 2]);
        const check::ShaderPair pair = check::readShaderPair(argv[first], argv[first + 1]);
        if (serve)
            return check::serveHere(pair, options, STDIN_FILENO, STDOUT_FILENO);
        const std::string e = check::trialRenderHere(pair, options, size);
        if (!e.empty())
            std::fprintf(stderr, "%s\n", e.c_str());
        return e.empty() ? 0 : 1;
    } catch (const IoError& e) {
        return fail(check::printable(e.what(), false), 2);
    } catch (const std::exception& e) {
        return fail(e.what(), 1);
    }
}
