#pragma once

// Image files (llum_io): the image in memory is core's Image.h.
#include "llum/core/Image.h"

#include <filesystem>

namespace llum {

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

/// Reads a PNG or a JPEG (what llum writes) as RGBA8. Throws IoError naming the file for any
/// other content, whatever its extension says.
Image readPng(const std::filesystem::path& path);

} // namespace llum
