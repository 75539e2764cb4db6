// Lab's views (Lab.h): the split view's settings and labels, and what a click on the picture
// explains: `llum explain`'s text and the vectors the viewer draws at the point.

#include "Lab.h"

#include "llum/Explain.h"
#include "llum/Names.h"
#include "llum/lab/SplitViews.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <limits>

namespace llum::web {

namespace {

// The viewer's arrows (apps/viewer/Viewer.cpp's VECTOR_LENGTH times sceneScale, llum/Scene.h):
// 5 x 1.5% of the diagonal of every object's bounding box, in world units.
float vectorLength(const Scene& scene) {
    return 5.0f * sceneScale(scene);
}

} // namespace

std::string Lab::setSplit(bool on, const std::string& left, const std::string& right, bool heat) {
    try {
        const Shading l = parseShading(left), r = parseShading(right);
        split_.enabled = on;
        split_.left = l;
        split_.right = r;
        split_.heatMap = heat;
        return {};
    } catch (const std::exception& e) {
        return e.what();
    }
}

std::string Lab::viewLabels() const {
    return lab::viewLabels(split_, scene_);
}

Scene Lab::viewScene(int view) const {
    Scene s = scene_;
    if (view < 2)
        s.shading = split_.shading(view, s.shading);
    return s;
}

std::string Lab::explain(int x, int y) const {
    try {
        const int view = split_.viewAt(x, scene_.image.width);
        if (!split_.enabled)
            return explanationText(explainPixel(scene_, x, y, pageOptions()), scene_);
        if (view < 2) {
            const Scene s = viewScene(view);
            return "view " + std::to_string(view) + ", pixel (" + std::to_string(x) + ", " +
                   std::to_string(y) + "):\n" +
                   explanationText(explainPixel(s, x, y, pageOptions()), s);
        }
        const int w = scene_.image.width;
        if (x < 0 || y < 0 || x >= w || y >= image_.height)
            return "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                   ") is outside the image";
        const glm::u8vec4 a = image_.at(x, y), b = image_.at(x + w, y);
        int d = 0;
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(int(a[c]) - int(b[c])));
        auto rgb = [](glm::u8vec4 p) {
            return std::to_string(p.r) + " " + std::to_string(p.g) + " " + std::to_string(p.b);
        };
        return "view 2 (the heat map), pixel (" + std::to_string(x) + ", " + std::to_string(y) +
               "): the largest channel difference |left - right| is " + std::to_string(d) +
               "/255 (left " + rgb(a) + ", right " + rgb(b) + ")\n";
    } catch (const std::exception& e) {
        return e.what();
    }
}

std::vector<float> Lab::vectors(int x, int y) const {
    try {
        const int view = split_.viewAt(x, scene_.image.width);
        if (view >= 2)
            return {};
        const Scene s = viewScene(view);
        const PixelExplanation e = explainPixel(s, x, y, pageOptions());
        if (!e.hit || e.shading == Shading::None)
            return {};
        const float w = float(s.image.width), h = float(s.image.height);
        const float x0 = float(view) * w;
        const glm::mat4 proj = s.camera.proj(w / h);
        const float length = vectorLength(s);
        const bool ortho = s.camera.projection == Projection::Orthographic;
        std::vector<float> out;
        // SCO to the picture's pixels (row 0 at the top), as the rasteriser maps them.
        auto arrow = [&](int kind, int light, const glm::vec3& from, const glm::vec3& d) {
            if (glm::length(d) == 0.0f)
                return;
            const glm::vec3 to = from + length * glm::normalize(d);
            if (!ortho && (from.z >= 0.0f || to.z >= 0.0f)) // behind the eye
                return;
            const glm::vec4 a = proj * glm::vec4(from, 1.0f), b = proj * glm::vec4(to, 1.0f);
            out.insert(out.end(),
                       {float(kind), float(light), x0 + (a.x / a.w + 1.0f) * 0.5f * w,
                        (1.0f - a.y / a.w) * 0.5f * h, x0 + (b.x / b.w + 1.0f) * 0.5f * w,
                        (1.0f - b.y / b.w) * 0.5f * h});
        };
        std::vector<const LightingExplanation*> points;
        if (e.shading == Shading::Phong)
            points.push_back(&e.fragment);
        else
            for (const LightingExplanation& l : e.vertexLighting)
                points.push_back(&l);
        for (const LightingExplanation* l : points) {
            arrow(0, -1, l->position, l->normal);
            arrow(1, -1, l->position, l->view);
            for (std::size_t i = 0; i < l->lights.size(); ++i) {
                arrow(2, int(i), l->position, l->lights[i].terms.L);
                arrow(3, int(i), l->position, l->lights[i].terms.R);
            }
        }
        return out;
    } catch (const std::exception&) {
        return {};
    }
}

} // namespace llum::web
