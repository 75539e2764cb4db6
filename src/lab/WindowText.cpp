#include "llum/lab/WindowText.h"

#include "llum/core/Names.h"

#include <cstdio>
#include <system_error>

namespace llum::lab {

std::string shownName(Language language, std::string_view name) {
    const std::string id = "name." + std::string(name);
    return hasMessage(id) ? std::string(messageText(id, language)) : std::string(name);
}

std::string cornerText(const Session& s, float fps) {
    const std::string triangles = std::to_string(s.triangles());
    const std::string shading = shownName(s.language, toString(s.scene.shading));
    if (fps <= 0.0f)
        return message("view.corner", s.language, {triangles, shading});
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.1f", fps);
    return message("view.corner-fps", s.language, {rate, triangles, shading});
}

std::string panelTextTail(const Session& s, float fps) {
    std::string out;
    for (int v = 0; v < s.split.views() && s.split.views() > 1; ++v)
        out += "\n" + s.viewLabel(v);
    return out + "\n" + cornerText(s, fps) + "\n";
}

std::string benchmarkLine(const Session& s, int frames, int width, int height, double seconds,
                          double yoursSeconds) {
    char extra[96] = "";
    if (yoursSeconds > 0.0) // the student's view: drawn, read back, shown through a texture
        std::snprintf(extra, sizeof extra, ", yours %.2f ms of it", 1000.0 * yoursSeconds / frames);
    char line[512];
    std::snprintf(line, sizeof line,
                  "llum view: %d frames of %dx%d (%s, %zu triangles) in %.3f s: %.1f fps "
                  "(%.2f ms per frame%s)\n",
                  frames, width, height, toString(s.scene.shading), s.triangles(), seconds,
                  frames / seconds, 1000.0 * seconds / frames, extra);
    return line;
}

void FrameRate::count(double now) {
    ++frames;
    const double since = now - start;
    if (since >= 0.5) {
        fps = float(frames / since);
        frames = 0;
        start = now;
    }
}

std::string freeScreenshotName(const std::filesystem::path& dir) {
    for (int i = 1;; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "llum-view-%03d.png", i);
        std::error_code ec;
        if (!std::filesystem::exists(dir / name, ec))
            return (dir / name).string();
    }
}

} // namespace llum::lab
