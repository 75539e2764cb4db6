#include "Vectors.h"

#include "CameraController.h"
#include "ViewRenderer.h"

#include "llum/Lighting.h"

#include <imgui.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace llum::viewer {

std::optional<InspectedPoint> InspectedPoint::from(const PixelExplanation& e, const Scene& scene,
                                                   int view) {
    if (!e.hit || e.shading == Shading::None)
        return std::nullopt;
    const glm::mat4 toWorld = glm::inverse(scene.camera.view());
    const glm::mat3 toWorldDir(toWorld);
    InspectedPoint p;
    p.view = view;
    p.shading = e.shading;
    p.weights = e.perspectiveWeights;
    p.provoking = e.provoking;
    // The perspective-corrected weights interpolate world positions as they do SCO ones.
    p.pixel = e.perspectiveWeights.x * e.sca[0] + e.perspectiveWeights.y * e.sca[1] +
              e.perspectiveWeights.z * e.sca[2];
    auto add = [&](const LightingExplanation& l) {
        p.points.push_back(glm::vec3(toWorld * glm::vec4(l.position, 1.0f)));
        p.normals.push_back(glm::normalize(toWorldDir * l.normal));
        p.materials.push_back(l.material);
    };
    if (e.shading == Shading::Phong)
        add(e.fragment);
    else
        for (const LightingExplanation& l : e.vertexLighting)
            add(l);
    return p;
}

namespace {

struct Projected {
    glm::vec2 p;
    bool visible;
};

// The view's camera is the scene's; each view of a split has the same one, offset by x0.
Projected at(const Scene& s, const glm::vec3& world, int x0, int w, int h) {
    const glm::vec3 win = camera::project(s.camera, world, w, h);
    // glm::project divides by w whatever its sign: a point behind the eye would land mirrored.
    const bool front = s.camera.projection == Projection::Orthographic ||
                       (s.camera.view() * glm::vec4(world, 1.0f)).z < 0.0f;
    return {glm::vec2(win.x + float(x0), win.y), front};
}

struct Computed {
    std::vector<LightingExplanation> lighting; // one per point, with the lights now
    glm::vec3 color{0.0f};                     // at the pixel, clamped
};

Computed compute(const InspectedPoint& p, const Scene& s) {
    const glm::mat4 view = s.camera.view();
    const glm::mat3 dir(view);
    const std::vector<EyeLight> lights = eyeLights(s, view);
    Computed c;
    for (std::size_t k = 0; k < p.points.size(); ++k)
        c.lighting.push_back(explainLighting(glm::vec3(view * glm::vec4(p.points[k], 1.0f)),
                                             glm::normalize(dir * p.normals[k]), p.materials[k], s,
                                             lights));
    auto clamped = [&](std::size_t k) { return glm::clamp(c.lighting[k].total, 0.0f, 1.0f); };
    if (!p.perVertex())
        c.color = clamped(0);
    else if (p.shading == Shading::Flat)
        c.color = clamped(std::size_t(std::clamp(p.provoking, 0, 2)));
    else // gouraud: the vertex stage's clamped colours, interpolated
        c.color = p.weights.x * clamped(0) + p.weights.y * clamped(1) + p.weights.z * clamped(2);
    return c;
}

std::string vec(const glm::vec3& v) {
    char b[64];
    std::snprintf(b, sizeof b, "(%.2f, %.2f, %.2f)", v.x, v.y, v.z);
    return b;
}

} // namespace

VectorsLayout layoutVectors(const InspectedPoint& p, const Scene& s, int width, int height,
                            int views, float length) {
    VectorsLayout out;
    const int w = std::max(1, width / std::max(1, views)), x0 = p.view * w;
    const Projected pixel = at(s, p.pixel, x0, w, height);
    out.pixel = pixel.p;
    out.visible = pixel.visible;
    const glm::mat3 toWorld(glm::inverse(s.camera.view()));
    const Computed c = compute(p, s);
    // An arrow as long lying across the view (along the camera's right), for how foreshortened
    // each one is.
    const glm::vec3 across = toWorld * glm::vec3(1.0f, 0.0f, 0.0f);
    auto arrow = [&](const glm::vec3& from, const glm::vec3& eyeDir, const char* name) {
        const glm::vec3 d = glm::normalize(toWorld * eyeDir);
        const Projected a = at(s, from, x0, w, height), b = at(s, from + length * d, x0, w, height);
        if (!a.visible || !b.visible)
            return;
        VectorsLayout::Arrow r{a.p, b.p, {}};
        std::snprintf(r.name, sizeof r.name, "%s", name);
        const Projected side = at(s, from + length * across, x0, w, height);
        const float full = glm::length(side.p - a.p);
        r.onScreen = full > 0.0f ? glm::length(b.p - a.p) / full : 1.0f;
        r.facing = eyeDir.z >= 0.0f ? 1 : -1;
        out.arrows.push_back(r);
    };
    const bool blinn = s.specular == SpecularModel::Blinn;
    for (std::size_t k = 0; k < p.points.size(); ++k) {
        const LightingExplanation& l = c.lighting[k];
        arrow(p.points[k], l.normal, "N");
        arrow(p.points[k], l.view, "v");
        for (std::size_t i = 0; i < l.lights.size(); ++i) {
            const std::string n = std::to_string(i);
            arrow(p.points[k], l.lights[i].terms.L, ("L" + n).c_str());
            arrow(p.points[k], l.lights[i].terms.R, ((blinn ? "H" : "R") + n).c_str());
        }
    }
    return out;
}

std::vector<LabelBox> stackLabels(std::vector<LabelBox> boxes, float gap) {
    auto overlap = [gap](const LabelBox& a, const LabelBox& b) {
        return a.min.x < b.min.x + b.size.x + gap && b.min.x < a.min.x + a.size.x + gap &&
               a.min.y < b.min.y + b.size.y + gap && b.min.y < a.min.y + a.size.y + gap;
    };
    for (std::size_t i = 1; i < boxes.size(); ++i)
        for (bool moved = true; moved;) {
            moved = false;
            for (std::size_t j = 0; j < i; ++j)
                if (overlap(boxes[i], boxes[j])) {
                    boxes[i].min.y = boxes[j].min.y + boxes[j].size.y + gap;
                    moved = true;
                }
        }
    return boxes;
}

std::vector<LabelBox> placeLabels(std::vector<LabelBox> boxes, glm::vec2 viewMin, glm::vec2 viewMax,
                                  float gap) {
    auto inside = [&](LabelBox& b) {
        b.min = glm::max(viewMin, glm::min(b.min, viewMax - b.size));
    };
    for (LabelBox& b : boxes)
        inside(b);
    boxes = stackLabels(std::move(boxes), gap);
    auto overlap = [gap](const LabelBox& a, const LabelBox& b) {
        return a.min.x < b.min.x + b.size.x + gap && b.min.x < a.min.x + a.size.x + gap &&
               a.min.y < b.min.y + b.size.y + gap && b.min.y < a.min.y + a.size.y + gap;
    };
    // Clear of every box shown: those placed already, and those still to be placed that lie
    // inside the view (a box past the bottom is placed later, or left out).
    const auto fits = [&](std::size_t i) {
        for (std::size_t j = 0; j < boxes.size(); ++j)
            if (j != i && boxes[j].shown && boxes[j].min.y + boxes[j].size.y <= viewMax.y &&
                overlap(boxes[i], boxes[j]))
                return false;
        return true;
    };
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (boxes[i].min.y + boxes[i].size.y <= viewMax.y)
            continue;
        // Past the bottom: the free place nearest to where it was wanted (a 4 x 2 pixel grid
        // over the view); else at the bottom.
        const LabelBox wanted = boxes[i];
        bool placed = false;
        float best = 0.0f;
        glm::vec2 at = wanted.min;
        // The grid passes through the wanted place itself.
        const float x0 = viewMin.x + std::fmod(wanted.min.x - viewMin.x, 4.0f),
                    y0 = viewMin.y + std::fmod(wanted.min.y - viewMin.y, 2.0f);
        for (float x = x0; x + wanted.size.x <= viewMax.x; x += 4.0f)
            for (float y = y0; y + wanted.size.y <= viewMax.y; y += 2.0f) {
                boxes[i].min = {x, y};
                const glm::vec2 d = boxes[i].min - wanted.min;
                const float far = glm::dot(d, d);
                if ((!placed || far < best) && fits(i)) {
                    placed = true;
                    best = far;
                    at = boxes[i].min;
                }
            }
        boxes[i].min = at;
        if (!placed) { // no room: left out, not drawn over another
            boxes[i].min = wanted.min;
            boxes[i].shown = false;
        }
    }
    return boxes;
}

std::string vectorsLegend(std::size_t leftOut) {
    if (leftOut == 0)
        return {};
    return std::to_string(leftOut) + (leftOut == 1 ? " label" : " labels") +
           " left out (no room in this view)";
}

void drawVectors(const InspectedPoint& p, const Scene& s, int width, int height, int views,
                 float length) {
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
    const Computed c = compute(p, s);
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
              "    " + std::string(toString(p.shading)) + " at the pixel " + vec(c.color),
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
                  std::string(a.name) + (a.facing > 0 ? " (towards you)" : " (away from you)"),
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
        std::string text = p.perVertex() ? "vertex " + std::to_string(k) + "\n" : std::string();
        for (std::size_t i = 0; i < l.lights.size(); ++i) {
            const LightTerms& t = l.lights[i].terms;
            char b[160];
            std::snprintf(b, sizeof b, "L%zu: N.L %.3f  %s %.3f\n  diffuse %s\n  specular %s\n", i,
                          t.NdotL, dot, t.RdotV, vec(t.diffuse).c_str(), vec(t.specular).c_str());
            text += b;
        }
        text += "ambient " + vec(l.ambient) + "\nI " + vec(l.total);
        const Projected q = at(s, p.points[k], x0, w, height);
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
    if (const std::string legend = vectorsLegend(leftOut); !legend.empty())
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
