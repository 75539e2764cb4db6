#pragma once

#include "llum/core/Composite.h"
#include "llum/lecture/Figures.h"

#include "llum/core/Scene.h"
#include "llum/gl/GlRenderer.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace llum::lecture {

/// One figure of the gallery: a PNG, the scene files that made its panels, captions.
struct Figure {
    std::string name;    ///< file stem: NAME.png
    std::string lecture; ///< the lecture's slide title it illustrates
    std::string captionEn, captionCa;
    Composite composite;
    std::vector<std::string> scenes; ///< scene files, relative to the gallery folder
    std::vector<std::string> extras; ///< other files (plots, animation), relative
    nlohmann::ordered_json data;     ///< measured figures shown in the caption
};

/// One of the lecture's closing questions answered by measuring (`llum experiment`): shown in
/// index.html after the figures.
struct Answer {
    std::string question;            ///< the lecture's question, in Catalan
    std::string text;                ///< the answer: what was measured and what it means
    std::vector<std::string> images; ///< its figures, relative to the gallery folder
};

/// A folder of figures rendered headless: each render's scene is written beside it as
/// scenes/NAME.json, each figure as NAME.png, and at the end figures.json (the manifest:
/// sizes, panel rectangles, scene files, measurements) and index.html.
class Gallery {
  public:
    Gallery(std::filesystem::path folder, int panelSize);

    int panelSize() const { return size_; }
    /// The bitmap font's scale for labels (labelScaleFor).
    int labelScale() const { return labelScaleFor(size_); }
    const std::filesystem::path& folder() const { return folder_; }
    GlRenderer& renderer() { return renderer_; }

    /// Renders `scene`, writes it as scenes/`sceneName`.json and remembers it for the next
    /// figure added.
    Image render(const Scene& scene, const std::string& sceneName);

    /// Writes the figure's PNG and records it with the scenes rendered since the last one.
    void add(Figure figure);

    /// Records an answer for index.html (and figures.json).
    void add(Answer answer) { answers_.push_back(std::move(answer)); }

    /// Writes figures.json and index.html; returns the figures' paths.
    std::vector<std::filesystem::path> finish();

  private:
    std::filesystem::path folder_;
    int size_;
    GlRenderer renderer_;
    std::vector<std::string> pendingScenes_;
    std::vector<Figure> figures_;
    std::vector<Answer> answers_;
};

} // namespace llum::lecture
