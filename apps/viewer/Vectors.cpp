#include "Vectors.h"

#include "ViewRenderer.h"
#include "llum/lab/CameraMoves.h"

#include "llum/core/Lighting.h"
#include "llum/core/Messages.h"

#include <imgui.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace llum::viewer {

namespace {

std::string vec(const glm::vec3& v) {
    char b[64];
    std::snprintf(b, sizeof b, "(%.2f, %.2f, %.2f)", v.x, v.y, v.z);
    return b;
}

} // namespace

void drawVectors(const InspectedPoint& p, const Scene& s, int width, int height, int views,
                 float length, Language language) {
    const VectorsLayout lay = layoutVectors(p, s, width, height, views, length);
    if (!lay.visible)
        return;
    const int w = std::max(1, width / std::max(1, views)), x0 = p.view * w;
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    dl->PushClipRect(ImVec2(float(x0), 0.0f), ImVec2(float(x0 + w), float(height)), false);
    auto colour = [](char c) {
        switch (c) {
        case 'N':
            return IM_COL32(255, 255, 255, 255);
        case 'L':
            return IM_COL32(255, 220, 40, 255);
        case 'R':
        case 'H':
            return IM_COL32(255, 60, 220, 255);
        default:
            return IM_COL32(60, 220, 255, 255);
        }
    };
    const lab::PointLighting c = lab::relight(p, s);
    // Every label of the view (the arrows' names, then each point's values) is placed at
    // once, inside the view and apart (placeLabels), then drawn.
    std::vector<std::string> texts;
    std::vector<ImU32> colours;
    std::vector<LabelBox> boxes;
    auto label = [&](glm::vec2 at, std::string text, ImU32 col) {
        const ImVec2 size = ImGui::CalcTextSize(text.c_str());
        boxes.push_back({at, glm::vec2(size.x, size.y)});
        texts.push_back(std::move(text));
        colours.push_back(col);
    };
    // First, so that it has the first place: per vertex, the colour at the pixel.
    const ImVec2 m(lay.pixel.x, lay.pixel.y);
    if (p.perVertex())
        label(glm::vec2(m.x + 10, m.y - 23),
              "    " + message("view.at-pixel", language, {toString(p.shading), vec(c.color)}),
              IM_COL32(255, 255, 255, 235));
    for (const VectorsLayout::Arrow& a : lay.arrows) {
        const ImU32 col = colour(a.name[0]);
        const glm::vec2 d = a.to - a.from;
        const float len = glm::length(d);
        if (a.endOn()) {
            // Seen end on: the symbol a blackboard uses, beside the point so as not to hide it.
            const ImVec2 o(a.from.x + 14.0f, a.from.y - 14.0f);
            dl->AddCircle(o, 6.0f, col, 16, 2.0f);
            if (a.facing > 0) {
                dl->AddCircleFilled(o, 2.0f, col);
            } else {
                dl->AddLine(ImVec2(o.x - 4, o.y - 4), ImVec2(o.x + 4, o.y + 4), col, 2.0f);
                dl->AddLine(ImVec2(o.x - 4, o.y + 4), ImVec2(o.x + 4, o.y - 4), col, 2.0f);
            }
            label(glm::vec2(o.x + 9, o.y - 7),
                  std::string(a.name) + " " +
                      messageText(a.facing > 0 ? "view.towards" : "view.away", language),
                  col);
            continue;
        }
        dl->AddLine(ImVec2(a.from.x, a.from.y), ImVec2(a.to.x, a.to.y), col, 2.0f);
        if (len > 1.0f) {
            const glm::vec2 u = d / len, n(-u.y, u.x);
            const glm::vec2 b = a.to - 8.0f * u;
            dl->AddTriangleFilled(ImVec2(a.to.x, a.to.y), ImVec2(b.x + 4 * n.x, b.y + 4 * n.y),
                                  ImVec2(b.x - 4 * n.x, b.y - 4 * n.y), col);
        }
        label(a.to + glm::vec2(3.0f, -6.0f), a.name, col);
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
        const lab::Projected q = lab::projectInView(s, p.points[k], x0, w, height);
        label(q.p + glm::vec2(10.0f, 8.0f), std::move(text), IM_COL32(255, 255, 255, 235));
    }
    // Below the corner's line and the view's own label (drawLabels), which are drawn too.
    const float top = float(LABEL_Y + 2 * LABEL_PAD + 2) + ImGui::GetTextLineHeight();
    const std::vector<LabelBox> wanted = boxes;
    boxes = placeLabels(wanted, glm::vec2(float(x0), top), glm::vec2(float(x0 + w), float(height)));
    const float legendY = top;
    if (std::any_of(boxes.begin(), boxes.end(), [](const LabelBox& b) { return !b.shown; }))
        // Some left out: placed again below a line that says so.
        boxes = placeLabels(wanted, glm::vec2(float(x0), top + ImGui::GetTextLineHeight() + 2.0f),
                            glm::vec2(float(x0 + w), float(height)));
    std::size_t leftOut = 0;
    for (std::size_t k = 0; k < texts.size(); ++k) {
        if (!boxes[k].shown) {
            ++leftOut;
            continue;
        }
        dl->AddText(ImVec2(boxes[k].min.x, boxes[k].min.y), colours[k], texts[k].c_str());
    }
    if (const std::string legend = vectorsLegend(leftOut, language); !legend.empty())
        dl->AddText(ImVec2(float(x0) + 4.0f, legendY), IM_COL32(255, 200, 120, 255),
                    legend.c_str());
    // The marker on the picked pixel, and per vertex the colour interpolated there, beside
    // its label (placed with the others).
    dl->AddCircle(m, 6.0f, IM_COL32(255, 255, 255, 255), 16, 2.0f);
    dl->AddCircle(m, 8.0f, IM_COL32(0, 0, 0, 255), 16, 1.0f);
    if (p.perVertex() && boxes[0].shown) {
        const glm::vec3 col = c.color;
        const glm::vec2 at = boxes[0].min;
        dl->AddRectFilled(ImVec2(at.x + 2, at.y + 1), ImVec2(at.x + 14, at.y + 13),
                          IM_COL32(int(col.r * 255), int(col.g * 255), int(col.b * 255), 255));
    }
    dl->PopClipRect();
}

} // namespace llum::viewer
