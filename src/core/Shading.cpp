// The shading modes' names (core); reading, building and framing scenes is llum_scene's
// (src/scene/SceneLoader.cpp).
#include "llum/Scene.h"

#include "llum/Error.h"

namespace llum {

const char* toString(Shading s) {
    switch (s) {
    case Shading::None:
        return "none";
    case Shading::Flat:
        return "flat";
    case Shading::Gouraud:
        return "gouraud";
    case Shading::Phong:
        return "phong";
    }
    return "?";
}

Shading parseShading(const std::string& s) {
    for (Shading m : {Shading::None, Shading::Flat, Shading::Gouraud, Shading::Phong})
        if (s == toString(m))
            return m;
    throw UsageError("unknown shading mode \"" + s + "\" (valid: none, flat, gouraud, phong)");
}

} // namespace llum
