#include "InPageCheck.h"

#include "WebGl.h"

#include "llum/check/Check.h"
#include "llum/core/Error.h"

#include <emscripten/html5.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace llum::web {

namespace {

namespace fs = std::filesystem;

// The pair and the exercise as files of the module's memory file system: checkShaders and
// readExerciseFile read files, as the command line gives them.
const fs::path DIR = "/check";

void writeFile(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out)
        throw IoError("cannot write " + path.string() + " in the page's memory");
}

int checkContext() {
    static int context = 0;
    if (context > 0 && emscripten_is_webgl_context_lost(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(context))) {
        emscripten_webgl_destroy_context(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(context));
        context = 0;
    }
    if (context == 0)
        context = makeWebGl2Context("#check-canvas");
    emscripten_webgl_make_context_current(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE(context));
    return context;
}

} // namespace

std::string checkPair(const std::string& vertex, const std::string& fragment,
                      const std::string& exerciseJson) {
    try {
        fs::create_directories(DIR);
        const fs::path v = DIR / "student.vert", f = DIR / "student.frag",
                       e = DIR / "exercise.json";
        writeFile(v, vertex);
        writeFile(f, fragment);
        check::CheckOptions options;
        if (!exerciseJson.empty()) {
            writeFile(e, exerciseJson);
            options.exercise = check::readExerciseFile(e);
        }
        checkContext();
        return check::formatJson(check::checkShaders(v, f, options));
    } catch (const std::exception& x) {
        return nlohmann::json{{"error", x.what()}}.dump();
    }
}

} // namespace llum::web
