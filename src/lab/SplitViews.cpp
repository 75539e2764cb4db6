#include "llum/lab/SplitViews.h"

#include "llum/core/BitmapFont.h"
#include "llum/core/Composite.h"
#include "llum/core/Names.h"

#include <glm/common.hpp>

#include <algorithm>

namespace llum::lab {

int SplitView::viewAt(int& x, int viewWidth) const {
    if (!enabled || viewWidth < 1)
        return 0;
    const int view = std::clamp(x / viewWidth, 0, views() - 1);
    x -= view * viewWidth;
    return view;
}

std::string viewLabel(const SplitView& split, const Scene& scene, int view, const YoursLabel& yours,
                      Language language) {
    auto say = [language](std::string_view id, const std::vector<std::string>& args = {}) {
        return message(id, language, args);
    };
    const std::string n = std::to_string(view) + ": ";
    if (view >= 2)
        return n + say("label.difference");
    if (split.isYours(view) && !yours.watch.empty())
        return n + say("label.yours-watch", {yours.watch});
    if (split.isYours(view))
        return n + say("label.yours",
                       {yours.shaderNames.empty() ? say("label.no-shaders") : yours.shaderNames});
    const Shading shading = split.shading(view, scene.shading);
    // A reference beside a "yours" side says whether it follows the stage llum check read in
    // the student's program (per-vertex: gouraud; per-fragment: phong).
    std::string stage;
    if (split.isYours(1 - view) && !yours.stage.empty()) {
        const Shading follows = yours.stage == "per-vertex" ? Shading::Gouraud : Shading::Phong;
        stage =
            " (" +
            (shading == follows ? say("label.your-stage") : say("label.yours-is", {yours.stage})) +
            ")";
    }
    std::string normals;
    for (const Object& o : scene.objects) {
        const std::string mine = say("label.normals." + std::string(format(o.spec.normals)));
        normals = normals.empty() || normals == mine ? mine : say("label.normals.mixed");
    }
    // Flat lights with each triangle's face normal whatever the meshes carry (litWithFaceNormals).
    if (shading == Shading::Flat && scene.flatNormal == FlatNormal::Face && !normals.empty())
        normals = say("label.face-lit");
    const char* specular = scene.specular == SpecularModel::Blinn ? "blinn N.H" : "phong R.v";
    const std::string shown =
        shading == Shading::None ? say("name.none") : std::string(toString(shading));
    return n + shown + stage + (normals.empty() ? "" : ", " + normals) + ", " + specular;
}

std::string viewLabels(const SplitView& split, const Scene& scene, const YoursLabel& yours,
                       Language language) {
    std::string out;
    for (int v = 0; v < split.views(); ++v) {
        if (v > 0)
            out += '\n';
        out += viewLabel(split, scene, v, yours, language);
    }
    return out;
}

HeatMapView heatMapView(const Image& left, const Image& right) {
    ImageComparison c = compareImages(left, right, 0);
    HeatMapView out{std::move(c.heatMap), c.maxDiff};
    if (out.image.height >= HEAT_MAP_LEGEND_HEIGHT)
        drawHeatMapLegend(out.image, 0, out.image.height - HEAT_MAP_LEGEND_HEIGHT, out.image.width);
    return out;
}

Image backgroundImage(int width, int height, const glm::vec3& background) {
    Image out(width, height);
    fillRect(out, 0, 0, width, height,
             glm::u8vec4(glm::round(255.0f * glm::clamp(background, 0.0f, 1.0f)), 255));
    return out;
}

Image composeViews(const std::vector<const Image*>& views, int viewWidth, int width, int height,
                   const glm::vec3& background, const std::vector<std::string>& labels) {
    Image out = backgroundImage(width, height, background);
    for (std::size_t v = 0; v < views.size(); ++v)
        if (views[v])
            blit(out, *views[v], int(v) * viewWidth, 0);
    if (views.size() < 2)
        return out;
    // Each label is drawn into its own box, then copied clipped to its view.
    const BitmapFont font(labelScale(viewWidth));
    for (std::size_t v = 0; v < labels.size() && v < views.size(); ++v) {
        const std::string& label = labels[v];
        Image box(font.width(label) + 2 * LABEL_PAD, font.height(label) + 2 * LABEL_PAD);
        fillRect(box, 0, 0, box.width, box.height, glm::u8vec4(0, 0, 0, 255));
        font.draw(box, LABEL_PAD, LABEL_PAD, label, glm::vec3(1.0f));
        for (int y = 0; y < box.height && LABEL_Y + y < height; ++y)
            for (int x = 0; x < box.width && LABEL_X + x < viewWidth; ++x)
                out.set(int(v) * viewWidth + LABEL_X + x, LABEL_Y + y, box.at(x, y));
    }
    return out;
}

SplitPicture drawSplit(Scene& scene, const SplitView& split,
                       const std::function<Image(const Scene&)>& draw) {
    if (!split.enabled)
        return {draw(scene), -1};
    // The sides differ in the shading alone: uniforms only on the GPU.
    std::array<Image, 2> side;
    const Shading shading = scene.shading;
    try {
        for (int v = 0; v < 2; ++v) {
            scene.shading = split.shading(v, shading);
            side[std::size_t(v)] = draw(scene);
        }
    } catch (...) {
        scene.shading = shading;
        throw;
    }
    scene.shading = shading;
    const int w = side[0].width, h = side[0].height;
    SplitPicture picture;
    HeatMapView heat; // as the viewer draws it
    if (split.heatMap) {
        heat = heatMapView(side[0], side[1]);
        picture.heatMax = heat.maxDiff;
    }
    picture.image = composeViews({&side[0], &side[1], split.heatMap ? &heat.image : nullptr}, w,
                                 w * split.views(), h, scene.image.background);
    return picture;
}

} // namespace llum::lab
