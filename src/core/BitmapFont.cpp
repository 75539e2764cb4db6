#include "llum/core/BitmapFont.h"

#include <algorithm>
#include <cmath>
#include <vector>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace llum {

namespace {

// stb_easy_font's vertex: x, y, z floats and four colour bytes.
struct FontVertex {
    float x, y, z;
    unsigned char rgba[4];
};

} // namespace

int BitmapFont::width(const std::string& text) const {
    std::string copy = text;
    return stb_easy_font_width(copy.data()) * scale_;
}

int BitmapFont::height(const std::string& text) const {
    std::string copy = text;
    return stb_easy_font_height(copy.data()) * scale_;
}

void BitmapFont::draw(Image& image, int x, int y, const std::string& text, glm::vec3 color) const {
    std::string copy = text;
    // About 270 bytes of quads per character (stb_easy_font's own estimate).
    std::vector<FontVertex> quads(copy.size() * 70 + 64);
    unsigned char white[4] = {255, 255, 255, 255};
    const int count = stb_easy_font_print(0.0f, 0.0f, copy.data(), white, quads.data(),
                                          int(quads.size() * sizeof(FontVertex)));
    const glm::u8vec4 c(std::lround(255.0f * std::clamp(color.r, 0.0f, 1.0f)),
                        std::lround(255.0f * std::clamp(color.g, 0.0f, 1.0f)),
                        std::lround(255.0f * std::clamp(color.b, 0.0f, 1.0f)), 255);
    for (int q = 0; q < count; ++q) {
        const FontVertex* v = &quads[std::size_t(q) * 4];
        const float x0 = std::min({v[0].x, v[1].x, v[2].x, v[3].x});
        const float x1 = std::max({v[0].x, v[1].x, v[2].x, v[3].x});
        const float y0 = std::min({v[0].y, v[1].y, v[2].y, v[3].y});
        const float y1 = std::max({v[0].y, v[1].y, v[2].y, v[3].y});
        const int px0 = std::max(0, x + int(x0) * scale_);
        const int px1 = std::min(image.width, x + int(x1) * scale_);
        const int py0 = std::max(0, y + int(y0) * scale_);
        const int py1 = std::min(image.height, y + int(y1) * scale_);
        for (int py = py0; py < py1; ++py)
            for (int px = px0; px < px1; ++px)
                image.set(px, py, c);
    }
}

} // namespace llum
