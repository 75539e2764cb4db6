#pragma once

// The colours the lecture's formula gives at one point: the reference's, with one colour
// mistake each (a missing term, Ia without ka, ...), and the same under the mistakes of L, N,
// v and R the trace names, so that a colour mistake is still told beneath one of those.
#include "llum/check/Trace.h"
#include "llum/core/Scene.h"
#include "llum/soft/Explain.h"

#include <glm/mat4x4.hpp>

#include <string>
#include <utility>
#include <vector>

namespace llum::check {

/// A point as the mesh gives it (before TG), with the object's TG.
struct Model {
    glm::vec3 position{0.0f}, normal{0.0f};
    glm::mat4 transform{1.0f};
};

/// The specular term as the lecture's formula gives it without the N.L > 0 gate.
glm::vec3 ungatedSpecular(const LightTerms& t, const Material& m, const glm::vec3& colour);

/// The colour of `e` with one mistake each (id, colour).
std::vector<std::pair<std::string, glm::vec3>> colourMistakes(const LightingExplanation& e,
                                                              const Scene& scene);

/// The reference's facts first (geometry ""), then those of every set of mistakes of L
/// (light-not-in-eye-space, light-as-direction, light-w-zero, light-times-model), N
/// (normal-not-transformed, normal-matrix), v (view-wrong-sign, view-from-model-vertex) and R
/// (reflect-wrong-sign), at most one of each kind: the terms recomputed with those vectors.
std::vector<PixelTrace::ColourFacts> colourFacts(const LightingExplanation& e, const Scene& scene,
                                                 const glm::mat4& view, const Model& model);

} // namespace llum::check
