#pragma once

#include "llum/core/Image.h"

#include <glm/vec3.hpp>

#include <string>
#include <utility>
#include <vector>

namespace llum::lecture {

struct Series {
    std::string name;
    std::vector<std::pair<double, double>> points; ///< (x, y), x increasing
    glm::vec3 color{1.0f, 0.6f, 0.2f};
};

/// A line plot: axes, ticks at the points' x values, one polyline per series, a legend.
struct Plot {
    std::string title, xLabel, yLabel;
    bool logX = false, logY = false;
    std::vector<Series> series;

    /// The plot as an SVG document.
    std::string svg(int width = 640, int height = 400) const;
    /// The same plot drawn into an image (labels in the bitmap font).
    Image png(int width = 640, int height = 400) const;
};

} // namespace llum::lecture
