#include "llum/core/Image.h"

#include <cassert>

namespace llum {

glm::u8vec4 Image::at(int x, int y) const {
    assert(x >= 0 && x < width && y >= 0 && y < height && "Image::at(): pixel out of range");
    const std::uint8_t* p = &pixels[(std::size_t(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
}

void Image::set(int x, int y, glm::u8vec4 c) {
    assert(x >= 0 && x < width && y >= 0 && y < height && "Image::set(): pixel out of range");
    std::uint8_t* p = &pixels[(std::size_t(y) * width + x) * 4];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = c.a;
}

} // namespace llum
