#pragma once

#include "llum/Scene.h"

#include <vector>

namespace llum::viewer {

/// The scene's lights as the student's program must get them: an eye-space light (a model
/// alone is lit from the eye) converted to the world position and direction it has under the
/// scene's camera, so that the pair receives it in the space it expects (llum check binds a
/// light position as a world position, times view for a pair that wants SCO).
std::vector<Light> studentLights(const Scene& scene);

} // namespace llum::viewer
