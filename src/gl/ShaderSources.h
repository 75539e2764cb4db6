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

} // namespace llum::shaders
