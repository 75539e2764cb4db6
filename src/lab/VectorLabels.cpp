#include "llum/lab/VectorLabels.h"

#include "llum/core/Lighting.h"
#include "llum/core/Names.h"
#include "llum/lab/SplitViews.h"

#include <algorithm>
#include <cstdio>

namespace llum::lab {

namespace {

std::string vec(const glm::vec3& v) {
    char b[64];
    std::snprintf(b, sizeof b, "(%.2f, %.2f, %.2f)", v.x, v.y, v.z);
    return b;
}

} // namespace

VectorLabels vectorLabels(const InspectedPoint& p, const Scene& s, const VectorsLayout& lay,
                          int width, int height, int views, Language language,
                          const std::function<glm::vec2(const std::string&)>& measure,
                          float lineHeight) {
    VectorLabels out;
    const int w = std::max(1, width / std::max(1, views)), x0 = p.view * w;
    const PointLighting c = relight(p, s);
    auto label = [&](glm::vec2 at, std::string text, char arrow) {
        const glm::vec2 size = measure(text);
        out.labels.push_back({std::move(text), arrow, {at, size}});
    };
    // First, so that it has the first place: per vertex, the colour at the pixel.
    if (p.perVertex()) {
        label(glm::vec2(lay.pixel.x + 10, lay.pixel.y - 23),
              "    " + message("view.at-pixel", language, {toString(p.shading), vec(c.color)}), 0);
        out.swatch = true;
        out.color = c.color;
    }
    for (const VectorsLayout::Arrow& a : lay.arrows) {
        if (a.endOn()) // beside the end-on symbol, which is beside the point
            label(glm::vec2(a.from.x + 14.0f + 9, a.from.y - 14.0f - 7),
                  std::string(a.name) + " " +
                      messageText(a.facing > 0 ? "view.towards" : "view.away", language),
                  a.name[0]);
        else
            label(a.to + glm::vec2(3.0f, -6.0f), a.name, a.name[0]);
    }
    // Each point's values: N.L and R.v (N.H) per light, then the terms.
    const char* dot = s.specular == SpecularModel::Blinn ? "N.H" : "R.v";
    for (std::size_t k = 0; k < p.points.size(); ++k) {
        const LightingExplanation& l = c.lighting[k];
        std::string text = p.perVertex()
                               ? message("view.vertex-n", language, {std::to_string(k)}) + "\n"
                               : std::string();
        for (std::size_t i = 0; i < l.lights.size(); ++i) {
            const LightTerms& t = l.lights[i].terms;
            char b[160];
            std::snprintf(b, sizeof b, "L%zu: N.L %.3f  %s %.3f\n  %s %s\n  %s %s\n", i, t.NdotL,
                          dot, t.RdotV, messageText("view.diffuse", language),
                          vec(t.diffuse).c_str(), messageText("lab.specular", language),
                          vec(t.specular).c_str());
            text += b;
        }
        text += std::string(messageText("view.ambient-term", language)) + " " + vec(l.ambient) +
                "\nI " + vec(l.total);
        const Projected q = projectInView(s, p.points[k], x0, w, height);
        label(q.p + glm::vec2(10.0f, 8.0f), std::move(text), 0);
    }
    // Below the corner's line and the view's own label, which are drawn too.
    const float top = float(LABEL_Y + 2 * LABEL_PAD + 2) + lineHeight;
    std::vector<LabelBox> wanted;
    for (const VectorLabel& v : out.labels)
        wanted.push_back(v.box);
    const glm::vec2 viewMax(float(x0 + w), float(height));
    std::vector<LabelBox> boxes = placeLabels(wanted, glm::vec2(float(x0), top), viewMax);
    if (std::any_of(boxes.begin(), boxes.end(), [](const LabelBox& b) { return !b.shown; }))
        // Some left out: placed again below a line that says so.
        boxes = placeLabels(wanted, glm::vec2(float(x0), top + lineHeight + 2.0f), viewMax);
    std::size_t leftOut = 0;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        out.labels[k].box = boxes[k];
        leftOut += !boxes[k].shown;
    }
    out.legend = vectorsLegend(leftOut, language);
    out.legendAt = glm::vec2(float(x0) + 4.0f, top);
    out.swatch = out.swatch && boxes[0].shown;
    return out;
}

} // namespace llum::lab
