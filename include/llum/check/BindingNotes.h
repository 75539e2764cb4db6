#pragma once

// The student's interface as llum check bound it, in words, for a front end that draws the
// pair itself (the page's "your shaders" lists them under the editors).

#include "llum/check/Check.h"

#include <string>
#include <vector>

namespace llum::check {

/// One line each: the roles bound ("bound: vertex, normal, If = colFocus"), the light's space
/// where posFocus is bound, the roles with no variable, each uniform that is no role and what
/// it is given (the light's position, the camera's, a neutral value; not --set's), and the
/// binding's errors. Nothing for what is not there.
std::vector<std::string> bindingNotes(const Interface& roles, LightSpace space);

} // namespace llum::check
