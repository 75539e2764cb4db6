#pragma once

#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace llum {

/// An RGBA8 image; row 0 is the top, as in the PNG.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; ///< width * height * 4

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * h * 4, 0) {}

    glm::u8vec4 at(int x, int y) const;
    void set(int x, int y, glm::u8vec4 c);
};

} // namespace llum
