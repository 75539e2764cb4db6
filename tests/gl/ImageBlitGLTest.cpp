// gl::ImageBlit: a CPU image shown in a framebuffer pixel for pixel, flipped (its row 0 is its
// top), at the place asked, through one texture rewritten in place or remade for a new size.
#include "gl/GlTestUtil.h"

#include "llum/gl/ImageBlit.h"
#include "llum/gl/RenderTarget.h"

#include <gtest/gtest.h>

#include <cstdint>

using namespace llum;

namespace {

// A w x h image whose every pixel's colour says where it is (x, y) and which image it is.
Image pattern(int w, int h, std::uint8_t tag) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = &img.pixels[(std::size_t(y) * w + x) * 4];
            p[0] = std::uint8_t(40 * x + 10);
            p[1] = std::uint8_t(60 * y + 20);
            p[2] = tag;
            p[3] = 255;
        }
    return img;
}

// The target's pixel (x, y), y from the top as readback gives it.
std::uint32_t at(const Image& img, int x, int y) {
    const std::uint8_t* p = &img.pixels[(std::size_t(y) * img.width + x) * 4];
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16;
}

// Checks that `img` lies in `shown` with its top-left pixel at (left, top) (y down), and that
// the pixels around it are the clear colour (black).
void expectShownAt(const Image& shown, const Image& img, int left, int top) {
    for (int y = 0; y < shown.height; ++y)
        for (int x = 0; x < shown.width; ++x) {
            const bool inside =
                x >= left && x < left + img.width && y >= top && y < top + img.height;
            const std::uint32_t want = inside ? at(img, x - left, y - top) : 0u;
            EXPECT_EQ(at(shown, x, y), want) << "at " << x << "," << y;
        }
}

void clear(const gl::RenderTarget& t) {
    t.bind();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
}

} // namespace

TEST(ImageBlit, AnImageIsShownFlippedWhereAsked) {
    test::renderer(); // a current context
    const gl::RenderTarget target(8, 6, 1);
    gl::ImageBlit blit;
    clear(target);
    const Image a = pattern(3, 2, 7);
    // (2, 1) from the framebuffer's bottom: rows 1..2 from the bottom are rows 3..4 from the top.
    blit.show(a, target.framebuffer(), 2, 1);
    GLint bound = -1;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
    EXPECT_EQ(bound, 0);
    expectShownAt(target.readback(), a, 2, 3);
    // The same size again (the texture rewritten in place), elsewhere.
    clear(target);
    const Image b = pattern(3, 2, 99);
    blit.show(b, target.framebuffer(), 0, 4);
    expectShownAt(target.readback(), b, 0, 0);
    // Another size (the texture made again).
    clear(target);
    const Image c = pattern(5, 4, 200);
    blit.show(c, target.framebuffer(), 3, 0);
    expectShownAt(target.readback(), c, 3, 2);
}
