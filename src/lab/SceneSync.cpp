#include "llum/lab/SceneSync.h"

#include "llum/lab/Controls.h"

#include "llum/core/Error.h"
#include "llum/scene/SceneLoader.h"
#include "llum/scene/SceneWriter.h"

#include <cstdio>

#include <utility>

namespace llum::lab {

void syncScene(Session& s, const std::function<void()>& uploadAll,
               const std::function<void(std::size_t)>& uploadObject) {
    const std::vector<std::size_t> changed = settleEdits(s); // throws before anything changes
    if (std::exchange(s.reuploadAll, false)) {
        uploadAll();
        return;
    }
    for (const std::size_t i : changed)
        uploadObject(i);
}

void openScene(Session& s, const std::filesystem::path& path) {
    s.setScene(loadInput(path), path);
    s.status = message("view.opened", s.language, {path.string()});
}

void saveScene(Session& s, const std::filesystem::path& path) {
    writeScene(s.scene, path);
    s.status = message("view.saved", s.language, {path.string()});
}

glm::ivec2 parseViewSize(const std::string& text) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
        w < 1 || h < 1 || w > 16384 || h > 16384)
        throw UsageError("--size: expected WxH with 1 <= W, H <= 16384, got \"" + text + "\"");
    return {w, h};
}

} // namespace llum::lab
