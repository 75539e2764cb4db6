#include "llum/io/Png.h"
#include "llum/core/Error.h"
#include "llum/core/Image.h"
#include "llum/core/Scene.h"
#include "llum/io/AtomicFile.h"

// stb_image and stb_image_write are compiled here, from Debian's headers, with every function
// static to this file. Debian's libstb exports them, but so does libdraco (which Assimp loads)
// with an older copy of its own, and which of the two a call reaches depended on the order the
// libraries were loaded in: PngReadFuzz crashed in libdraco's PNM reader. Only the formats llum
// writes are read (PNG, JPEG): the other readers are not compiled in.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb_image.h>
#include <stb_image_write.h>
#pragma GCC diagnostic pop

#include <cassert>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <string_view>

namespace llum {

namespace {

constexpr int JPEG_QUALITY = 95;

bool isPngOrJpeg(const std::string& bytes) {
    static constexpr char PNG_SIGNATURE[] = "\x89PNG\r\n\x1a\n";
    static constexpr char JPEG_START[] = "\xff\xd8\xff"; // SOI, then a marker
    return bytes.starts_with(std::string_view(PNG_SIGNATURE, 8)) ||
           bytes.starts_with(std::string_view(JPEG_START, 3));
}

} // namespace

void writePng(const Image& image, const std::filesystem::path& path) {
    assert(image.width > 0 && image.height > 0 &&
           image.pixels.size() == std::size_t(image.width) * image.height * 4 &&
           "writePng(): the image's size and pixels disagree");
    // stb tries all five PNG filters on every row by default; the "up" filter alone encodes
    // llum's renders a third faster and about as small.
    stbi_write_force_png_filter = 2;
    std::string encoded;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
    };
    if (!stbi_write_png_to_func(append, &encoded, image.width, image.height, 4, image.pixels.data(),
                                image.width * 4))
        throw IoError(path.string() + ": cannot encode the PNG (" + std::to_string(image.width) +
                      "x" + std::to_string(image.height) + ")");
    writeFileAtomically(path, encoded);
}

ImageFormat imageFormatOf(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".png")
        return ImageFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg")
        return ImageFormat::Jpeg;
    throw UsageError(path.string() + ": an image is written as .png, .jpg or .jpeg, not \"" +
                     path.extension().string() + "\"");
}

void writeImage(const Image& image, const std::filesystem::path& path) {
    if (imageFormatOf(path) == ImageFormat::Png) {
        writePng(image, path);
        return;
    }
    assert(image.width > 0 && image.height > 0 &&
           image.pixels.size() == std::size_t(image.width) * image.height * 4 &&
           "writeImage(): the image's size and pixels disagree");
    std::string encoded;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
    };
    // JPEG has no alpha: stb drops the fourth channel of each pixel.
    if (!stbi_write_jpg_to_func(append, &encoded, image.width, image.height, 4, image.pixels.data(),
                                JPEG_QUALITY))
        throw IoError(path.string() + ": cannot encode the JPEG (" + std::to_string(image.width) +
                      "x" + std::to_string(image.height) + ")");
    writeFileAtomically(path, encoded);
}

Image readPng(const std::filesystem::path& path) {
    // Read the bytes ourselves so that a missing file says why (strerror), not just "can't fopen".
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError(path.string() + ": cannot open: " + std::strerror(errno));
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (in.bad())
        throw IoError(path.string() + ": cannot read: " + std::strerror(errno));
    if (bytes.size() > std::size_t(INT_MAX))
        throw IoError(path.string() + ": cannot read image: the file is too large");

    if (!isPngOrJpeg(bytes))
        throw IoError(path.string() + ": cannot read image: it is neither a PNG nor a JPEG file");
    int w = 0, h = 0, channels = 0;
    // The header's size first: a few bytes may claim a 16M x 16M image.
    if (stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                              static_cast<int>(bytes.size()), &w, &h, &channels) &&
        static_cast<long long>(w) * h > MAX_IMAGE_PIXELS)
        throw IoError(path.string() + ": cannot read image: " + std::to_string(w) + "x" +
                      std::to_string(h) + " is more than llum reads (" +
                      std::to_string(MAX_IMAGE_PIXELS) + " pixels)");
    std::unique_ptr<stbi_uc, void (*)(void*)> data(
        stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                              static_cast<int>(bytes.size()), &w, &h, &channels, 4),
        stbi_image_free);
    if (!data) {
        const char* reason = stbi_failure_reason();
        throw IoError(path.string() +
                      ": cannot read image: " + (reason ? reason : "unknown error"));
    }
    // A decoder that says 0x0 (stb's PNM reader did, on "P6G...": PngReadFuzz) leaves no
    // pixels to compare and nothing to copy.
    if (w <= 0 || h <= 0)
        throw IoError(path.string() + ": cannot read image: it has no pixels (" +
                      std::to_string(w) + "x" + std::to_string(h) + ")");
    Image image(w, h);
    std::memcpy(image.pixels.data(), data.get(), image.pixels.size());
    return image;
}

} // namespace llum
