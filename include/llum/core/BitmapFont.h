#pragma once

#include "llum/core/Image.h"

#include <glm/vec3.hpp>

#include <string>

namespace llum {

/// Labels drawn into images with stb_easy_font (Debian's libstb: a small vector font of
/// axis-aligned quads, rasterised here at an integer scale). ASCII, Latin-1 letters as their base
/// letter (è: e).
class BitmapFont {
  public:
    explicit BitmapFont(int scale = 2) : scale_(scale) {}

    /// Size in pixels of `text` drawn at this scale (one line per '\n').
    int width(const std::string& text) const;
    int height(const std::string& text) const;

    /// Draws `text` with its top-left corner at (x, y); clipped to the image.
    void draw(Image& image, int x, int y, const std::string& text, glm::vec3 color) const;

  private:
    int scale_;
};

} // namespace llum
