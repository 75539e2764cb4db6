#include "llum/gl/ShaderSources.h"

#include "llum/core/Error.h"

#include <string>

namespace llum::shaders {

std::string_view file(std::string_view name) {
    for (const ShaderFile& f : all())
        if (f.name == name)
            return f.source;
    throw GlError("llum was built without the shader " + std::string(name));
}

} // namespace llum::shaders
