#include "llum/lecture/Gallery.h"

#include "llum/AtomicFile.h"
#include "llum/Error.h"
#include "llum/Png.h"
#include "llum/SceneWriter.h"

namespace llum::lecture {

namespace fs = std::filesystem;

namespace {

std::string escapeHtml(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else
            out += c;
    }
    return out;
}

} // namespace

Gallery::Gallery(fs::path folder, int panelSize) : folder_(std::move(folder)), size_(panelSize) {
    std::error_code ec;
    fs::create_directories(folder_ / "scenes", ec);
    if (ec)
        throw IoError("cannot create the folder " + (folder_ / "scenes").string() + ": " +
                      ec.message());
}

Image Gallery::render(const Scene& scene, const std::string& sceneName) {
    const std::string rel = "scenes/" + sceneName + ".json";
    writeScene(scene, folder_ / rel);
    pendingScenes_.push_back(rel);
    return renderer_.render(scene);
}

void Gallery::add(Figure figure) {
    writePng(figure.composite.image, folder_ / (figure.name + ".png"));
    figure.scenes.insert(figure.scenes.end(), pendingScenes_.begin(), pendingScenes_.end());
    pendingScenes_.clear();
    figures_.push_back(std::move(figure));
}

std::vector<fs::path> Gallery::finish() {
    nlohmann::ordered_json manifest;
    manifest["device"] = renderer_.deviceName();
    manifest["panel_size"] = size_;
    std::string html =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\">\n"
        "<title>llum: the lecture's figures</title>\n<style>body{font-family:sans-serif;"
        "background:#222;color:#eee;max-width:1400px;margin:auto}figure{margin:2em 0}"
        "img{max-width:100%}.ca{color:#bbb;font-style:italic}a{color:#9cf}</style>\n"
        "</head>\n<body>\n<h1>Classe 7: il&middot;luminaci&oacute; en OpenGL 3.3, "
        "reproduced by llum</h1>\n<p>Every figure was rendered headless by <code>llum "
        "figures</code>; each links the scene files that made it (<code>llum render "
        "SCENE.json -o out.png</code> renders one again).</p>\n";
    std::vector<fs::path> paths;
    for (const Figure& f : figures_) {
        nlohmann::ordered_json j;
        j["name"] = f.name;
        j["file"] = f.name + ".png";
        j["width"] = f.composite.image.width;
        j["height"] = f.composite.image.height;
        j["lecture"] = f.lecture;
        j["caption_en"] = f.captionEn;
        j["caption_ca"] = f.captionCa;
        j["panels"] = nlohmann::ordered_json::array();
        for (const PanelRect& p : f.composite.panels)
            j["panels"].push_back({{"label", p.label},
                                   {"x", p.x},
                                   {"y", p.y},
                                   {"width", p.width},
                                   {"height", p.height}});
        j["scenes"] = f.scenes;
        j["extras"] = f.extras;
        if (!f.data.is_null())
            j["data"] = f.data;
        manifest["figures"].push_back(j);
        paths.push_back(folder_ / (f.name + ".png"));

        html += "<figure id=\"" + f.name + "\">\n<h2>" + escapeHtml(f.lecture) + "</h2>\n";
        html += "<img src=\"" + f.name + ".png\" width=\"" +
                std::to_string(f.composite.image.width) + "\" height=\"" +
                std::to_string(f.composite.image.height) + "\" alt=\"" + escapeHtml(f.name) +
                "\">\n";
        for (const std::string& e : f.extras)
            if (e.ends_with(".svg") || e.ends_with(".png"))
                html += "<img src=\"" + e + "\" alt=\"" + escapeHtml(e) + "\">\n";
        html += "<figcaption><p>" + escapeHtml(f.captionEn) + "</p><p class=\"ca\" lang=\"ca\">" +
                escapeHtml(f.captionCa) + "</p><p>Scenes:";
        for (const std::string& s : f.scenes)
            html += " <a href=\"" + s + "\">" + fs::path(s).stem().string() + "</a>";
        html += "</p></figcaption>\n</figure>\n";
    }
    html += "</body>\n</html>\n";
    writeFileAtomically(folder_ / "figures.json", manifest.dump(2) + "\n");
    writeFileAtomically(folder_ / "index.html", html);
    return paths;
}

} // namespace llum::lecture
