#include "llum/lab/PictureClicks.h"

#include "llum/lab/InspectedPoint.h"
#include "llum/soft/Explain.h"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <optional>

namespace llum::lab {

float vectorLength(const Scene& scene) {
    return 5.0f * sceneScale(scene);
}

Scene viewScene(const Scene& scene, const SplitView& split, int view) {
    Scene s = scene;
    if (view < 2)
        s.shading = split.shading(view, s.shading);
    return s;
}

std::string explainPicture(const Scene& scene, const SplitView& split, const Image& picture, int x,
                           int y, const RenderOptions& options) {
    try {
        const int view = split.viewAt(x, scene.image.width);
        if (!split.enabled)
            return explanationText(explainPixel(scene, x, y, options), scene);
        if (view < 2) {
            const Scene s = viewScene(scene, split, view);
            return "view " + std::to_string(view) + ", pixel (" + std::to_string(x) + ", " +
                   std::to_string(y) + "):\n" + explanationText(explainPixel(s, x, y, options), s);
        }
        const int w = scene.image.width;
        if (x < 0 || y < 0 || x >= w || y >= picture.height)
            return "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                   ") is outside the image";
        const glm::u8vec4 a = picture.at(x, y), b = picture.at(x + w, y);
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

std::vector<float> pictureVectors(const Scene& scene, const SplitView& split, int x, int y,
                                  const RenderOptions& options) {
    try {
        const int view = split.viewAt(x, scene.image.width);
        if (view >= 2)
            return {};
        const Scene s = viewScene(scene, split, view);
        const std::optional<InspectedPoint> p =
            InspectedPoint::from(explainPixel(s, x, y, options), s, view);
        if (!p)
            return {};
        const VectorsLayout layout = layoutVectors(*p, s, s.image.width * split.views(),
                                                   s.image.height, split.views(), vectorLength(s));
        std::vector<float> out;
        for (const VectorsLayout::Arrow& a : layout.arrows) {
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

} // namespace llum::lab
