#include "llum/core/BitmapFont.h"

#include <algorithm>
#include <cmath>
#include <string>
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

// stb_easy_font draws ASCII and indexes its table with any byte: the Latin-1 letters of the
// catalogue's Catalan and Spanish (UTF-8, two bytes) are drawn as their base letter, the
// middle dot of "l·l" as '.', anything else outside ASCII as '?'.
std::string ascii(const std::string& text) {
    // U+00C0 .. U+00FF, by the code point's low six bits plus 0xC0.
    static const char LATIN1[] = "AAAAAAACEEEEIIIIDNOOOOOxOUUUUYTs"
                                 "aaaaaaaceeeeiiiidnooooo/ouuuuyty";
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            out += char(c);
            continue;
        }
        const unsigned char next =
            i + 1 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0;
        if ((c == 0xC2 || c == 0xC3) && (next & 0xC0) == 0x80) {
            const int code = ((c & 0x1F) << 6) | (next & 0x3F);
            ++i;
            out += code >= 0xC0   ? LATIN1[code - 0xC0]
                   : code == 0xB7 ? '.'
                   : code == 0xBF ? '?'
                   : code == 0xA1 ? '!'
                                  : '?';
            continue;
        }
        while (i + 1 < text.size() && (static_cast<unsigned char>(text[i + 1]) & 0xC0) == 0x80)
            ++i; // the rest of a longer sequence
        out += '?';
    }
    return out;
}

} // namespace

int BitmapFont::width(const std::string& text) const {
    std::string copy = ascii(text);
    return stb_easy_font_width(copy.data()) * scale_;
}

int BitmapFont::height(const std::string& text) const {
    std::string copy = ascii(text);
    return stb_easy_font_height(copy.data()) * scale_;
}

void BitmapFont::draw(Image& image, int x, int y, const std::string& text, glm::vec3 color) const {
    std::string copy = ascii(text);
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
