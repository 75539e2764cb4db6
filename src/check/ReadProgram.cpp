// The program's reading for a front end (llum/check/ReadProgram.h): llum check's own.
#include "llum/check/ReadProgram.h"

#include "CheckInternal.h"

namespace llum::check {

ProgramReading readStudentProgram(const ProgramSource& student, const Interface& roles,
                                  const CheckOptions& options) {
    return readProgram(student, roles, options);
}

} // namespace llum::check
