#include "llum/lecture/Gallery.h"

#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"
#include "llum/io/Png.h"
#include "llum/scene/SceneWriter.h"

#include <algorithm>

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
        "img{max-width:100%}.ca{color:#bbb;font-style:italic}a{color:#9cf}"
        ".answer{white-space:pre-wrap;font-family:sans-serif}</style>\n"
        "</head>\n<body>\n<h1>Classe 7: il·luminació en OpenGL 3.3, "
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
        // One picture per plot: its SVG where it has one, the PNG otherwise.
        for (const std::string& e : f.extras) {
            const std::string svg = fs::path(e).replace_extension(".svg").string();
            const bool hasSvg = std::find(f.extras.begin(), f.extras.end(), svg) != f.extras.end();
            if (e.ends_with(".svg") || (e.ends_with(".png") && !hasSvg))
                html += "<img src=\"" + e + "\" alt=\"" + escapeHtml(e) + "\">\n";
        }
        html += "<figcaption><p>" + escapeHtml(f.captionEn) + "</p><p class=\"ca\" lang=\"ca\">" +
                escapeHtml(f.captionCa) + "</p><p>Scenes:";
        for (const std::string& s : f.scenes)
            html += " <a href=\"" + s + "\">" + fs::path(s).stem().string() + "</a>";
        html += "</p></figcaption>\n</figure>\n";
    }
    if (!answers_.empty())
        html += "<h2 id=\"preguntes\">Conceptes i preguntes: the closing questions, "
                "measured</h2>\n<p>Each answer was measured by <code>llum experiment "
                "NAME</code> when the gallery was rendered.</p>\n";
    for (const Answer& a : answers_) {
        nlohmann::ordered_json j;
        j["question"] = a.question;
        j["answer"] = a.text;
        j["images"] = a.images;
        manifest["answers"].push_back(j);
        html += "<section class=\"answer-block\">\n<h3 lang=\"ca\">" + escapeHtml(a.question) +
                "</h3>\n<p class=\"answer\">" + escapeHtml(a.text) + "</p>\n";
        for (const std::string& im : a.images)
            html += "<img src=\"" + im + "\" alt=\"" + escapeHtml(im) + "\">\n";
        html += "</section>\n";
    }
    html += "</body>\n</html>\n";
    writeFileAtomically(folder_ / "figures.json", manifest.dump(2) + "\n");
    writeFileAtomically(folder_ / "index.html", html);
    return paths;
}

} // namespace llum::lecture
