#pragma once

#include "llum/core/Scene.h"
#include "llum/lab/InspectedPoint.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace llum::viewer {

using lab::InspectedPoint, lab::LabelBox, lab::VectorsLayout, lab::layoutVectors, lab::placeLabels,
    lab::stackLabels, lab::vectorsLegend; ///< llum/lab/InspectedPoint.h

/// Draws N, L, R (H for Blinn) and v at the point with N.L, R.v and each term's value, a
/// marker on the picked pixel and, per vertex, the interpolated colour there: ImGui's
/// foreground draw list, clipped to the view.
/// Its words are `language`'s.
void drawVectors(const InspectedPoint& p, const Scene& scene, int width, int height, int views,
                 float length, Language language = Language::English);

} // namespace llum::viewer
