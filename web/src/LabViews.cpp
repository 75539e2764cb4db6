// Lab's views (Lab.h): the split view's settings and labels, and what a click on the picture
// explains: `llum explain`'s text and the vectors the viewer draws at the point.

#include "Lab.h"

#include "llum/core/Names.h"
#include "llum/lab/InspectedPoint.h"
#include "llum/lab/SplitViews.h"
#include "llum/soft/Explain.h"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <limits>
#include <optional>

namespace llum::web {

namespace {

// The viewer's arrows (apps/viewer/Viewer.cpp's VECTOR_LENGTH times sceneScale, llum/core/Scene.h):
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
        const std::optional<lab::InspectedPoint> p =
            lab::InspectedPoint::from(explainPixel(s, x, y, pageOptions()), s, view);
        if (!p)
            return {};
        // The viewer's layout (llum/lab/InspectedPoint.h), in the picture's pixels.
        const lab::VectorsLayout layout = lab::layoutVectors(
            *p, s, s.image.width * split_.views(), s.image.height, split_.views(), vectorLength(s));
        std::vector<float> out;
        for (const lab::VectorsLayout::Arrow& a : layout.arrows) {
            const char k = a.name[0];
            const int kind = k == 'N' ? 0 : k == 'v' ? 1 : k == 'L' ? 2 : 3;
            const int light = kind < 2 ? -1 : std::atoi(a.name + 1);
            out.insert(out.end(), {float(kind), float(light), a.from.x, a.from.y, a.to.x, a.to.y});
        }
        return out;
    } catch (const std::exception&) {
        return {};
    }
}

} // namespace llum::web
