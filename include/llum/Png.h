#pragma once

// Image files (llum_io): the image in memory is core's Image.h.
#include "llum/Image.h"

#include <filesystem>

namespace llum {

/// Writes a PNG whole or not at all (temporary file, then rename). Throws IoError.
void writePng(const Image& image, const std::filesystem::path& path);

/// Reads a PNG (or any format stb_image reads) as RGBA8. Throws IoError.
Image readPng(const std::filesystem::path& path);

} // namespace llum
