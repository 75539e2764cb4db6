#include "llum/lab/WindowText.h"

#include "llum/core/Names.h"
#include "llum/core/Primitives.h"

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

std::vector<std::pair<std::string, std::string>> keyHelp(Language l) {
    static const char* KEYS[][2] = {
        {"key.left-drag", "key.left-drag.does"},
        {"key.middle-drag", "key.middle-drag.does"},
        {"key.wheel", "key.wheel.does"},
        {"key.click", "key.click.does"},
        {"1 2 3 4", "key.shading.does"},
        {"R", "key.reset.does"},
        {"F", "key.frame.does"},
        {"O", "key.projection.does"},
        {"S", "key.split.does"},
        {"D", "key.heat.does"},
        {"W", "key.wireframe.does"},
        {"N", "key.normals.does"},
        {"L", "key.markers.does"},
        {"P", "key.screenshot.does"},
        {"H", "key.help.does"},
        {"Esc", "key.quit.does"},
    };
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& k : KEYS)
        out.emplace_back(hasMessage(k[0]) ? messageText(k[0], l) : k[0], messageText(k[1], l));
    return out;
}

std::string lightTitle(std::size_t index, const Light& light, Language l) {
    return message("lab.light", l, {std::to_string(index)}) +
           (light.directional ? std::string(" (") + messageText("lab.directional", l) + ")" : "") +
           " [" + shownName(l, format(light.space)) + "]";
}

std::vector<std::string> objectNames(const Scene& scene) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const ObjectSpec& s = scene.objects[i].spec;
        names.push_back(std::to_string(i) + ": " +
                        (s.primitive ? std::string(primitiveInfo(*s.primitive).name)
                                     : s.mesh.filename().string()));
    }
    return names;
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
