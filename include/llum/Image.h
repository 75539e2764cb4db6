#pragma once

#include <glm/vec4.hpp>

#include <cstdint>
#include <filesystem>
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

/// Writes a PNG whole or not at all (temporary file, then rename). Throws IoError.
void writePng(const Image& image, const std::filesystem::path& path);

/// The image formats an output's extension names (SPEC §4).
enum class ImageFormat { Png, Jpeg };

/// `.png`, `.jpg` or `.jpeg` (any case); throws UsageError naming the path for any other
/// extension, so that a command can refuse it before it does any work.
ImageFormat imageFormatOf(const std::filesystem::path& path);

/// Writes the image in the format its extension names (PNG; JPEG at quality 95, no alpha),
/// whole or not at all. Throws UsageError for another extension, IoError.
void writeImage(const Image& image, const std::filesystem::path& path);

/// Reads a PNG (or any format stb_image reads) as RGBA8. Throws IoError.
Image readPng(const std::filesystem::path& path);

} // namespace llum
