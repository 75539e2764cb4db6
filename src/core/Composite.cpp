#include "llum/core/Composite.h"

#include "llum/core/BitmapFont.h"

#include "llum/core/Error.h"

#include <algorithm>

namespace llum {

namespace {

constexpr int GAP = 8;
constexpr glm::u8vec4 PAGE{40, 40, 44, 255};
constexpr glm::vec3 INK{0.95f, 0.95f, 0.9f};

} // namespace

void blit(Image& dst, const Image& src, int x, int y) {
    for (int sy = 0; sy < src.height; ++sy) {
        const int dy = y + sy;
        if (dy < 0 || dy >= dst.height)
            continue;
        for (int sx = 0; sx < src.width; ++sx) {
            const int dx = x + sx;
            if (dx >= 0 && dx < dst.width)
                dst.set(dx, dy, src.at(sx, sy));
        }
    }
}

void fillRect(Image& image, int x, int y, int w, int h, glm::u8vec4 color) {
    for (int py = std::max(0, y); py < std::min(image.height, y + h); ++py)
        for (int px = std::max(0, x); px < std::min(image.width, x + w); ++px)
            image.set(px, py, color);
}

Composite composePanels(const std::vector<Panel>& panels, const std::string& title, int columns,
                        int labelScale) {
    if (panels.empty())
        throw Error("composePanels(): no panels");
    const int cols = columns > 0 ? columns : int(panels.size());
    const int rows = (int(panels.size()) + cols - 1) / cols;
    const int pw = panels[0].image.width, ph = panels[0].image.height;
    const BitmapFont titleFont(labelScale), labelFont(labelScale),
        smallFont(std::max(1, labelScale / 2));
    const int titleH = title.empty() ? 0 : titleFont.height(title) + GAP;
    int labelH = 0;
    for (const Panel& p : panels)
        labelH = std::max(labelH, labelFont.height(p.label));
    labelH += GAP / 2;

    Composite c;
    // Wide enough for the title too: panels start at the left, the page extends to the right.
    const int width = std::max(GAP + cols * (pw + GAP), 2 * GAP + titleFont.width(title));
    c.image = Image(width, GAP + titleH + rows * (ph + labelH + GAP));
    fillRect(c.image, 0, 0, c.image.width, c.image.height, PAGE);
    if (!title.empty())
        titleFont.draw(c.image, GAP, GAP, title, INK);
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const int col = int(i) % cols, row = int(i) / cols;
        const int x = GAP + col * (pw + GAP);
        const int y = GAP + titleH + row * (ph + labelH + GAP);
        blit(c.image, panels[i].image, x, y);
        // A label wider than its panel is drawn at half the size.
        const BitmapFont& font = labelFont.width(panels[i].label) <= pw ? labelFont : smallFont;
        const int lw = font.width(panels[i].label);
        font.draw(c.image, x + std::max(0, (pw - lw) / 2), y + ph + GAP / 2, panels[i].label, INK);
        c.panels.push_back({x, y, panels[i].image.width, panels[i].image.height, panels[i].label});
    }
    return c;
}

} // namespace llum
