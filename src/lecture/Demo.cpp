#include "llum/lecture/Demo.h"

#include "llum/core/Error.h"
#include "llum/gl/GlRenderer.h"
#include "llum/io/Png.h"
#include "llum/scene/SceneLoader.h"
#include "llum/scene/SceneWriter.h"

#include <string>

namespace llum::lecture {

namespace fs = std::filesystem;

void writeDemo(const fs::path& folder, const std::function<void(const fs::path&)>& wrote) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        throw IoError("cannot create the folder " + folder.string() + ": " + ec.message());
    Scene scene = defaultScene();
    GlRenderer renderer;
    renderer.upload(scene);
    for (Shading s : {Shading::None, Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        scene.shading = s;
        renderer.draw(scene);
        const fs::path png = folder / (std::string("default-") + toString(s) + ".png");
        writePng(renderer.readback(), png);
        wrote(png);
    }
    scene.shading = Shading::Phong;
    writeScene(scene, folder / "default.json");
    wrote(folder / "default.json");
}

} // namespace llum::lecture
