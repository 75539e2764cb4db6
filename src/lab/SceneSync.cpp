#include "llum/lab/SceneSync.h"

#include "llum/core/Error.h"
#include "llum/scene/SceneLoader.h"
#include "llum/scene/SceneWriter.h"

#include <cstdio>

#include <utility>

namespace llum::lab {

void syncScene(Session& s, const std::function<void()>& uploadAll,
               const std::function<void(std::size_t)>& uploadObject) {
    if (s.reuploadAll) {
        uploadAll();
        s.reuploadAll = false;
        s.dirty.assign(s.scene.objects.size(), 0);
        return;
    }
    for (std::size_t i = 0; i < s.dirty.size() && i < s.scene.objects.size(); ++i) {
        const std::uint8_t d = std::exchange(s.dirty[i], 0);
        if (d == 0)
            continue;
        Object& o = s.scene.objects[i];
        if (d & Session::REBUILD) {
            Object rebuilt;
            rebuilt.spec = o.spec;
            rebuilt.transform = o.transform;
            buildObject(rebuilt); // throws before anything is replaced
            o.mesh = std::move(rebuilt.mesh);
        } else if (o.spec.material) {
            o.mesh.setMaterial(*o.spec.material);
        }
        uploadObject(i);
    }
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
