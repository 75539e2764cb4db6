// Image bytes in, as `llum compare` reads them: an RGBA8 image of the size it says, or one
// llum::Error.
#include "FuzzUtil.h"

#include "llum/core/Error.h"
#include "llum/core/Image.h"
#include "llum/io/Png.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = llum::fuzz::writeInput(data, size, "in.png");
    try {
        const llum::Image img = llum::readPng(path);
        if (img.width <= 0 || img.height <= 0 ||
            img.pixels.size() != std::size_t(img.width) * std::size_t(img.height) * 4)
            std::abort();
    } catch (const llum::Error&) {
    }
    return 0;
}
