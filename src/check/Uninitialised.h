#pragma once

// A local read where, on some path, nothing was assigned to it yet (`vec3 color; color +=
// ...`, or a value given in one branch of an if only, or in a loop that may not run): its
// value is whatever the driver leaves there. Read from the program alone, following its
// blocks (docs/check.md, "uninitialised-variable").
#include "llum/check/Check.h"
#include "llum/glsl/Reading.h"

#include <string>
#include <vector>

namespace llum::check {

/// Adds one `uninitialised-variable` diagnosis per local float variable of `r` read before it
/// surely has a value, at the first such read. `file`: "vertex" or "fragment"; `source`: the
/// stage's text, where a switch's case labels and breaks are read (without it no case is sure
/// to run).
void uninitialisedReads(const glsl::StageReading& r, const char* file, std::vector<Diagnosis>& out,
                        const std::string& source = "");

} // namespace llum::check
