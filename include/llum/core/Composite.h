#pragma once

#include "llum/core/Image.h"

#include <string>
#include <vector>

namespace llum {

/// One image of a composite with the label drawn under it.
struct Panel {
    Image image;
    std::string label;
};

/// Where a panel's image landed in the composite (pixels, row 0 at the top).
struct PanelRect {
    int x = 0, y = 0, width = 0, height = 0;
    std::string label;
};

/// Panels side by side in rows of `columns`, a title above and each label under its panel,
/// on a dark grey page. Panels of a row share the first panel's size.
struct Composite {
    Image image;
    std::vector<PanelRect> panels;
};

/// `labelScale`: the bitmap font's scale for the title and labels (2: 14 pixels a line).
Composite composePanels(const std::vector<Panel>& panels, const std::string& title, int columns = 0,
                        int labelScale = 2);

/// Copies `src` into `dst` with its top-left corner at (x, y), clipped.
void blit(Image& dst, const Image& src, int x, int y);

/// Fills a rectangle, clipped.
void fillRect(Image& image, int x, int y, int w, int h, glm::u8vec4 color);

} // namespace llum
