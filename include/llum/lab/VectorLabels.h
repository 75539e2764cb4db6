#pragma once

// The words beside an inspected point's arrows, decided without a window: the arrows' names,
// the colour at the pixel (per vertex), each point's N.L, R.v (N.H) and terms, all placed
// inside the view and apart (placeLabels), and the line that says how many were left out. The
// viewer measures the text (its font) and draws what this returns.
#include "llum/core/Messages.h"
#include "llum/core/Scene.h"
#include "llum/lab/InspectedPoint.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <functional>
#include <string>
#include <vector>

namespace llum::lab {

struct VectorLabel {
    std::string text;
    /// The arrow it names ('N', 'L', 'R', 'H' or 'v'), or 0 for the values' white text.
    char arrow = 0;
    LabelBox box; ///< placed: box.shown is false for one left out
};

struct VectorLabels {
    std::vector<VectorLabel> labels;
    std::string legend; ///< "N labels left out ..." (empty: none left out)
    glm::vec2 legendAt{0.0f};
    /// Per vertex, the first label is the colour at the pixel: this colour, in a swatch at the
    /// start of its box.
    bool swatch = false;
    glm::vec3 color{0.0f};
};

/// The labels of `p`'s view for its arrows `lay` (layoutVectors with the same sizes); a text's
/// size is `measure(text)` and a line's height `lineHeight` (the view's label and the corner's
/// line above them are kept clear).
VectorLabels vectorLabels(const InspectedPoint& p, const Scene& scene, const VectorsLayout& lay,
                          int width, int height, int views, Language language,
                          const std::function<glm::vec2(const std::string&)>& measure,
                          float lineHeight);

} // namespace llum::lab
