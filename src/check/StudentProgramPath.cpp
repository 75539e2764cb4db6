// studentProgram() alone: the build's folder is compiled into this source (LLUM_STUDENT_BUILT)
// and into no other, so that ccache can reuse the others' objects in a clone elsewhere.
#include "StudentHelper.h"

#include "llum/core/Error.h"
#include "llum/io/Subprocess.h"

namespace llum::check {

std::filesystem::path studentProgram() {
    const std::filesystem::path program = io::helperProgram(
        "llum-student", "LLUM_STUDENT", LLUM_STUDENT_INSTALLED, LLUM_STUDENT_BUILT);
    if (program.empty())
        throw Error("cannot run the student's program: llum-student is not installed beside "
                    "llum (LLUM_STUDENT names it)");
    return program;
}

} // namespace llum::check
