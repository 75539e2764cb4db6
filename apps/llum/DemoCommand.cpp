#include "Commands.h"

#include "llum/core/Error.h"
#include "llum/core/Image.h"
#include "llum/gl/GlRenderer.h"
#include "llum/io/Png.h"
#include "llum/scene/SceneLoader.h"
#include "llum/scene/SceneWriter.h"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace llum::cli {

void addDemoCommand(CLI::App& app, Action& run) {
    auto out = std::make_shared<std::string>("llum-demo");
    CLI::App* cmd = app.add_subcommand(
        "demo", "Render the built-in default scene (a teapot on a square under a close light) "
                "in the four shading modes and print the PNGs' paths");
    cmd->add_option("--out", *out, "folder for the PNGs (created if missing)")
        ->capture_default_str();
    cmd->callback([out, &run] {
        run = [out] {
            namespace fs = std::filesystem;
            std::error_code ec;
            fs::create_directories(*out, ec);
            if (ec)
                throw IoError("cannot create the folder " + *out + ": " + ec.message());
            Scene scene = defaultScene();
            GlRenderer renderer;
            renderer.upload(scene);
            for (Shading s : {Shading::None, Shading::Flat, Shading::Gouraud, Shading::Phong}) {
                scene.shading = s;
                renderer.draw(scene);
                const fs::path path =
                    fs::path(*out) / (std::string("default-") + toString(s) + ".png");
                writePng(renderer.readback(), path);
                std::printf("%s\n", path.string().c_str());
            }
            // Its scene beside the images: `llum explain default.json --pixel X,Y` (or the
            // name `default` itself) explains a pixel of them at the same coordinates.
            scene.shading = Shading::Phong;
            const fs::path file = fs::path(*out) / "default.json";
            writeScene(scene, file);
            std::printf("%s\n", file.string().c_str());
            return 0;
        };
    });
}

} // namespace llum::cli
