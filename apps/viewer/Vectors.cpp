#include "Vectors.h"

#include "llum/lab/VectorLabels.h"

#include <imgui.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <string>

namespace llum::viewer {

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
    const ImVec2 m(lay.pixel.x, lay.pixel.y);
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
            continue;
        }
        dl->AddLine(ImVec2(a.from.x, a.from.y), ImVec2(a.to.x, a.to.y), col, 2.0f);
        if (len > 1.0f) {
            const glm::vec2 u = d / len, n(-u.y, u.x);
            const glm::vec2 b = a.to - 8.0f * u;
            dl->AddTriangleFilled(ImVec2(a.to.x, a.to.y), ImVec2(b.x + 4 * n.x, b.y + 4 * n.y),
                                  ImVec2(b.x - 4 * n.x, b.y - 4 * n.y), col);
        }
    }
    // The labels, placed in the view by llum_lab.
    const lab::VectorLabels labels = lab::vectorLabels(
        p, s, lay, width, height, views, language,
        [](const std::string& text) {
            const ImVec2 size = ImGui::CalcTextSize(text.c_str());
            return glm::vec2(size.x, size.y);
        },
        ImGui::GetTextLineHeight());
    for (const lab::VectorLabel& l : labels.labels)
        if (l.box.shown)
            dl->AddText(ImVec2(l.box.min.x, l.box.min.y),
                        l.arrow ? colour(l.arrow) : IM_COL32(255, 255, 255, 235), l.text.c_str());
    if (!labels.legend.empty())
        dl->AddText(ImVec2(labels.legendAt.x, labels.legendAt.y), IM_COL32(255, 200, 120, 255),
                    labels.legend.c_str());
    // The marker on the picked pixel, and per vertex the colour interpolated there, beside
    // its label.
    dl->AddCircle(m, 6.0f, IM_COL32(255, 255, 255, 255), 16, 2.0f);
    dl->AddCircle(m, 8.0f, IM_COL32(0, 0, 0, 255), 16, 1.0f);
    if (labels.swatch) {
        const glm::vec3 col = labels.color;
        const glm::vec2 at = labels.labels[0].box.min;
        dl->AddRectFilled(ImVec2(at.x + 2, at.y + 1), ImVec2(at.x + 14, at.y + 13),
                          IM_COL32(int(col.r * 255), int(col.g * 255), int(col.b * 255), 255));
    }
    dl->PopClipRect();
}

} // namespace llum::viewer
