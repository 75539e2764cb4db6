#include "llum/lab/InspectedPoint.h"

#include "llum/lab/CameraMoves.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace llum::lab {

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

// The view's camera is the scene's; each view of a split has the same one, offset by x0.
Projected projectInView(const Scene& s, const glm::vec3& world, int x0, int w, int h) {
    const glm::vec3 win = camera::project(s.camera, world, w, h);
    // glm::project divides by w whatever its sign: a point behind the eye would land mirrored.
    const bool front = s.camera.projection == Projection::Orthographic ||
                       (s.camera.view() * glm::vec4(world, 1.0f)).z < 0.0f;
    return {glm::vec2(win.x + float(x0), win.y), front};
}

PointLighting relight(const InspectedPoint& p, const Scene& s) {
    const glm::mat4 view = s.camera.view();
    const glm::mat3 dir(view);
    const std::vector<EyeLight> lights = eyeLights(s, view);
    PointLighting c;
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

VectorsLayout layoutVectors(const InspectedPoint& p, const Scene& s, int width, int height,
                            int views, float length) {
    VectorsLayout out;
    const int w = std::max(1, width / std::max(1, views)), x0 = p.view * w;
    const Projected pixel = projectInView(s, p.pixel, x0, w, height);
    out.pixel = pixel.p;
    out.visible = pixel.visible;
    const glm::mat3 toWorld(glm::inverse(s.camera.view()));
    const PointLighting c = relight(p, s);
    // An arrow as long lying across the view (along the camera's right), for how foreshortened
    // each one is.
    const glm::vec3 across = toWorld * glm::vec3(1.0f, 0.0f, 0.0f);
    auto arrow = [&](const glm::vec3& from, const glm::vec3& eyeDir, const char* name) {
        const glm::vec3 d = glm::normalize(toWorld * eyeDir);
        const Projected a = projectInView(s, from, x0, w, height),
                        b = projectInView(s, from + length * d, x0, w, height);
        if (!a.visible || !b.visible)
            return;
        VectorsLayout::Arrow r{a.p, b.p, {}};
        std::snprintf(r.name, sizeof r.name, "%s", name);
        const Projected side = projectInView(s, from + length * across, x0, w, height);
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

std::string vectorsLegend(std::size_t leftOut, Language language) {
    if (leftOut == 0)
        return {};
    return leftOut == 1 ? message("label.left-out-1", language)
                        : message("label.left-out", language, {std::to_string(leftOut)});
}

} // namespace llum::lab
