#pragma once

#include <string_view>
#include <vector>

namespace llum::shaders {

struct ShaderFile {
    std::string_view name;
    std::string_view source;
};

/// Every file of shaders/, embedded at build time.
const std::vector<ShaderFile>& all();

/// The source of the file `name` (e.g. "llum.vert") of shaders/. Throws GlError if llum was
/// built without it.
std::string_view file(std::string_view name);

} // namespace llum::shaders
