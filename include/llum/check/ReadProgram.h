#pragma once

// The program read as llum check reads it (its reading and trace, docs/check.md), for a front
// end that draws a student's pair itself: where the pair computes its lighting, so that its
// reference follows that stage (the page's "your shaders").

#include "llum/check/Check.h"
#include "llum/check/StudentRenderer.h"

namespace llum::check {

/// What `student` says of itself (ProgramReading: the stage, "per-vertex", "per-fragment" or
/// "" where it cannot be read, with notes saying why), its roles bound as `roles`
/// (mapInterface, mapByUse, assignValues). It draws the program: natively in a child process,
/// in the page on the current WebGL2 context.
ProgramReading readStudentProgram(const ProgramSource& student, const Interface& roles,
                                  const CheckOptions& options = {});

} // namespace llum::check
