// llum-import: llum's Assimp reader as a program of its own, which llum runs in a child
// process for every model that is not OBJ (ImportChild.cpp). Assimp 5.2 crashes on some
// malformed files and never returns on others; here that ends this process only.
//
//   llum-import FILE    (the answer, binary, on standard output)
#include "Readers.h"
#include "llum/io/AtomicFile.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: llum-import FILE\n(llum runs this to read a model with "
                             "Assimp in a child process; its answer is binary)\n");
        return 2;
    }
    // Die of a crash as the signal says (no sanitizer handler), so llum can tell.
    for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT})
        std::signal(sig, SIG_DFL);
    const std::string answer = llum::io::importAnswer(argv[1]);
    // _exit: Assimp's leftovers go with the process, nothing to flush or check at exit.
    _exit(llum::writeAll(STDOUT_FILENO, answer) == 0 ? 0 : 3);
}
