// SPEC §4 errors of the OpenGL driver itself: no EGL vendor, a context below OpenGL 3.3. They
// need a real Mesa install to be told apart, so they are of the GL tier.
#include "cli/CliRun.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace llum::test;
namespace fs = std::filesystem;

TEST(CliDriver, NoEglDriverIsOneClearLine) {
    // glvnd finds no EGL vendor library: no display can be opened.
    const fs::path dir = freshDir("no-egl");
    writeText(dir / "scene.json", VALID_SCENE);
    const RunResult r =
        runLlum({"render", (dir / "scene.json").string(), "-o", (dir / "out.png").string()},
                {"__EGL_VENDOR_LIBRARY_FILENAMES=" + (dir / "none.json").string()});
    expectError(r, 1, {"EGL"});
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(CliDriver, ADriverBelowOpenGL33IsOneClearLine) {
    const fs::path dir = freshDir("old-gl");
    writeText(dir / "scene.json", VALID_SCENE);
    const RunResult r =
        runLlum({"render", (dir / "scene.json").string(), "-o", (dir / "out.png").string()},
                {"MESA_GL_VERSION_OVERRIDE=3.0"});
    expectError(r, 1, {"OpenGL 3.3"});
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}
